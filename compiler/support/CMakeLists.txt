add_library(csg_support INTERFACE)
target_include_directories(csg_support INTERFACE ${PROJECT_SOURCE_DIR})
