add_library(csg_ir STATIC
  ir.cpp
  builder.cpp
  printer.cpp
  parser.cpp
  verifier.cpp
  fold.cpp
  liveness.cpp
  interpreter.cpp
  bounds.cpp)
target_include_directories(csg_ir PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(csg_ir PUBLIC csg_support csg_runtime_headers csg_render_core PRIVATE csg_defaults)

# The interpreter behind the renderers' Field interface, and the scene
# description renderers take: the compiler's side of the runtime wall.
add_library(csg_ir_field STATIC interpreter_field.cpp)
target_link_libraries(csg_ir_field PUBLIC csg_ir PRIVATE csg_defaults)
