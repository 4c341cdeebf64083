add_subdirectory(csgc)
