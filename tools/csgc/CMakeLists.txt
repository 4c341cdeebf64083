add_executable(csgc main.cpp check.cpp compile.cpp eval.cpp evaluator.cpp batch_input.cpp output.cpp)
target_link_libraries(csgc PRIVATE csg_driver CLI11::CLI11 csg_defaults)
set_target_properties(csgc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
