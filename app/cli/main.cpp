// omnitopo: the command-line tool. Each subcommand registers itself from its own file; add one with a line.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "omnitopo/app/cli/atsp_command.h"
#include "omnitopo/app/cli/bag_commands.h"
#include "omnitopo/app/cli/bench_command.h"
#include "omnitopo/app/cli/config_command.h"
#include "omnitopo/app/cli/demo_command.h"
#include "omnitopo/app/cli/depth_command.h"
#include "omnitopo/app/cli/explore_command.h"

int main(int argc, char** argv) {
  CLI::App app{"omnitopo: UAV exploration on a sparse topological map"};
  app.require_subcommand(1);
  omnitopo::cli::registerAtspCommand(app);
  omnitopo::cli::registerBenchCommand(app);
  omnitopo::cli::registerConfigCommand(app);
  omnitopo::cli::registerDemoCommand(app);
  omnitopo::cli::registerDepthCommand(app);
  omnitopo::cli::registerExploreCommands(app);
  omnitopo::cli::registerReplayCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "omnitopo: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "omnitopo: %s\n", e.what());
    return 1;
  }
  return 0;
}
