# csgc view: the GLFW window, ImGui and the window's libGL, kept out of the
# headless OSMesa/EGL libraries (runtime/render/gl; platform-notes: a binary
# binding plain gl* calls to both loses one of them). Every GL call here and
# in the renderer goes through glfwGetProcAddress.
find_package(glfw3 3.3 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(csg_viewer STATIC viewer.cpp script.cpp live_scene.cpp file_watcher.cpp camera_controls.cpp)
target_include_directories(csg_viewer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(csg_viewer PUBLIC csg_driver PRIVATE csg_render_glsl csg_image glfw PkgConfig::IMGUI csg_defaults)
