# csg_mesh: closed manifold output, topology and geometry against the truth (docs/mesh.md).
add_executable(mesh_test mesh_test.cpp mesh_scenes_test.cpp mesh_specialize_test.cpp mesh_checks.cpp)
target_link_libraries(mesh_test PRIVATE csg_mesh csg_driver csg_ir_field csg_test_compile GTest::gtest_main csg_defaults)
target_compile_definitions(mesh_test PRIVATE CSG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(mesh_test PROPERTIES LABELS mesh)
