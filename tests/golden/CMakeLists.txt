add_subdirectory(ir)

# .csg inputs carrying `// CHECK:`, `// EXPECT:` and `// EVAL:` lines;
# `run_golden.py CSGC DIR --update` regenerates EXPECT and EVAL lines.
add_test(NAME golden_csg
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.py
                 $<TARGET_FILE:csgc> ${CMAKE_CURRENT_SOURCE_DIR}/csg)
set_tests_properties(golden_csg PROPERTIES LABELS golden)
