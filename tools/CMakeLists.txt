add_subdirectory(csgc)
add_subdirectory(imgcompare)
