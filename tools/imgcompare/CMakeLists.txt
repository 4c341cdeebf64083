# csg-imgcompare: compares two frames (PNG or EXR) against thresholds.
add_executable(csg-imgcompare imgcompare.cpp)
target_link_libraries(csg-imgcompare PRIVATE csg_image csg_defaults)
