# csg_backend_cpp: IR -> the C++ source of a kernel for the C ABI of
# csg/kernel.h (docs/kernel-abi.md), through the shared C-like printer.
add_library(csg_backend_cpp STATIC
  cpp_backend.cpp
  cpp_target.cpp)
target_include_directories(csg_backend_cpp PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(csg_backend_cpp
  PUBLIC csg_ir csg_backend_c_like
  PRIVATE csg_defaults csg_support)
