# The .vm reader (compiler/vm): opcodes, compare and mod semantics, constants'
# enclosures, located errors, and the models of tests/data/vm through the driver.
add_executable(vm_tests vm_reader_test.cpp vm_models_test.cpp)
target_link_libraries(vm_tests PRIVATE csg_vm csg_driver csg_ir csg_defaults GTest::gtest_main)
target_compile_definitions(vm_tests PRIVATE CSG_VM_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/vm")
gtest_discover_tests(vm_tests PROPERTIES LABELS vm)
