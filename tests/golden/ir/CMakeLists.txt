add_executable(csg_ir_golden golden_runner.cpp)
target_link_libraries(csg_ir_golden PRIVATE csg_passes csg_defaults)

# One ctest per input; regenerate with `csg_ir_golden --update FILE...` (docs/ir.md).
set(CSG_IR_GOLDEN_INPUTS
  sphere_cleanup.csgir
  pown_chain.csgir
  select_fold.csgir
  no_unsound_rewrites.csgir
  cse_commutative.csgir
  fail_unknown_op.csgir)
foreach(input IN LISTS CSG_IR_GOLDEN_INPUTS)
  add_test(NAME golden.ir.${input}
           COMMAND csg_ir_golden ${CMAKE_CURRENT_SOURCE_DIR}/${input})
  set_tests_properties(golden.ir.${input} PROPERTIES LABELS golden)
endforeach()
