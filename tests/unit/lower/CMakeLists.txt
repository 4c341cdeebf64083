add_executable(csg_lower_tests lower_values_test.cpp lower_env_test.cpp lower_colour_test.cpp lower_blend_colour_test.cpp
  lower_programs_test.cpp lower_constants_test.cpp lower_blends_test.cpp lower_arrays_test.cpp lower_math_test.cpp
  lower_place_test.cpp)
target_link_libraries(csg_lower_tests PRIVATE csg_lower csg_passes csg_sema csg_frontend csg_ir csg_ir_field csg_test_examples GTest::gtest_main
  csg_defaults)
gtest_discover_tests(csg_lower_tests PROPERTIES LABELS lower)
