# baselines/: planners the topological explorer is measured against, each an ExplorationPolicy in its own folder.
omnitopo_add_subdirectories()
