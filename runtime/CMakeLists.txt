# Runtime support shared by the interpreter and generated kernels.

# Header-only interval arithmetic (csg/interval.hpp, csg/interval_simd.hpp).
add_library(csg_runtime_headers INTERFACE)
target_include_directories(csg_runtime_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

add_subdirectory(image)   # csg_image: PNG, EXR, compare
add_subdirectory(render)  # camera, the CPU reference renderer, the OSMesa GLSL renderer
add_subdirectory(mesh)    # csg_mesh, csg_mesh_io: meshes from a Field
