# csg_sema: name resolution, typechecking and constant evaluation.
add_library(csg_sema STATIC
  binding.cpp
  builtins.cpp
  check_array.cpp
  check_call.cpp
  check_expr.cpp
  check_types.cpp
  hyperfun_names.cpp
  local_scopes.cpp
  consteval.cpp
  scope.cpp
  sema.cpp
  suggest.cpp)
target_link_libraries(csg_sema PUBLIC csg_frontend csg_support PRIVATE fmt::fmt csg_defaults)
