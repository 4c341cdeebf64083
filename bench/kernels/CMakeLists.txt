# bench_kernels: points and boxes per second, interpreter against the built
# kernel of each scene, and the system compiler's time per kernel (docs/performance.md).
add_executable(bench_kernels bench_kernels.cpp)
target_link_libraries(bench_kernels PRIVATE csg_driver csg_kernel_build csg_render_kernel csg_defaults)
