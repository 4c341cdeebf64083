cmake_minimum_required(VERSION 3.25)
project(csgc VERSION 0.1.0 LANGUAGES C CXX)

# Options are prefixed; no global compile flags are set here (see cmake/CsgWarnings.cmake).
option(CSG_BUILD_TESTS "Build the test suites" ON)
option(CSG_BUILD_BENCH "Build the benchmarks" ON)
option(CSG_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(CSG_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(cmake/CsgWarnings.cmake)
include(cmake/CsgEmbed.cmake)
include(cmake/CsgWall.cmake)
include(cmake/CsgPackage.cmake)

find_package(fmt CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_subdirectory(runtime)
add_subdirectory(compiler)
add_subdirectory(tools)
csg_check_runtime_wall()  # runtime/ never links compiler/ (cmake/CsgWall.cmake)
csg_install_package()     # cmake --install: csgc, runtime headers, find_package(csgc)

if(CSG_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(CSG_BUILD_FUZZ AND NOT CSG_BUILD_TESTS)
  add_subdirectory(tests/fuzz)  # the fuzz preset builds only the fuzz targets
endif()
if(CSG_BUILD_BENCH)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(bench)
endif()
