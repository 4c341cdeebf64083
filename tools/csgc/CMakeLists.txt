add_executable(csgc main.cpp check.cpp compile.cpp eval.cpp evaluator.cpp render.cpp bench.cpp
  render_options.cpp option_checks.cpp batch_input.cpp output.cpp sandbox_option.cpp build.cpp depfile.cpp)
target_link_libraries(csgc PRIVATE csg_driver csg_ir_field csg_kernel_build csg_render_kernel csg_backend_glsl
                                   csg_backend_cpp csg_image CLI11::CLI11 csg_defaults)
set_target_properties(csgc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_sources(csgc PRIVATE mesh.cpp)
target_link_libraries(csgc PRIVATE csg_mesh_io csg_ir_field)
target_sources(csgc PRIVATE view.cpp)
target_link_libraries(csgc PRIVATE csg_viewer)
