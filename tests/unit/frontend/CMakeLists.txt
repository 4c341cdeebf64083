# Front-end unit tests: lexer, parser (via the AST dump), diagnostics, loader, sandbox.
add_executable(frontend_tests
  lexer_test.cpp
  parser_test.cpp
  diag_test.cpp
  loader_test.cpp
  sandbox_test.cpp)
target_link_libraries(frontend_tests PRIVATE csg_frontend csg_defaults GTest::gtest_main)
gtest_discover_tests(frontend_tests PROPERTIES LABELS frontend)
