# csg/kernel.h compiles as strict C99 (the ABI promises C apps can include it).
add_library(test_kernel_h_c99 OBJECT kernel_h_c99.c)
set_target_properties(test_kernel_h_c99 PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(test_kernel_h_c99 PRIVATE -Wall -Wextra -Werror -pedantic-errors)
target_link_libraries(test_kernel_h_c99 PRIVATE csg_runtime_headers)
# The headers every generated kernel includes stay free of the elementary functions.
add_library(test_kernel_support_lean OBJECT kernel_support_lean.cpp)
target_link_libraries(test_kernel_support_lean PRIVATE csg_runtime_headers csg_defaults)
