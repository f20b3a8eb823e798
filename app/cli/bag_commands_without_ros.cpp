// The bag subcommands in a build without ROS1 (OMNITOPO_ROS=OFF): `omnitopo replay` and `omnitopo explore --bag`
// are there and say what they need, instead of being unknown.
#include <cstdio>
#include <cstdlib>

#include "omnitopo/app/cli/bag_commands.h"

namespace omnitopo::cli {

namespace {
constexpr const char* kWithoutRos =
    "this omnitopo was built without ROS1 (OMNITOPO_ROS=OFF): bags need Debian's librosbag; install the packages "
    "with `sudo bash ci/install_deps.sh` and configure with -DOMNITOPO_ROS=ON";
}  // namespace

void registerReplayCommand(CLI::App& app) {
  CLI::App* c = app.add_subcommand("replay", "run the planner on a recorded bag (needs a build with ROS1)");
  c->allow_extras();
  c->callback([] {
    std::fprintf(stderr, "omnitopo replay: %s\n", kWithoutRos);
    std::exit(1);
  });
}

Result<nlohmann::json> runExploreToBag(const bench::MethodRun&, const std::string&, const explore::ProgressFn&) {
  return Error{kWithoutRos, "--bag"};
}

}  // namespace omnitopo::cli
