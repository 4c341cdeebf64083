add_subdirectory(interval)
