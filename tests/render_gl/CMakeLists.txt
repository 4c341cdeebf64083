# The GLSL renderer through OSMesa; needs no display. Tiny images only.
add_executable(render_gl_draw_test gl_draw_test.cpp)
target_link_libraries(render_gl_draw_test PRIVATE csg_gl_osmesa csg_render_core GTest::gtest_main csg_defaults)
gtest_discover_tests(render_gl_draw_test PROPERTIES LABELS render_gl)

add_executable(render_gl_renderer_test glsl_renderer_test.cpp)
target_link_libraries(render_gl_renderer_test PRIVATE csg_render_glsl csg_driver GTest::gtest_main csg_defaults)
gtest_discover_tests(render_gl_renderer_test PROPERTIES LABELS render_gl)
