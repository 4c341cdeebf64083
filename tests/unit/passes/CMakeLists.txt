add_executable(csg_passes_tests passes_test.cpp rules_test.cpp)
target_link_libraries(csg_passes_tests PRIVATE csg_passes csg_defaults GTest::gtest_main)
gtest_discover_tests(csg_passes_tests PROPERTIES LABELS passes)
