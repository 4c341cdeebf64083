# emit_cpp_times: in-process cost of `csgc compile --emit cpp` per scene (docs/performance.md).
add_executable(emit_cpp_times emit_cpp_times.cpp)
target_link_libraries(emit_cpp_times PRIVATE csg_driver csg_backend_cpp csg_defaults)
