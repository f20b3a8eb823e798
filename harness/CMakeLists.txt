# harness/: the edge. Each component lives in its own subfolder with its own CMakeLists.txt.
omnitopo_add_subdirectories()
