# Containment harness for the GLSL prelude's interval ops (docs/glsl-backend.md,
# "Containment harness"): runs them through OSMesa (or a GPU's EGL device) and
# checks each result against a long double reference. ctest label glsl_ia.
add_executable(glsl_ia_test glsl_ia_test.cpp ia_harness.cpp ia_cases.cpp ia_reference.cpp)
target_link_libraries(glsl_ia_test PRIVATE csg_gl_osmesa csg_gl_render_logic csg_backend_glsl GTest::gtest_main csg_defaults)
gtest_discover_tests(glsl_ia_test PROPERTIES LABELS glsl_ia)
