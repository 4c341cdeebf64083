# csg_mesh: interval-culled octree dual contouring over a Field (docs/mesh.md).
# Depends only on runtime/render/core and runtime/include.
add_library(csg_mesh STATIC mesh.cpp block_walk.cpp group_sample.cpp qef.cpp quad_split.cpp)
target_include_directories(csg_mesh PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(csg_mesh PUBLIC csg_render_core PRIVATE csg_defaults)

# csg_mesh_io: STL, OBJ and PLY files, written atomically (csg_image's helper).
add_library(csg_mesh_io STATIC mesh_io.cpp)
target_link_libraries(csg_mesh_io PUBLIC csg_mesh PRIVATE csg_image csg_defaults)
