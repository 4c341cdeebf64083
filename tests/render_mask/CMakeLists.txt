# The 2D renderer (runtime/render/mask, csgc render --2d) against a per-pixel
# point evaluation, over the tape VM's and the interpreter's Fields.
add_executable(render_mask_test mask_renderer_test.cpp)
target_link_libraries(render_mask_test PRIVATE csg_test_compile csg_render_mask csg_driver csg_ir_field GTest::gtest_main csg_defaults)
gtest_discover_tests(render_mask_test PROPERTIES LABELS render)
