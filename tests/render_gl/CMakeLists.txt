# The GLSL renderer through OSMesa and EGL (surfaceless on llvmpipe here);
# needs no display. Tiny images only.
add_executable(render_gl_draw_test gl_draw_test.cpp)
target_link_libraries(render_gl_draw_test PRIVATE csg_gl_osmesa csg_render_core GTest::gtest_main csg_defaults)
gtest_discover_tests(render_gl_draw_test PROPERTIES LABELS render_gl)

add_executable(render_gl_context_test gl_context_test.cpp)
target_link_libraries(render_gl_context_test PRIVATE csg_gl_osmesa GTest::gtest_main csg_defaults)
gtest_discover_tests(render_gl_context_test PROPERTIES LABELS render_gl)

add_executable(render_gl_renderer_test glsl_renderer_test.cpp)
target_link_libraries(render_gl_renderer_test PRIVATE csg_render_glsl csg_driver GTest::gtest_main csg_defaults)
gtest_discover_tests(render_gl_renderer_test PROPERTIES LABELS render_gl)

# csgc's shared render options, compiled in: `--gl` without running the binary.
set(csgc_dir ${PROJECT_SOURCE_DIR}/tools/csgc)
add_executable(render_gl_cli_test cli_gl_test.cpp ${csgc_dir}/render_options.cpp ${csgc_dir}/option_checks.cpp
               ${csgc_dir}/sandbox_option.cpp ${csgc_dir}/batch_input.cpp)
target_link_libraries(render_gl_cli_test PRIVATE csg_driver CLI11::CLI11 GTest::gtest_main csg_defaults)
gtest_discover_tests(render_gl_cli_test PROPERTIES LABELS render_gl)

# isin icos iexp ilog of the prelude in a real shader against long double.
add_executable(render_gl_transcendental_test transcendental_gl_test.cpp)
target_link_libraries(render_gl_transcendental_test PRIVATE csg_gl_osmesa csg_backend_glsl GTest::gtest_main csg_defaults)
gtest_discover_tests(render_gl_transcendental_test PROPERTIES LABELS render_gl)
