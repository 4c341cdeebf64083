# Image IO, frame comparison and the CPU reference renderer against analytic
# intersections (docs/rendering.md).
add_executable(render_test
  image_io_test.cpp compare_test.cpp
  scene_fixture.cpp analytic_test.cpp extremes_test.cpp render_effects_test.cpp
  imgcompare_test.cpp camera_test.cpp instance_bvh_test.cpp)
target_link_libraries(render_test PRIVATE csg_render_reference csg_image csg_driver csg_ir_field GTest::gtest_main csg_defaults)

# The csg-imgcompare tool's exit codes (tools/imgcompare).
add_dependencies(render_test csg-imgcompare)
target_compile_definitions(render_test PRIVATE CSG_IMGCOMPARE="$<TARGET_FILE:csg-imgcompare>")

gtest_discover_tests(render_test PROPERTIES LABELS render)
