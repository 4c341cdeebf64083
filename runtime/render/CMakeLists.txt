# Renderers and what they share. Nothing here links a compiler library:
# renderers see a scene through core's Field and SceneDesc (docs/architecture.md).
add_subdirectory(core)       # csg_render_core: camera, job, shading, Field, SceneDesc
add_subdirectory(reference)  # csg_render_reference: scalar CPU ray caster over a Field
add_subdirectory(cpu)        # csg_render_cpu: threaded, packeted, region-culling CPU ray caster
add_subdirectory(mask)       # csg_render_mask: csgc render --2d, a quadtree of pixel rects over a Field
add_subdirectory(gl)         # csg_render_glsl: an emitted GLSL program run headless (OSMesa or EGL)
add_subdirectory(kernel)     # csg_render_kernel: loads compiled kernels (csg/kernel.h) as a Field
add_subdirectory(embree)     # csg_render_embree: objects as Embree user geometries, bisected in double
