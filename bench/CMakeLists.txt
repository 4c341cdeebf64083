add_subdirectory(interval)
add_subdirectory(emit_cpp)  # emit_cpp_times: what csgc compile --emit cpp costs per scene
add_subdirectory(eval)
add_subdirectory(kernels)  # bench_kernels: interpreter against built kernels, points and boxes per second
add_subdirectory(peers)  # peer_compare: bench/peers/run.sh checks csgc against fidget
add_subdirectory(bounds)  # bounds_times: what ir::prove_bounds costs per paper scene
