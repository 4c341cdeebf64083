# csg_render_kernel: the loader of compiled kernels (csg/kernel.h) and the
# Field over one. Depends on render/core, the runtime headers and libdl only.
add_library(csg_render_kernel STATIC kernel_loader.cpp kernel_field.cpp)
target_link_libraries(csg_render_kernel PUBLIC csg_render_core csg_runtime_headers ${CMAKE_DL_LIBS}
                                        PRIVATE csg_defaults)
