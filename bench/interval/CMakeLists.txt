# Interval throughput: scalar double, scalar float, SIMD float x8; sound
# (outward rounded) vs plain round-to-nearest ops. See docs/interval.md.
add_executable(bench_interval bench_interval.cpp)
target_link_libraries(bench_interval PRIVATE csg_runtime_headers csg_defaults benchmark::benchmark)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mavx2 CSG_BENCH_HAVE_MAVX2)
if(CSG_BENCH_HAVE_MAVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_options(bench_interval PRIVATE -mavx2)  # SIMD numbers are for the AVX2 backend
endif()
