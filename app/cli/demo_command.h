#pragma once
// `omnitopo demo [--json]`: the core on a built-in synthetic omnidirectional scan (a room with a door, a side
// corridor and a pillar, ray cast analytically): the descriptor, its traversable intervals, the frontier
// candidates (default and paper-literal configs) and the topological graph grown from the start node.

#include <CLI/CLI.hpp>

namespace omnitopo::cli {

/// Adds the `demo` subcommand to `app`; its callback throws std::runtime_error with a one-line message if the
/// core refuses the built-in scan (a bug), which main() prints and turns into exit code 1.
void registerDemoCommand(CLI::App& app);

}  // namespace omnitopo::cli
