# property_tests/app: tests of the application (CLI, run config and report, plots, TSPLIB reader).
omnitopo_add_subdirectories()
