#pragma once
// The bag subcommands: `omnitopo replay BAG` (the planner on a recorded flight) and `omnitopo explore --bag FILE`
// (a simulated run written as a bag).

#include <CLI/CLI.hpp>

#include "omnitopo/app/bench/method_run.h"

namespace omnitopo::cli {

/// Registers `replay`.
void registerReplayCommand(CLI::App& app);
/// A topological run as `explore` makes it, also written to bag_path; returns the report. Errors name the input.
Result<nlohmann::json> runExploreToBag(const bench::MethodRun& run, const std::string& bag_path,
                                       const explore::ProgressFn& progress);

}  // namespace omnitopo::cli
