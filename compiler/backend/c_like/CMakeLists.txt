# csg_backend_c_like: the SSA printer shared by the GLSL and (later) C++ backends.
add_library(csg_backend_c_like STATIC c_like_printer.cpp)
target_include_directories(csg_backend_c_like PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(csg_backend_c_like PUBLIC csg_ir PRIVATE csg_defaults)
