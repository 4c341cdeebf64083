# OSMesa only, never libGL: every GL entry point comes from OSMesaGetProcAddress.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# The GL plumbing: context, loader, shader build, banded draw and readback.
add_library(csg_gl_osmesa STATIC gl_loader.cpp gl_context.cpp gl_shader.cpp gl_draw.cpp)
target_include_directories(csg_gl_osmesa PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(csg_gl_osmesa PUBLIC PkgConfig::OSMESA PRIVATE csg_defaults)

# RenderJob -> emit_glsl -> OSMesa -> image::Image.
add_library(csg_render_glsl STATIC glsl_renderer.cpp)
target_link_libraries(csg_render_glsl PUBLIC csg_render_core csg_gl_osmesa
                      PRIVATE csg_backend_glsl csg_support csg_defaults)
