# csg_render_cpu: the multi-threaded CPU ray caster over any Field: tiles
# over a thread pool, 8-lane packets, region culling (docs/rendering.md).
add_library(csg_render_cpu STATIC packet_caster.cpp leaf_refine.cpp tile_caster.cpp instance_tiles.cpp render_cpu.cpp)
target_include_directories(csg_render_cpu PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(csg_render_cpu PUBLIC csg_render_core csg_image PRIVATE Threads::Threads csg_defaults)
