# property_tests/baselines: tests of the baseline planners.
omnitopo_add_subdirectories()
