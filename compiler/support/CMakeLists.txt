add_library(csg_support INTERFACE)
target_include_directories(csg_support INTERFACE ${PROJECT_SOURCE_DIR})
# compiler/support/version.hpp: the version in one place (project()).
configure_file(version.hpp.in ${PROJECT_BINARY_DIR}/generated/compiler/support/version.hpp @ONLY)
target_include_directories(csg_support INTERFACE ${PROJECT_BINARY_DIR}/generated)
