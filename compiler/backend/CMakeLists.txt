add_subdirectory(glsl)  # csg_backend_glsl
