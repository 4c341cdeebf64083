# Interval library tests (csg/interval.hpp, csg/interval_simd.hpp).
# The IEEE 1788 vectors are vendored in tests/data/ia-vectors (origin and
# license beside them); a missing directory makes test_interval fail, not skip.
set(csg_ia_vectors_dir "${CSG_TEST_DATA_DIR}/ia-vectors")

add_executable(test_interval
  test_vectors.cpp test_random.cpp test_properties.cpp test_extremes.cpp test_blend.cpp test_poly_elementary.cpp)
target_compile_definitions(test_interval PRIVATE CSG_IA_VECTORS_DIR="${csg_ia_vectors_dir}")
target_link_libraries(test_interval PRIVATE csg_runtime_headers csg_defaults GTest::gtest_main)
gtest_discover_tests(test_interval PROPERTIES LABELS interval)

# The SIMD type against scalar, once per backend.
add_executable(test_interval_simd_scalar test_simd.cpp)
target_compile_definitions(test_interval_simd_scalar PRIVATE CSG_IA_SIMD_SCALAR CSG_IA_VECTORS_DIR="${csg_ia_vectors_dir}")
target_link_libraries(test_interval_simd_scalar PRIVATE csg_runtime_headers csg_defaults GTest::gtest_main)
gtest_discover_tests(test_interval_simd_scalar TEST_PREFIX scalar. PROPERTIES LABELS interval)

include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mavx2 CSG_HAVE_MAVX2)
if(CSG_HAVE_MAVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_executable(test_interval_simd_avx2 test_simd.cpp)
  target_compile_options(test_interval_simd_avx2 PRIVATE -mavx2)
  target_compile_definitions(test_interval_simd_avx2 PRIVATE CSG_IA_EXPECT_AVX2 CSG_IA_VECTORS_DIR="${csg_ia_vectors_dir}")
  target_link_libraries(test_interval_simd_avx2 PRIVATE csg_runtime_headers csg_defaults GTest::gtest_main)
  gtest_discover_tests(test_interval_simd_avx2 TEST_PREFIX avx2. PROPERTIES LABELS interval)
endif()

# The headers must stay valid C++17.
add_executable(test_interval_cxx17 test_cxx17.cpp)
set_target_properties(test_interval_cxx17 PROPERTIES CXX_STANDARD 17)
target_link_libraries(test_interval_cxx17 PRIVATE csg_runtime_headers csg_defaults GTest::gtest_main)
gtest_discover_tests(test_interval_cxx17 PROPERTIES LABELS interval)
