# csg_render_embree: the Embree renderer over any Field, in double precision:
# each placed object an Embree user geometry whose callbacks run render/core's
# bisection (docs/rendering.md). The project requires Embree 3 (libembree-dev).
find_package(embree 3 CONFIG REQUIRED)
find_package(Threads REQUIRED)
add_library(csg_render_embree STATIC embree_caster.cpp render_embree.cpp)
target_include_directories(csg_render_embree PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(csg_render_embree PUBLIC csg_render_core csg_image PRIVATE embree Threads::Threads csg_defaults)
