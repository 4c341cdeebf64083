# The shipped examples through the whole compiler and the reference
# interpreter: primitives against their formulas, enclosures by sampling.
add_executable(examples_test primitives_test.cpp enclosure_test.cpp hyperfun_test.cpp hyperfun_reader_test.cpp example_list_test.cpp bounds_test.cpp
  shapes2d_test.cpp)
target_link_libraries(examples_test PRIVATE csg_test_compile csg_driver GTest::gtest_main csg_defaults)
gtest_discover_tests(examples_test PROPERTIES LABELS examples)
