add_library(csg_ir STATIC
  ir.cpp
  builder.cpp
  printer.cpp
  parser.cpp
  verifier.cpp
  fold.cpp
  interpreter.cpp)
target_include_directories(csg_ir PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(csg_ir PUBLIC csg_support csg_runtime_headers PRIVATE csg_defaults)
