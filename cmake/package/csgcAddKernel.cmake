# csgc_add_kernel(TARGET FILE.csg [SCENE NAME] [PREFIX P] [PORTABLE])
#
# A static library TARGET holding one scene's kernel, generated at build time
# by `csgc compile --emit cpp` and linked to csgc::runtime. Its include
# directory has TARGET.hpp, which declares `const csg_kernel* csg_kernel_P(void)`
# (P: PREFIX, else TARGET made a C identifier). csgc re-runs when FILE or any
# file it imports changes (a depfile). The kernel is built with -mavx2 -mfma
# unless PORTABLE is given (then the 8-lane entry points use portable lanes).
function(csgc_add_kernel target file)
  cmake_parse_arguments(PARSE_ARGV 2 ARG "PORTABLE" "SCENE;PREFIX" "")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "csgc_add_kernel(${target}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_PREFIX)
    string(MAKE_C_IDENTIFIER "${target}" ARG_PREFIX)
  endif()
  get_filename_component(source "${file}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/${target}.csgc")
  set(base "${out_dir}/${target}")
  set(scene_args)
  if(ARG_SCENE)
    set(scene_args --scene "${ARG_SCENE}")
  endif()
  file(MAKE_DIRECTORY "${out_dir}")
  add_custom_command(
    OUTPUT "${base}.cpp" "${base}.hpp"
    COMMAND csgc::csgc compile "${source}" --emit cpp -o "${base}" --prefix "${ARG_PREFIX}"
            ${scene_args} --depfile "${base}.d"
    DEPENDS "${source}" csgc::csgc
    DEPFILE "${base}.d"
    COMMENT "csgc: kernel ${target} from ${file}"
    VERBATIM)
  add_library(${target} STATIC "${base}.cpp" "${base}.hpp")
  target_include_directories(${target} PUBLIC "${out_dir}")
  target_link_libraries(${target} PUBLIC csgc::runtime)
  target_compile_features(${target} PRIVATE cxx_std_17)
  if(NOT ARG_PORTABLE)
    target_compile_options(${target} PRIVATE -mavx2 -mfma)
  endif()
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON LINKER_LANGUAGE CXX)
endfunction()
