# csg_render_mask: `csgc render --2d`, the f < 0 region of the plane z = 0
# over [-1, 1]^2 as a mask, by interval subdivision of the image over any
# Field (docs/rendering.md, "2D masks").
add_library(csg_render_mask STATIC render_mask.cpp)
target_include_directories(csg_render_mask PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(csg_render_mask PUBLIC csg_render_core PRIVATE Threads::Threads csg_defaults)
