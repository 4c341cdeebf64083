# The interval tape VM (docs/eval.md): tapes with slot allocation, the VM
# over batches, specialization, and TapeField (a render::Field).
add_library(csg_eval STATIC
  tape.cpp
  vm_points.cpp
  vm_boxes.cpp
  vm_boxes8.cpp
  vm_gradients.cpp
  tape_field.cpp)
target_include_directories(csg_eval PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(csg_eval PUBLIC csg_ir csg_render_core PRIVATE csg_defaults)

# Only the 8-lane file is built for AVX2: no other file includes
# csg/interval_simd.hpp, whose backends live in distinct inline namespaces.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mavx2 CSG_EVAL_HAVE_MAVX2)
if(CSG_EVAL_HAVE_MAVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  option(CSG_EVAL_AVX2 "Build the tape VM's 8-lane boxes for AVX2 (checked at run time)" ON)
else()
  set(CSG_EVAL_AVX2 OFF)
endif()
if(CSG_EVAL_AVX2)
  set_source_files_properties(vm_boxes8.cpp PROPERTIES COMPILE_OPTIONS -mavx2)
endif()
