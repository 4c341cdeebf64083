# csg_embed_files(TARGET NAMESPACE ns BASE dir FILES f1 f2 ...): turns real
# source files (stdlib .csg modules, GLSL/C++ preludes) into a generated C++
# table so the binaries carry them; edits to the files rebuild the table.
# Users include "TARGET_embedded.hpp": ns::kFiles[ns::kFileCount], each a
# csg::EmbeddedFile (compiler/support/embedded_file.hpp). With STANDALONE
# (for runtime/, which must not link the compiler's csg_support) each is an
# ns::File of the same shape, declared in the generated header itself.
function(csg_embed_files target)
  cmake_parse_arguments(ARG "STANDALONE" "NAMESPACE;BASE" "FILES" ${ARGN})
  set(out_cpp ${CMAKE_CURRENT_BINARY_DIR}/${target}_embedded.cpp)
  set(out_hpp ${CMAKE_CURRENT_BINARY_DIR}/${target}_embedded.hpp)
  set(abs_files)
  foreach(f IN LISTS ARG_FILES)
    get_filename_component(a ${f} ABSOLUTE)
    list(APPEND abs_files ${a})
  endforeach()
  # A list cannot cross the command line intact: join it with '|'.
  string(REPLACE ";" "|" files_arg "${abs_files}")
  add_custom_command(OUTPUT ${out_cpp} ${out_hpp}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out_cpp} -DOUT_HPP=${out_hpp} -DNAMESPACE=${ARG_NAMESPACE}
            -DBASE=${ARG_BASE} "-DFILES=${files_arg}" -DSTANDALONE=${ARG_STANDALONE}
            -P ${PROJECT_SOURCE_DIR}/cmake/CsgEmbedScript.cmake
    DEPENDS ${abs_files} ${PROJECT_SOURCE_DIR}/cmake/CsgEmbedScript.cmake
    COMMENT "Embedding ${target} files" VERBATIM)
  add_library(${target} STATIC ${out_cpp} ${out_hpp})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
  if(ARG_STANDALONE)
    target_link_libraries(${target} PRIVATE csg_defaults)
  else()
    target_link_libraries(${target} PUBLIC csg_support PRIVATE csg_defaults)
  endif()
endfunction()
