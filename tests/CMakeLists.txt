# Test suites, one directory each; ctest labels follow the directory names.
set(CSG_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder (reference, ia-vectors)")
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_subdirectory(unit)
add_subdirectory(golden)
add_subdirectory(fuzz)

# Every malformed input gets a located error in under a second (3 s under
# the sanitizers, which run several times slower), never an internal error.
if(CSG_SANITIZE)
  set(csg_malformed_limit 3.0)
else()
  set(csg_malformed_limit 1.0)
endif()
add_test(NAME malformed_catalogue
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/malformed/run_catalogue.py
                 $<TARGET_FILE:csgc> ${CMAKE_CURRENT_SOURCE_DIR}/malformed ${csg_malformed_limit})
set_tests_properties(malformed_catalogue PROPERTIES LABELS malformed)
