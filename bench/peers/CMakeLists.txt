# peer_compare: bench/peers/run.sh's image check, csgc's output against fidget's.
add_executable(peer_compare peer_compare.cpp)
target_link_libraries(peer_compare PRIVATE csg_image csg_defaults)
