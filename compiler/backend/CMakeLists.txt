# IR -> source. One shared C-like printer; a target per language.
add_subdirectory(c_like)  # csg_backend_c_like: SSA statements through a table of op spellings
add_subdirectory(glsl)    # csg_backend_glsl: the ray-casting fragment shader
add_subdirectory(cpp)     # csg_backend_cpp: the SIMD C++ kernel for the C ABI
