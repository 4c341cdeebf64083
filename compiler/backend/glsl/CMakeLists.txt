# csg_backend_glsl: IR -> the scene part of a GL 4.5 program (docs/glsl-backend.md;
# the GL renderer appends its ray casting, runtime/render/gl). The prelude
# is real GLSL, embedded at build time; list the files one by one (no globs).
# It prints through the shared C-like printer (../c_like).

# File order matters: a section's requirements come from earlier or the same file.
csg_embed_files(csg_glsl_prelude_files NAMESPACE csg_glsl_prelude BASE ${CMAKE_CURRENT_SOURCE_DIR}/prelude
  FILES
    ${CMAKE_CURRENT_SOURCE_DIR}/prelude/ia_core.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/prelude/point.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/prelude/ia_transcendental.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/prelude/ia_elementary.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/prelude/ia_misc.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/prelude/ia_ray.glsl)

add_library(csg_backend_glsl STATIC
  glsl_backend.cpp
  glsl_target.cpp
  pown.cpp
  prelude.cpp)
target_include_directories(csg_backend_glsl PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(csg_backend_glsl
  PUBLIC csg_ir csg_backend_c_like
  PRIVATE csg_defaults csg_glsl_prelude_files)
