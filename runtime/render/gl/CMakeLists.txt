# OSMesa and EGL dlopen'ed at first use (osmesa_library.hpp says why), never libGL: every GL entry point comes from
# the active API's GetProcAddress (OSMesaGetProcAddress or eglGetProcAddress).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# The GL plumbing: contexts, loader, shader build, banded draw and readback.
add_library(csg_gl_osmesa STATIC gl_loader.cpp gl_context.cpp osmesa_binding.cpp osmesa_library.cpp egl_library.cpp egl_binding.cpp
            gl_shader.cpp gl_draw.cpp gl_session.cpp)
target_include_directories(csg_gl_osmesa PUBLIC ${PROJECT_SOURCE_DIR})
# OSMesa's headers only: the library is dlopen'ed.
target_include_directories(csg_gl_osmesa PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(csg_gl_osmesa PRIVATE ${CMAKE_DL_LIBS} csg_defaults)

# An emitted program (text) + SceneDesc + RenderJob -> OSMesa or EGL -> image::Image.
add_library(csg_render_glsl STATIC glsl_renderer.cpp)
target_link_libraries(csg_render_glsl PUBLIC csg_render_core csg_image csg_gl_osmesa PRIVATE csg_defaults)

# The renderer's GLSL (ray bisection, shading, the fragment entry), appended
# to the backend's scene part. File order is the order in the shader.
csg_embed_files(csg_gl_render_logic_files STANDALONE NAMESPACE csg_gl_render_logic BASE ${CMAKE_CURRENT_SOURCE_DIR}/glsl
  FILES
    ${CMAKE_CURRENT_SOURCE_DIR}/glsl/render_ray.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/glsl/render_shade.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/glsl/render_main.glsl)
add_library(csg_gl_render_logic STATIC glsl_render_logic.cpp)
target_include_directories(csg_gl_render_logic PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(csg_gl_render_logic PRIVATE csg_defaults csg_gl_render_logic_files)
