add_library(csg_passes STATIC
  const_fold.cpp
  simplify.cpp
  cse.cpp
  dce.cpp
  pipeline.cpp)
target_link_libraries(csg_passes PUBLIC csg_ir PRIVATE csg_defaults)
