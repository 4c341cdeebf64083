add_subdirectory(interval)
add_subdirectory(eval)
