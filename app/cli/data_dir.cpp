#include "omnitopo/app/cli/data_dir.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "omnitopo/sim/builtin_worlds.h"

namespace omnitopo::cli {

std::string dataDir() {
  const char* env = std::getenv("OMNITOPO_DATA_DIR");
  if (env && *env) return env;
  // An installed tool finds its data beside it (<prefix>/bin/omnitopo, <prefix>/share/omnitopo); a tool in a
  // build tree, the source tree's data/ it was configured with.
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path installed = exe.parent_path().parent_path() / "share" / "omnitopo";
    if (std::filesystem::is_directory(installed / "worlds", ec)) return installed.string();
  }
  return OMNITOPO_DATA_DIR;
}

std::vector<std::string> dataWorldNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(dataDir()) / "worlds", ec))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string resolveWorld(const std::string& name_or_path) {
  const auto builtin = sim::builtinWorldNames();
  if (std::find(builtin.begin(), builtin.end(), name_or_path) != builtin.end()) return name_or_path;
  const std::filesystem::path file = std::filesystem::path(dataDir()) / "worlds" / (name_or_path + ".yaml");
  std::error_code ec;
  if (name_or_path.find('/') == std::string::npos && std::filesystem::is_regular_file(file, ec)) return file.string();
  return name_or_path;
}

}  // namespace omnitopo::cli
