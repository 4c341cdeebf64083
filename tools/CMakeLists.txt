add_subdirectory(viewer)
add_subdirectory(csgc)
add_subdirectory(imgcompare)
