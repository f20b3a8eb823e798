#pragma once
#include <CLI/CLI.hpp>

namespace omnitopo::cli {
/// `omnitopo bench`: both methods on the benchmark worlds; bench.md, bench.json and plots.
void registerBenchCommand(CLI::App& app);
}  // namespace omnitopo::cli
