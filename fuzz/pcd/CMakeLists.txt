omnitopo_add_fuzzer(pcd omnitopo_sim)
