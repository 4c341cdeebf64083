# The shipped examples through the whole compiler and the reference
# interpreter: primitives against their formulas, enclosures by sampling.
add_executable(examples_test primitives_test.cpp enclosure_test.cpp hyperfun_test.cpp bounds_test.cpp example_files.cpp)
target_link_libraries(examples_test PRIVATE csg_driver GTest::gtest_main csg_defaults)
target_compile_definitions(examples_test PRIVATE CSG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(examples_test PROPERTIES LABELS examples)
