# Generated C++ kernels against the interpreter (docs/kernel-abi.md): at build
# time `csgc compile --emit cpp` turns every paper scene into OUT.hpp/OUT.cpp
# (a distinct --prefix each), compiled as an app would with the documented
# flags, linked together into one gtest binary. A second, small binary builds
# two of them with -march=x86-64 (the portable lanes).
set(csg_kernel_scenes
  fig2_cube_sphere_difference fig2_cube_sphere_intersection fig2_cube_sphere_union
  fig2_cylinders_difference fig2_cylinders_intersection fig2_cylinders_union
  fig3_citrus_heart_intersection fig3_citrus_heart_union fig4_dynamic_union fig5_icos fig5_sesc
  fig6a_multiple_unions_reflect fig6b_blend_gradient fig6c_bretzel_torus_shadows fig6d_tangle_torus_reflect
  fig7_decocube_heart fig7_multiple_unions fig7_superquadric_ellipsoid_difference
  fig7_superquadric_ellipsoid_union fig7_tangle_sphere fig7_trig_sphere fig8_sigmoid_blend)
set(csg_kernel_portable_scenes fig5_sesc fig7_trig_sphere)
# What the scenes import; csgc is a dependency too, so a compiler change re-emits.
set(csg_kernel_stdlib
  ${PROJECT_SOURCE_DIR}/stdlib/materials.csg ${PROJECT_SOURCE_DIR}/stdlib/operators.csg
  ${PROJECT_SOURCE_DIR}/stdlib/primitives.csg ${PROJECT_SOURCE_DIR}/stdlib/transforms.csg)
set(csg_kernel_gen ${CMAKE_CURRENT_BINARY_DIR}/gen)

function(csg_kernel_sources out list_file)
  set(sources "")
  set(entries "")
  foreach(scene ${ARGN})
    set(base ${csg_kernel_gen}/${scene})
    if(NOT TARGET csg_kernel_gen_${scene})
      add_custom_command(OUTPUT ${base}.cpp ${base}.hpp
        COMMAND ${CMAKE_COMMAND} -E make_directory ${csg_kernel_gen}
        COMMAND $<TARGET_FILE:csgc> compile ${PROJECT_SOURCE_DIR}/examples/paper/${scene}.csg --emit cpp
                -o ${base} --prefix ${scene}
        DEPENDS csgc ${PROJECT_SOURCE_DIR}/examples/paper/${scene}.csg ${csg_kernel_stdlib}
        COMMENT "csgc compile --emit cpp ${scene}"
        VERBATIM)
      add_custom_target(csg_kernel_gen_${scene} DEPENDS ${base}.cpp ${base}.hpp)
    endif()
    list(APPEND sources ${base}.cpp)
    string(APPEND entries "CSG_KERNEL(${scene})\n")
  endforeach()
  file(CONFIGURE OUTPUT ${list_file} CONTENT "${entries}")
  set(${out} ${sources} PARENT_SCOPE)
endfunction()

# The flags docs/kernel-abi.md documents, plus the project's warning set.
set(csg_kernel_flags -Wall -Wextra -Werror -O2 -ffp-contract=off)

csg_kernel_sources(csg_kernel_avx2_sources ${CMAKE_CURRENT_BINARY_DIR}/avx2_kernels.inc ${csg_kernel_scenes})
add_library(csg_kernels_avx2 OBJECT ${csg_kernel_avx2_sources})
target_compile_options(csg_kernels_avx2 PRIVATE ${csg_kernel_flags} -mavx2 -mfma)
target_include_directories(csg_kernels_avx2 PRIVATE ${csg_kernel_gen})
target_link_libraries(csg_kernels_avx2 PRIVATE csg_runtime_headers csg_defaults)

add_executable(csg_kernel_tests kernel_conformance_test.cpp $<TARGET_OBJECTS:csg_kernels_avx2>)
target_compile_definitions(csg_kernel_tests PRIVATE
  CSG_KERNEL_LIST="${CMAKE_CURRENT_BINARY_DIR}/avx2_kernels.inc"
  CSG_KERNEL_GEN_DIR="${csg_kernel_gen}"
  CSG_PAPER_DIR="${PROJECT_SOURCE_DIR}/examples/paper")
target_link_libraries(csg_kernel_tests PRIVATE csg_driver GTest::gtest_main csg_defaults)
gtest_discover_tests(csg_kernel_tests PROPERTIES LABELS kernel)

csg_kernel_sources(csg_kernel_portable_sources ${CMAKE_CURRENT_BINARY_DIR}/portable_kernels.inc
                   ${csg_kernel_portable_scenes})
add_library(csg_kernels_portable OBJECT ${csg_kernel_portable_sources})
target_compile_options(csg_kernels_portable PRIVATE ${csg_kernel_flags} -march=x86-64)
target_include_directories(csg_kernels_portable PRIVATE ${csg_kernel_gen})
target_link_libraries(csg_kernels_portable PRIVATE csg_runtime_headers csg_defaults)

add_executable(csg_kernel_portable_tests kernel_conformance_test.cpp $<TARGET_OBJECTS:csg_kernels_portable>)
target_compile_definitions(csg_kernel_portable_tests PRIVATE
  CSG_KERNEL_LIST="${CMAKE_CURRENT_BINARY_DIR}/portable_kernels.inc"
  CSG_KERNEL_GEN_DIR="${csg_kernel_gen}"
  CSG_PAPER_DIR="${PROJECT_SOURCE_DIR}/examples/paper")
target_link_libraries(csg_kernel_portable_tests PRIVATE csg_driver GTest::gtest_main csg_defaults)
gtest_discover_tests(csg_kernel_portable_tests TEST_PREFIX portable. PROPERTIES LABELS kernel)

# The IEEE 1788 vectors through generated code (ia_vectors_test.cpp): one
# kernel per op of ia_ops.csg, SCENE:OP (OP the IR op the scene compiles to).
set(csg_ia_op_kernels
  op_add:add op_sub:sub op_mul:mul op_div:div op_neg:neg op_recip:recip op_sqr:sqr op_sqrt:sqrt op_pow:pow
  op_exp:exp op_log:log op_sin:sin op_cos:cos op_tan:tan op_atan2:atan2 op_abs:abs op_sign:sign op_min:min
  op_max:max op_floor:floor op_pown_m8:pown:-8 op_pown_m7:pown:-7 op_pown_m3:pown:-3 op_pown_m2:pown:-2
  op_pown_3:pown:3 op_pown_7:pown:7 op_pown_8:pown:8
  op_asin:asin op_acos:acos op_atan:atan op_sinh:sinh op_cosh:cosh op_tanh:tanh op_ceil:ceil op_trunc:trunc op_log10:log10)
set(csg_ia_gen ${CMAKE_CURRENT_BINARY_DIR}/gen_ia)
set(csg_ia_ops_file ${CMAKE_CURRENT_SOURCE_DIR}/ia_ops.csg)
# One translation unit holds every kernel, each in a namespace of its own
# after the headers any kernel includes (their guards keep them out of the
# namespaces): the headers, not the one-op kernels, are what a compile costs.
set(csg_ia_unity "// Generated by tests/kernels/CMakeLists.txt.\n#include <cmath>\n#include <cstddef>\n#include <cstdint>\n#include <limits>\n")
foreach(h kernel.h interval/elementary.hpp interval/simd_elementary.hpp interval/blend.hpp interval/simd_blend.hpp
          dual.hpp kernel_support.hpp kernel_support8.hpp point_ops.hpp)
  string(APPEND csg_ia_unity "#include \"csg/${h}\"\n")
endforeach()
set(csg_ia_list "")
set(csg_ia_sources "")
foreach(entry ${csg_ia_op_kernels})
  string(FIND ${entry} ":" colon)
  string(SUBSTRING ${entry} 0 ${colon} scene)
  math(EXPR after "${colon} + 1")
  string(SUBSTRING ${entry} ${after} -1 op)
  add_custom_command(OUTPUT ${csg_ia_gen}/${scene}.cpp ${csg_ia_gen}/${scene}.hpp
    COMMAND ${CMAKE_COMMAND} -E make_directory ${csg_ia_gen}
    COMMAND $<TARGET_FILE:csgc> compile ${csg_ia_ops_file} --scene ${scene} --emit cpp -o ${csg_ia_gen}/${scene}
            --prefix ia_${scene}
    DEPENDS csgc ${csg_ia_ops_file}
    COMMENT "csgc compile --emit cpp ia_ops.csg --scene ${scene}"
    VERBATIM)
  list(APPEND csg_ia_sources ${csg_ia_gen}/${scene}.cpp)
  string(APPEND csg_ia_unity "namespace ia_${scene} {\n#include \"${scene}.cpp\"\n}\n")
  string(APPEND csg_ia_list "CSG_IA_KERNEL(${scene}, \"${op}\")\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/ia_kernels_unity.cpp CONTENT "${csg_ia_unity}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/ia_kernels.inc CONTENT "${csg_ia_list}")
# The generated files are the target's (so they are generated first), compiled only through the unity file.
set_source_files_properties(${csg_ia_sources} PROPERTIES HEADER_FILE_ONLY ON)
add_library(csg_ia_kernels OBJECT ${CMAKE_CURRENT_BINARY_DIR}/ia_kernels_unity.cpp ${csg_ia_sources})
target_compile_options(csg_ia_kernels PRIVATE ${csg_kernel_flags} -mavx2 -mfma)
target_include_directories(csg_ia_kernels PRIVATE ${csg_ia_gen})
target_link_libraries(csg_ia_kernels PRIVATE csg_runtime_headers csg_defaults)

add_executable(csg_kernel_ia_vectors_tests ia_vectors_test.cpp $<TARGET_OBJECTS:csg_ia_kernels>)
target_compile_definitions(csg_kernel_ia_vectors_tests PRIVATE CSG_IA_VECTORS_DIR="${CSG_TEST_DATA_DIR}/ia-vectors")
target_include_directories(csg_kernel_ia_vectors_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR}
                           ${PROJECT_SOURCE_DIR}/tests/unit/interval)
target_link_libraries(csg_kernel_ia_vectors_tests PRIVATE csg_runtime_headers GTest::gtest_main csg_defaults)
gtest_discover_tests(csg_kernel_ia_vectors_tests PROPERTIES LABELS "kernel;interval")
