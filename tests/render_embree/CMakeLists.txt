# The Embree renderer (runtime/render/embree) over the interpreter's Field.
add_executable(render_embree_test embree_renderer_test.cpp)
target_link_libraries(render_embree_test PRIVATE csg_render_embree csg_driver csg_ir_field GTest::gtest_main csg_defaults)
target_compile_definitions(render_embree_test PRIVATE CSG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(render_embree_test PROPERTIES LABELS render)
