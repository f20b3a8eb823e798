omnitopo_add_fuzzer(stl omnitopo_sim)
