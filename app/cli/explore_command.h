#pragma once
#include <CLI/CLI.hpp>

namespace omnitopo::cli {
/// `omnitopo explore` (a simulated exploration run) and `omnitopo worlds` (the built-in worlds).
void registerExploreCommands(CLI::App& app);
}  // namespace omnitopo::cli
