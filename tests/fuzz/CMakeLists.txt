# fuzz_parser_replay (always): replays files through the fuzz entry point with
# any compiler. fuzz_parser (CSG_BUILD_FUZZ, clang): the libFuzzer target.
add_executable(fuzz_parser_replay fuzz_parser.cpp fuzz_replay_main.cpp)
target_link_libraries(fuzz_parser_replay PRIVATE csg_frontend csg_defaults)

if(CSG_BUILD_TESTS)
  file(GLOB_RECURSE csg_fuzz_inputs CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/corpus/*
    ${PROJECT_SOURCE_DIR}/tests/malformed/*.csg)
  add_test(NAME fuzz_parser_replay COMMAND fuzz_parser_replay ${csg_fuzz_inputs})
  set_tests_properties(fuzz_parser_replay PROPERTIES LABELS fuzz)
endif()

if(CSG_BUILD_FUZZ)
  add_executable(fuzz_parser fuzz_parser.cpp)
  target_link_libraries(fuzz_parser PRIVATE csg_frontend csg_defaults)
  target_compile_options(fuzz_parser PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_parser PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
