# The cpu renderer (runtime/render/cpu) over the interpreter's Field.
add_executable(render_cpu_test cpu_renderer_test.cpp leaf_refine_test.cpp)
target_link_libraries(render_cpu_test PRIVATE csg_test_compile csg_render_cpu csg_driver csg_ir_field GTest::gtest_main csg_defaults)
gtest_discover_tests(render_cpu_test PROPERTIES LABELS render)

# ThreadSanitizer: the renderer's and render/core's sources built into one
# small program with -fsanitize=thread (only here: TSan must see every
# thread-touching line, and mixing it with the ASan preset is impossible).
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS -fsanitize=thread)
set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=thread)
check_cxx_source_compiles("int main() { return 0; }" CSG_HAVE_TSAN)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(CSG_HAVE_TSAN AND NOT CSG_SANITIZE)
  find_package(Threads REQUIRED)
  set(csg_cpu_dir ${PROJECT_SOURCE_DIR}/runtime/render/cpu)
  set(csg_core_dir ${PROJECT_SOURCE_DIR}/runtime/render/core)
  add_executable(render_cpu_tsan tsan_render.cpp
    ${csg_cpu_dir}/packet_caster.cpp ${csg_cpu_dir}/leaf_refine.cpp ${csg_cpu_dir}/tile_caster.cpp ${csg_cpu_dir}/render_cpu.cpp
    ${csg_cpu_dir}/instance_tiles.cpp
    ${csg_core_dir}/camera.cpp ${csg_core_dir}/shading.cpp ${csg_core_dir}/surface_shading.cpp
    ${csg_core_dir}/ray_clip.cpp ${csg_core_dir}/cut_face.cpp ${csg_core_dir}/instance_bvh.cpp
    ${csg_core_dir}/instance_walk.cpp ${csg_core_dir}/placed_field.cpp)
  target_include_directories(render_cpu_tsan PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(render_cpu_tsan PRIVATE -fsanitize=thread -O1 -g)
  target_link_options(render_cpu_tsan PRIVATE -fsanitize=thread)
  target_link_libraries(render_cpu_tsan PRIVATE csg_runtime_headers Threads::Threads csg_warnings csg_strict_fp)
  add_test(NAME render_cpu_tsan COMMAND render_cpu_tsan)
  set_tests_properties(render_cpu_tsan PROPERTIES LABELS render ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1")
endif()

# The cheap segment boxes against exact (binary128) arithmetic on random rays.
add_executable(segment_box_test segment_box_test.cpp)
target_link_libraries(segment_box_test PRIVATE csg_render_core GTest::gtest_main csg_defaults)
gtest_discover_tests(segment_box_test PROPERTIES LABELS render)
