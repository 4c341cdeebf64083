# The interval tape VM (compiler/eval): against the interpreter on the op
# catalogue and the paper scenes, and its specialization.
add_executable(csg_eval_tests vm_ops_test.cpp vm_scenes_test.cpp specialize_test.cpp)
target_link_libraries(csg_eval_tests PRIVATE csg_eval csg_driver csg_test_compile csg_defaults GTest::gtest_main)
gtest_discover_tests(csg_eval_tests PROPERTIES LABELS "unit;eval")
