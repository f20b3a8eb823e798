#pragma once
// `omnitopo depth`: real fisheye images of a calibrated rig through the perception pipeline (app/depth).

#include <CLI/CLI.hpp>

namespace omnitopo::cli {

/// Registers the `depth` subcommand.
void registerDepthCommand(CLI::App& app);

}  // namespace omnitopo::cli
