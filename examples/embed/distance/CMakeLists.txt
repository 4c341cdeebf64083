# A distance and collision query over a csgc kernel: an outside project that
# knows csgc only through find_package(csgc).
cmake_minimum_required(VERSION 3.20)
project(csgc_distance_example LANGUAGES CXX)

find_package(csgc CONFIG REQUIRED)

csgc_add_kernel(distance_model model.csg SCENE main)
add_executable(distance main.cpp)
target_compile_features(distance PRIVATE cxx_std_17)
target_link_libraries(distance PRIVATE distance_model)
