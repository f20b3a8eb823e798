#pragma once
// Where the command line finds the data folder (worlds/, tsplib/), and world names in it.

#include <string>
#include <vector>

namespace omnitopo::cli {

/// $OMNITOPO_DATA_DIR when set and not empty; else <prefix>/share/omnitopo beside an installed tool
/// (<prefix>/bin/omnitopo); else the data folder this build was configured with.
std::string dataDir();
/// The world files of dataDir()/worlds, as names without ".yaml", sorted.
std::vector<std::string> dataWorldNames();
/// A world argument as makeWorld takes it: a built-in name or a YAML path stays as it is; a name of
/// dataDir()/worlds (e.g. "maze_6x6") becomes that file's path.
std::string resolveWorld(const std::string& name_or_path);

}  // namespace omnitopo::cli
