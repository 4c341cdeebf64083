# The camera and render-job types every renderer shares.
add_library(csg_render_core STATIC camera.cpp)
target_include_directories(csg_render_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(csg_render_core PUBLIC csg_ir PRIVATE csg_defaults)

add_subdirectory(reference)  # csg_render_reference: scalar CPU ray caster over the interpreter
add_subdirectory(osmesa)     # csg_render_glsl: the GLSL backend's program run headless through OSMesa
