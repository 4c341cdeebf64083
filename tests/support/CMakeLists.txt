# What tests share about the shipped examples: csg_test_examples lists and
# reads them (the standard library only); csg_test_compile compiles one
# through the driver, failing the current gtest with its diagnostics.
add_library(csg_test_examples STATIC example_files.cpp)
target_include_directories(csg_test_examples PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(csg_test_examples PRIVATE CSG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(csg_test_examples PRIVATE csg_defaults)

add_library(csg_test_compile STATIC compile_example.cpp)
target_link_libraries(csg_test_compile PUBLIC csg_test_examples csg_driver GTest::gtest PRIVATE csg_defaults)
