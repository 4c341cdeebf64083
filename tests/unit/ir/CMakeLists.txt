add_executable(csg_ir_tests
  op_table_test.cpp
  builder_test.cpp
  text_test.cpp
  verifier_test.cpp
  interpreter_test.cpp
  interpreter_field_test.cpp)
target_link_libraries(csg_ir_tests PRIVATE csg_ir csg_ir_field csg_defaults GTest::gtest_main)
target_compile_definitions(csg_ir_tests PRIVATE CSG_DOCS_IR_MD="${PROJECT_SOURCE_DIR}/docs/ir.md")
gtest_discover_tests(csg_ir_tests PROPERTIES LABELS ir)
