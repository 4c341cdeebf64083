# csg_lower: AST -> IR (inlining, closures, scalarized vectors, conditions).
add_library(csg_lower STATIC
  arrays.cpp
  calls.cpp
  closures.cpp
  conditions.cpp
  emitter.cpp
  env.cpp
  eval_expr.cpp
  lower.cpp
  placement.cpp)
target_link_libraries(csg_lower PUBLIC csg_sema csg_ir csg_support PRIVATE csg_defaults)
