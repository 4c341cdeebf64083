# csg_render_reference: the scalar CPU ray caster over a Field, in double
# precision; over the interpreter it is the oracle for the other renderers.
add_library(csg_render_reference STATIC ray_cast.cpp render_reference.cpp)
target_include_directories(csg_render_reference PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(csg_render_reference PUBLIC csg_render_core csg_image PRIVATE Threads::Threads csg_defaults)
