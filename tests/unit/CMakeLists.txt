# One directory per module under test.
add_subdirectory(interval)
add_subdirectory(frontend)
add_subdirectory(ir)
add_subdirectory(passes)
add_subdirectory(sema)
add_subdirectory(lower)
add_subdirectory(backend)
add_subdirectory(kernel)
