# Boxes per second: interpreter vs tape VM vs specialized tape VM (docs/performance.md).
add_executable(bench_eval bench_eval.cpp)
target_link_libraries(bench_eval PRIVATE csg_eval csg_driver csg_defaults benchmark::benchmark)
target_compile_definitions(bench_eval PRIVATE CSG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
