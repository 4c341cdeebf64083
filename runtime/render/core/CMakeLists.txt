# What every renderer shares: the camera, the render job, shading, the scene
# description and the Field interface. Depends only on runtime/include (and
# the header-only frame struct of runtime/image, which pixel_record.hpp fills).
add_library(csg_render_core STATIC camera.cpp shading.cpp surface_shading.cpp ray_clip.cpp cut_face.cpp segment_bisection.cpp
  placed_field.cpp instance_bvh.cpp instance_walk.cpp)
target_include_directories(csg_render_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(csg_render_core PUBLIC csg_runtime_headers PRIVATE csg_defaults)
