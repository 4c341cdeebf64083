# One generic suite, instantiated for every render backend (reference, glsl):
# docs/rendering.md is the contract; tests/conformance/README.md the tolerances.
add_executable(conformance_test
  backend.cpp scenes.cpp probe.cpp analytic.cpp
  examples_test.cpp agreement_test.cpp analytic_test.cpp extremes_test.cpp effects_test.cpp r_union_test.cpp
  constants_test.cpp instances_test.cpp point_colour_test.cpp cut_face_test.cpp)
target_link_libraries(conformance_test PRIVATE csg_test_compile csg_driver GTest::gtest_main csg_defaults)
# Renders are cached per process: one ctest entry per test, run in parallel.
gtest_discover_tests(conformance_test TEST_FILTER "-*Kernel*:*kernel*" PROPERTIES LABELS conformance
                     DISCOVERY_TIMEOUT 60)
# The cases over compiled kernels (--eval kernel): a kernel cache of their own
# in the build tree, kept between runs, and one at a time, so that no two
# compile the same kernel at once (each costs seconds of the C++ compiler).
gtest_discover_tests(conformance_test TEST_FILTER "*Kernel*:*kernel*"
                     PROPERTIES LABELS "conformance;kernel" RESOURCE_LOCK csg_conformance_kernels
                                ENVIRONMENT "XDG_CACHE_HOME=${CMAKE_CURRENT_BINARY_DIR}/kernel_cache"
                     DISCOVERY_TIMEOUT 60)
