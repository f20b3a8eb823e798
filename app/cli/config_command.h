#pragma once
// `omnitopo config --print [--config FILE] [--json]`: every run config key with its value, unit and meaning.

#include <CLI/CLI.hpp>

namespace omnitopo::cli {

/// Adds the `config` subcommand.
void registerConfigCommand(CLI::App& app);

}  // namespace omnitopo::cli
