# csg_kernel_build: generated kernel source -> .so/.o/.a through the system
# compiler (posix_spawn), with the on-disk cache (docs/kernel-abi.md).
add_library(csg_kernel_build STATIC toolchain.cpp kernel_cache.cpp)
target_include_directories(csg_kernel_build PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(csg_kernel_build PRIVATE
  CSG_SOURCE_RUNTIME_INCLUDE="${PROJECT_SOURCE_DIR}/runtime/include")
target_link_libraries(csg_kernel_build PUBLIC csg_support PRIVATE csg_defaults)
