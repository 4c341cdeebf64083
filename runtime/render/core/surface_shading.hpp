#pragma once
// What a hit records and how a pixel is shaded from it (docs/rendering.md,
// "What a hit records", "Shading"): the normal by central differences, the
// material index, shadows, reflections and transparency layers. Every CPU
// renderer shades through here; it asks the renderer for the rays shading
// needs (shadow, reflected, further layers) through a SurfaceTracer.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "runtime/render/core/camera.hpp"
#include "runtime/render/core/field.hpp"
#include "runtime/render/core/render_job.hpp"
#include "runtime/render/core/scene.hpp"

namespace csg::render {

struct SurfaceHit {
  double t = 0;  // distance along the unit ray
  Vec3 p, n;     // point, unit normal facing the ray
  std::uint32_t material = 0;
  // The scene's colour result here (SceneDesc::point_colour), else nullopt.
  std::optional<PointColour> colour;
};

// The material index a renderer uses for the scene's material result `v`:
// v rounded, 0 where v is NaN or not below the material count.
std::uint32_t material_index(const SceneDesc& scene, double v);
// The material a hit is shaded with: its scene material, with the colour and
// specular of the hit's point colour where it has one.
Material hit_material(const SceneDesc& scene, const SurfaceHit& hit);

// The per-job values shading uses, shared read-only by every thread.
struct ShadingSetup {
  CameraFrame frame;
  Vec3 light;
  double h = 0;                // central-difference step, 2^-12 max(extent of bounds)
  std::vector<double> params;  // job.params with the scene's defaults filling the rest
};
ShadingSetup shading_setup(const SceneDesc& scene, const RenderJob& job);

// The hit record at t along `ray`: normalize(grad surface) facing the ray
// (-d where the gradient is zero or not finite), the material index (0 when
// the scene's answer is not a valid index) and, in a scene with a point
// colour, the colour there. A non-zero `face` is a cut face of the bounds
// (cut_face.hpp): the normal is that face's, the rest as at any hit.
SurfaceHit surface_hit(Field& field, const SceneDesc& scene, const ShadingSetup& setup, const Ray& ray, double t,
                       Vec3 face = {});
// The same for n hits at once (rays[i] at ts[i]; equal lengths; faces empty
// or one per hit): the same records, from two batched Field calls.
void surface_hits(Field& field, const SceneDesc& scene, const ShadingSetup& setup, std::span<const Ray> rays,
                  std::span<const double> ts, std::span<SurfaceHit> out, std::span<const Vec3> faces = {});

// The renderer's ray caster, as shading needs it: the first hit at t >= t_min
// with the given epsilon, its record filled by surface_hit.
class SurfaceTracer {
 public:
  virtual ~SurfaceTracer() = default;
  virtual std::optional<SurfaceHit> trace(const Ray& ray, double t_min, double eps) = 0;
  // Whether a shadow ray meets the surface (the first segment holding one,
  // as trace finds it); a renderer with a cheaper test (no hit record) overrides it.
  virtual bool occluded(const Ray& ray, double eps) { return trace(ray, 0, eps).has_value(); }
};

// A primary pixel's linear RGB: `first` is the primary ray's hit (nullopt: a
// miss); further transparency layers, shadow and reflected rays are traced
// through `tracer`.
Vec3 shade_pixel(SurfaceTracer& tracer, const SceneDesc& scene, const RenderJob& job, const ShadingSetup& setup,
                 const Ray& ray, const std::optional<SurfaceHit>& first);

}  // namespace csg::render
