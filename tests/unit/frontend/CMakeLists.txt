# Front-end unit tests: lexer, parser (via the AST dump), diagnostics, loader, sandbox,
# the source printer (round trips every example and stdlib module).
add_executable(frontend_tests
  lexer_test.cpp
  parser_test.cpp
  diag_test.cpp
  loader_test.cpp
  source_printer_test.cpp
  sandbox_test.cpp)
target_link_libraries(frontend_tests PRIVATE csg_frontend csg_test_examples csg_defaults GTest::gtest_main)
target_compile_definitions(frontend_tests PRIVATE CSG_STDLIB_DIR="${PROJECT_SOURCE_DIR}/stdlib")
gtest_discover_tests(frontend_tests PROPERTIES LABELS frontend)
