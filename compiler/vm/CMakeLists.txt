# csg_vm: .vm files (fidget's and libfive's SSA text format) -> ir::Module.
add_library(csg_vm STATIC vm_reader.cpp)
target_include_directories(csg_vm PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(csg_vm PUBLIC csg_ir csg_frontend PRIVATE csg_defaults fmt::fmt)
