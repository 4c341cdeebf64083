# csg_embed_files(TARGET NAME FILES f1 f2 ...): turns real source files (stdlib
# .csg modules, GLSL/C++ preludes) into a generated C++ table so the binaries
# carry them; edits to the files rebuild the table.
function(csg_embed_files target)
  cmake_parse_arguments(ARG "" "NAMESPACE;BASE" "FILES" ${ARGN})
  set(out_cpp ${CMAKE_CURRENT_BINARY_DIR}/${target}_embedded.cpp)
  set(abs_files)
  foreach(f IN LISTS ARG_FILES)
    get_filename_component(a ${f} ABSOLUTE)
    list(APPEND abs_files ${a})
  endforeach()
  # A list cannot cross the command line intact: join it with '|'.
  string(REPLACE ";" "|" files_arg "${abs_files}")
  add_custom_command(OUTPUT ${out_cpp}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out_cpp} -DNAMESPACE=${ARG_NAMESPACE}
            -DBASE=${ARG_BASE} "-DFILES=${files_arg}"
            -P ${PROJECT_SOURCE_DIR}/cmake/CsgEmbedScript.cmake
    DEPENDS ${abs_files} ${PROJECT_SOURCE_DIR}/cmake/CsgEmbedScript.cmake
    COMMENT "Embedding ${target} files" VERBATIM)
  add_library(${target} STATIC ${out_cpp})
  target_link_libraries(${target} PRIVATE csg_defaults)
endfunction()
