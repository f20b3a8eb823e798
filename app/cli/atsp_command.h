#pragma once
// `omnitopo atsp FILE [--solver exact|heuristic|auto] [--time-limit S] [--seed N]`: solve a TSPLIB ATSP
// (closed tour) and print one JSON object.

#include <CLI/CLI.hpp>

namespace omnitopo::cli {

/// Adds the `atsp` subcommand to `app`; its callback throws std::runtime_error with a one-line message on
/// any error (unreadable or malformed file, bad option), which main() prints and turns into exit code 1.
void registerAtspCommand(CLI::App& app);

}  // namespace omnitopo::cli
