# bounds_times: what ir::prove_bounds costs per scene (docs/performance.md, "Proven bounds").
add_executable(bounds_times bounds_times.cpp)
target_link_libraries(bounds_times PRIVATE csg_driver csg_ir csg_defaults)
