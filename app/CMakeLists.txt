# app/: the application — the `omnitopo` command line, run config and report, bench runner, plots, TSPLIB reader.
# Each component lives in its own subfolder with its own CMakeLists.txt.
omnitopo_add_subdirectories()
