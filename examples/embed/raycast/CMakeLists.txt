# A C99 ray caster over a csgc kernel's ray-segment entry point: an outside
# project that knows csgc only through find_package(csgc).
cmake_minimum_required(VERSION 3.20)
project(csgc_raycast_example LANGUAGES C CXX)

find_package(csgc CONFIG REQUIRED)
find_package(PNG REQUIRED)

csgc_add_kernel(raycast_model model.csg)
add_executable(raycast main.c)
set_target_properties(raycast PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(raycast PRIVATE raycast_model PNG::PNG m)
