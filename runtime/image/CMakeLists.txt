# csg_image: PNG and EXR files for rendered frames, and frame comparison.
find_package(PNG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)

add_library(csg_image STATIC atomic_file.cpp png_io.cpp exr_io.cpp compare.cpp)
target_include_directories(csg_image PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(csg_image PUBLIC PNG::PNG OpenEXR::OpenEXR PRIVATE csg_defaults)
