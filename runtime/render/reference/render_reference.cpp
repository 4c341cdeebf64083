#include "runtime/render/reference/render_reference.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <cmath>
#include <optional>
#include <thread>
#include <vector>

#include "runtime/render/reference/ray_cast.hpp"
#include "runtime/render/core/shading.hpp"

namespace csg::render {

namespace {

constexpr int kMaxLayers = 8;
constexpr double kDefaultReflect = 0.3;

struct Hit {
  double t = 0;
  Vec3 p, n;
  std::uint32_t material = 0;
};

// What every thread shares, read-only.
struct Shared {
  const RenderJob* job = nullptr;
  const SceneDesc* scene = nullptr;
  const Field* field = nullptr;
  std::vector<double> params;
  CameraFrame frame;
  Vec3 light;
  double h = 0;  // central-difference step
};

// Per-thread evaluators and counters.
class Tracer {
 public:
  explicit Tracer(const Shared& s)
      : s_(s), field_(bound_clone(s)), caster_(*field_, s.scene->bounds_lo, s.scene->bounds_hi) {}

  RenderStats stats;

  std::optional<Hit> trace(const Ray& ray, double t_min, double eps) {
    CastResult r = caster_.cast(ray, {eps, s_.job->max_steps, t_min});
    ++stats.rays;
    stats.interval_evals += r.evals;
    if (!r.hit) return std::nullopt;
    if (r.hit->capped) ++stats.capped_rays;
    Hit hit;
    hit.t = r.hit->t;
    hit.p = ray.origin + hit.t * ray.dir;
    hit.n = normal(hit.p, ray.dir);
    hit.material = material(hit.p);
    return hit;
  }

  // A whole primary pixel: transparency layers composited front to back.
  void pixel(const Ray& ray, image::Image& img, std::size_t index) {
    const Effects& fx = s_.job->effects;
    Vec3 acc{0, 0, 0};
    double remaining = 1;
    double t_min = 0;
    for (int layer = 0; layer < kMaxLayers && remaining > 0; ++layer) {
      std::int64_t capped_before = stats.capped_rays;
      std::optional<Hit> hit = trace(ray, t_min, s_.job->eps);
      if (layer == 0) {
        ++stats.primary_rays;
        stats.capped_primary += stats.capped_rays - capped_before;
      }
      if (!hit) break;
      if (layer == 0) {
        img.depth[index] = static_cast<float>(hit->t);
        img.normal[3 * index + 0] = static_cast<float>(hit->n.x);
        img.normal[3 * index + 1] = static_cast<float>(hit->n.y);
        img.normal[3 * index + 2] = static_cast<float>(hit->n.z);
        img.material[index] = hit->material;
        img.rgba[4 * index + 3] = 1;
      }
      const Material& m = s_.scene->materials[hit->material];
      const double transparency = m.transparency > 0 ? m.transparency : fx.transparency;
      const double alpha = std::clamp(1 - transparency, 0.0, 1.0);
      acc = acc + (remaining * alpha) * shade(ray, *hit, fx.reflections);
      remaining *= 1 - alpha;
      t_min = hit->t + 2 * s_.job->eps;
    }
    if (remaining > 0) acc = acc + remaining * environment(ray.dir);
    img.rgba[4 * index + 0] = static_cast<float>(acc.x);
    img.rgba[4 * index + 1] = static_cast<float>(acc.y);
    img.rgba[4 * index + 2] = static_cast<float>(acc.z);
  }

 private:
  // Local Blinn-Phong, then the reflection mix; reflected rays see the first
  // surface they meet as opaque.
  Vec3 shade(const Ray& ray, const Hit& hit, int bounces_left) {
    const Effects& fx = s_.job->effects;
    const Material& m = s_.scene->materials[hit.material];
    const Vec3 offset = hit.p + (2 * s_.job->eps) * hit.n;
    double vis = 1;
    // Shadow rays start 2 shadow_eps off the surface: their coarse segments
    // near the origin must not enclose the surface they leave.
    const Vec3 shadow_origin = hit.p + (2 * s_.job->shadow_eps) * hit.n;
    if (fx.shadows && trace(Ray{shadow_origin, s_.light}, 0, s_.job->shadow_eps)) vis = 0;
    Vec3 color = blinn_phong(m, hit.n, ray.dir, s_.light, vis);
    double r = m.reflect;
    if (fx.reflections > 0 && r == 0) r = kDefaultReflect;
    if (r > 0) {
      const Ray bounce{offset, normalize(reflect(ray.dir, hit.n))};
      Vec3 seen = environment(bounce.dir);
      if (bounces_left > 0) {
        if (std::optional<Hit> next = trace(bounce, 0, s_.job->eps)) seen = shade(bounce, *next, bounces_left - 1);
      }
      color = (1 - r) * color + r * seen;
    }
    return color;
  }

  static std::unique_ptr<Field> bound_clone(const Shared& s) {
    std::unique_ptr<Field> f = s.field->clone();
    f->set_inputs(s.job->t, s.params);
    return f;
  }

  double surface_at(Vec3 p) { return field_->surface_point(p.x, p.y, p.z); }

  // normalize(grad s) by central differences, facing the ray; -d where the
  // gradient is zero or not finite.
  Vec3 normal(Vec3 p, Vec3 d) {
    const double h = s_.h;
    Vec3 g{surface_at({p.x + h, p.y, p.z}) - surface_at({p.x - h, p.y, p.z}),
           surface_at({p.x, p.y + h, p.z}) - surface_at({p.x, p.y - h, p.z}),
           surface_at({p.x, p.y, p.z + h}) - surface_at({p.x, p.y, p.z - h})};
    const double len = std::sqrt(dot(g, g));
    if (!(len > 0) || !std::isfinite(len)) return -1.0 * d;
    Vec3 n = (1 / len) * g;
    return dot(n, d) > 0 ? -1.0 * n : n;
  }

  // The material result, as an index into the module's materials; 0 when
  // it is not a valid index.
  std::uint32_t material(Vec3 p) {
    const double v = field_->material(p.x, p.y, p.z);
    const double count = static_cast<double>(s_.scene->materials.size());
    if (!(v >= 0) || !(v < count)) return 0;
    return static_cast<std::uint32_t>(std::lround(std::min(v, count - 1)));
  }

  const Shared& s_;
  std::unique_ptr<Field> field_;
  RayCaster caster_;
};

void add(RenderStats& total, const RenderStats& part) {
  total.rays += part.rays;
  total.primary_rays += part.primary_rays;
  total.interval_evals += part.interval_evals;
  total.capped_rays += part.capped_rays;
  total.capped_primary += part.capped_primary;
}

}  // namespace

image::Image render_reference(const Field& field, const SceneDesc& scene, const RenderJob& job, RenderStats* stats,
                              unsigned threads) {
  const auto start = std::chrono::steady_clock::now();
  if (stats) *stats = RenderStats{};
  if (job.width < 1 || job.height < 1 || scene.materials.empty()) return {};

  Shared s;
  s.job = &job;
  s.scene = &scene;
  s.field = &field;
  for (const ParamDesc& p : scene.params) s.params.push_back(p.default_value);
  std::copy_n(job.params.begin(), std::min(job.params.size(), s.params.size()), s.params.begin());
  s.frame = camera_frame(job.camera);
  s.light = light_direction(s.frame);
  double extent = 0;
  for (int k = 0; k < 3; ++k) extent = std::max(extent, scene.bounds_hi[k] - scene.bounds_lo[k]);
  s.h = 0x1p-12 * extent;

  image::Image img(job.width, job.height);
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min(threads, static_cast<unsigned>(job.height));
  std::atomic<int> next_row{0};
  std::vector<RenderStats> parts(threads);
  auto work = [&](unsigned id) {
    Tracer tracer(s);
    for (int j = next_row++; j < job.height; j = next_row++)
      for (int i = 0; i < job.width; ++i) tracer.pixel(primary_ray(s.frame, job.width, job.height, i, j), img, img.index(i, j));
    parts[id] = tracer.stats;
  };
  std::vector<std::thread> pool;
  for (unsigned id = 1; id < threads; ++id) pool.emplace_back(work, id);
  work(0);
  for (std::thread& t : pool) t.join();

  if (stats) {
    for (const RenderStats& p : parts) add(*stats, p);
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return img;
}

}  // namespace csg::render
