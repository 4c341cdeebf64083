#include "runtime/render/core/surface_shading.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "runtime/render/core/shading.hpp"

namespace csg::render {

std::uint32_t material_index(const SceneDesc& scene, double v) {
  const double count = static_cast<double>(scene.materials.size());
  return (!(v >= 0) || !(v < count)) ? 0 : static_cast<std::uint32_t>(std::lround(std::min(v, count - 1)));
}

Material hit_material(const SceneDesc& scene, const SurfaceHit& hit) {
  Material m = scene.materials[hit.material];
  if (hit.colour) {
    std::copy_n(hit.colour->channel, 3, m.color);
    m.specular = hit.colour->channel[3];
  }
  return m;
}

namespace {

constexpr int kMaxLayers = 8;
constexpr double kDefaultReflect = 0.3;

// Local Blinn-Phong, then the reflection mix; reflected rays see the first
// surface they meet as opaque.
Vec3 shade_surface(SurfaceTracer& tracer, const SceneDesc& scene, const RenderJob& job, const ShadingSetup& setup,
                   const Ray& ray, const SurfaceHit& hit, int bounces_left) {
  const Effects& fx = job.effects;
  const Material& m = hit_material(scene, hit);
  const Vec3 offset = hit.p + (2 * job.eps) * hit.n;
  double vis = 1;
  // Shadow rays start 2 shadow_eps off the surface: their coarse segments
  // near the origin must not enclose the surface they leave.
  const Vec3 shadow_origin = hit.p + (2 * job.shadow_eps) * hit.n;
  if (fx.shadows && tracer.occluded(Ray{shadow_origin, setup.light}, job.shadow_eps)) vis = 0;
  Vec3 color = blinn_phong(m, hit.n, ray.dir, setup.light, vis);
  double r = m.reflect;
  if (fx.reflections > 0 && r == 0) r = kDefaultReflect;
  if (r > 0) {
    const Ray bounce{offset, normalize(reflect(ray.dir, hit.n))};
    Vec3 seen = environment(bounce.dir);
    if (bounces_left > 0) {
      if (std::optional<SurfaceHit> next = tracer.trace(bounce, 0, job.eps))
        seen = shade_surface(tracer, scene, job, setup, bounce, *next, bounces_left - 1);
    }
    color = (1 - r) * color + r * seen;
  }
  return color;
}

}  // namespace

ShadingSetup shading_setup(const SceneDesc& scene, const RenderJob& job) {
  ShadingSetup s;
  for (const ParamDesc& p : scene.params) s.params.push_back(p.default_value);
  std::copy_n(job.params.begin(), std::min(job.params.size(), s.params.size()), s.params.begin());
  s.frame = camera_frame(job.camera);
  s.light = light_direction(s.frame);
  double extent = 0;
  for (int k = 0; k < 3; ++k) extent = std::max(extent, scene.bounds_hi[k] - scene.bounds_lo[k]);
  s.h = 0x1p-12 * extent;
  return s;
}

void surface_hits(Field& field, const SceneDesc& scene, const ShadingSetup& setup, std::span<const Ray> rays,
                  std::span<const double> ts, std::span<SurfaceHit> out, std::span<const Vec3> faces) {
  const std::size_t n = rays.size();
  // Every hit's six gradient samples in one batch and its material in
  // another: a few tape passes of the VM for 8 hits, not seven per hit.
  thread_local std::vector<double> xs, ys, zs, s;  // grown once per thread, no allocation per call
  xs.resize(6 * n);
  ys.resize(6 * n);
  zs.resize(6 * n);
  s.resize(6 * n);
  const double h = setup.h;
  for (std::size_t i = 0; i < n; ++i) {
    out[i].t = ts[i];
    out[i].p = rays[i].origin + ts[i] * rays[i].dir;
    const Vec3 p = out[i].p;
    const double x6[6] = {p.x + h, p.x - h, p.x, p.x, p.x, p.x}, y6[6] = {p.y, p.y, p.y + h, p.y - h, p.y, p.y},
                 z6[6] = {p.z, p.z, p.z, p.z, p.z + h, p.z - h};
    std::copy_n(x6, 6, &xs[6 * i]);
    std::copy_n(y6, 6, &ys[6 * i]);
    std::copy_n(z6, 6, &zs[6 * i]);
  }
  field.surface_points(PointBatch<double>{xs, ys, zs}, s);
  for (std::size_t i = 0; i < n; ++i) {
    const double* si = &s[6 * i];
    const Vec3 g{si[0] - si[1], si[2] - si[3], si[4] - si[5]}, d = rays[i].dir;
    const double len = std::sqrt(dot(g, g));
    if (!faces.empty() && dot(faces[i], faces[i]) > 0) {
      out[i].n = faces[i];
    } else if (!(len > 0) || !std::isfinite(len)) {
      out[i].n = -1.0 * d;
    } else {
      const Vec3 nv = (1 / len) * g;
      out[i].n = dot(nv, d) > 0 ? -1.0 * nv : nv;
    }
    xs[i] = out[i].p.x;
    ys[i] = out[i].p.y;
    zs[i] = out[i].p.z;
  }
  field.materials(PointBatch<double>{std::span(xs).first(n), std::span(ys).first(n), std::span(zs).first(n)},
                  std::span(s).first(n));
  for (std::size_t i = 0; i < n; ++i) out[i].material = material_index(scene, s[i]);
  if (!scene.point_colour) return;
  thread_local std::vector<PointColour> colours;
  colours.resize(n);
  field.colours(PointBatch<double>{std::span(xs).first(n), std::span(ys).first(n), std::span(zs).first(n)}, colours);
  for (std::size_t i = 0; i < n; ++i) out[i].colour = colours[i];
}

SurfaceHit surface_hit(Field& field, const SceneDesc& scene, const ShadingSetup& setup, const Ray& ray, double t,
                       Vec3 face) {
  SurfaceHit hit;
  surface_hits(field, scene, setup, {&ray, 1}, {&t, 1}, {&hit, 1}, {&face, 1});
  return hit;
}

Vec3 shade_pixel(SurfaceTracer& tracer, const SceneDesc& scene, const RenderJob& job, const ShadingSetup& setup,
                 const Ray& ray, const std::optional<SurfaceHit>& first) {
  const Effects& fx = job.effects;
  Vec3 acc{0, 0, 0};
  double remaining = 1;
  std::optional<SurfaceHit> hit = first;
  for (int layer = 0; layer < kMaxLayers && remaining > 0 && hit; ++layer) {
    if (layer > 0) hit = tracer.trace(ray, hit->t + 2 * job.eps, job.eps);
    if (!hit) break;
    const Material& m = scene.materials[hit->material];
    const double transparency = m.transparency > 0 ? m.transparency : fx.transparency;
    const double alpha = std::clamp(1 - transparency, 0.0, 1.0);
    acc = acc + (remaining * alpha) * shade_surface(tracer, scene, job, setup, ray, *hit, fx.reflections);
    remaining *= 1 - alpha;
  }
  if (remaining > 0) acc = acc + remaining * environment(ray.dir);
  return acc;
}

}  // namespace csg::render
