# csg_frontend: sources, diagnostics, lexer, parser, AST dump, module loader.
# The stdlib modules are embedded; list them one by one (no globs).
csg_embed_files(csg_stdlib_files NAMESPACE csg_stdlib BASE ${PROJECT_SOURCE_DIR}/stdlib
  FILES
    ${PROJECT_SOURCE_DIR}/stdlib/primitives.csg
    ${PROJECT_SOURCE_DIR}/stdlib/operators.csg
    ${PROJECT_SOURCE_DIR}/stdlib/transforms.csg
    ${PROJECT_SOURCE_DIR}/stdlib/materials.csg
    ${PROJECT_SOURCE_DIR}/stdlib/colour.csg
    ${PROJECT_SOURCE_DIR}/stdlib/repeat.csg
    ${PROJECT_SOURCE_DIR}/stdlib/shapes2d.csg)

add_library(csg_frontend STATIC
  source.cpp
  diag.cpp
  decimal.cpp
  lexer.cpp
  parser.cpp
  ast.cpp
  ast_dump.cpp
  source_printer.cpp
  source_reader.cpp
  loader.cpp
  hyperfun/hf_parser.cpp
  hyperfun/hf_translate.cpp
  hyperfun/hf_library.cpp
  hyperfun/hf_reader.cpp)
target_include_directories(csg_frontend PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(csg_frontend
  PUBLIC csg_support
  PRIVATE csg_defaults fmt::fmt csg_stdlib_files)

# Coverage instrumentation for the libFuzzer targets (tests/fuzz); whatever
# links the instrumented library then needs the same runtimes.
if(CSG_BUILD_FUZZ)
  target_compile_options(csg_frontend PRIVATE ${CSG_FUZZ_COMPILE_FLAGS})
  target_link_options(csg_frontend INTERFACE -fsanitize=fuzzer-no-link,address,undefined)
endif()
