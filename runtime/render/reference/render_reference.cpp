#include "runtime/render/reference/render_reference.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <cmath>
#include <optional>
#include <span>
#include <stdexcept>
#include <vector>

#include "runtime/render/reference/ray_cast.hpp"
#include "runtime/render/core/instance_walk.hpp"
#include "runtime/render/core/pixel_record.hpp"
#include "runtime/render/core/surface_shading.hpp"
#include "runtime/render/core/work_threads.hpp"

namespace csg::render {

namespace {

// What every thread shares, read-only.
struct Shared {
  const RenderJob* job = nullptr;
  const SceneDesc* scene = nullptr;
  const Field* field = nullptr;               // the scene's own (when no walk)
  std::span<const Field* const> shapes;       // a scene of instances: one per shape
  std::optional<InstanceBvh> bvh;             // set when the instances are walked
  ShadingSetup setup;
};

// Per-thread evaluators and counters.
class Tracer final : public SurfaceTracer {
 public:
  explicit Tracer(const Shared& s)
      : s_(s), field_(bound_clone(s)) {
    if (s.bvh) walk_.emplace(*s.bvh, *s.scene, s.shapes, s.job->t, s.setup.params);
    else caster_.emplace(*field_, s.scene->bounds_lo, s.scene->bounds_hi);
  }

  RenderStats stats;

  std::optional<SurfaceHit> trace(const Ray& ray, double t_min, double eps) override {
    if (walk_) {
      ++stats.rays;
      return walk_hit_record(*walk_, walk_instances(ray, t_min, eps, false), s_.setup, ray, stats.capped_rays);
    }
    return cast(ray, {eps, s_.job->max_steps, t_min});
  }

  bool occluded(const Ray& ray, double eps) override {
    if (!walk_) return SurfaceTracer::occluded(ray, eps);
    ++stats.rays;
    return walk_instances(ray, 0, eps, true).hit;
  }

  // A whole primary pixel: transparency layers composited front to back.
  // Only the primary ray meets the bounds' cut faces (docs/rendering.md);
  // a scene of instances has none (each instance's box is proven).
  void pixel(const Ray& ray, image::Image& img, std::size_t index) {
    const std::int64_t capped_before = stats.capped_rays;
    const std::optional<SurfaceHit> hit =
        walk_ ? trace(ray, 0, s_.job->eps) : cast(ray, {s_.job->eps, s_.job->max_steps, 0, !s_.job->open_bounds});
    ++stats.primary_rays;
    stats.capped_primary += stats.capped_rays - capped_before;
    write_pixel(img, index, hit, shade_pixel(*this, *s_.scene, *s_.job, s_.setup, ray, hit));
  }

 private:
  std::optional<SurfaceHit> cast(const Ray& ray, const CastOptions& options) {
    CastResult r = caster_->cast(ray, options);
    ++stats.rays;
    stats.interval_evals += r.evals;
    if (!r.hit) return std::nullopt;
    if (r.hit->capped) ++stats.capped_rays;
    return surface_hit(*field_, *s_.scene, s_.setup, ray, r.hit->t, r.hit->face);
  }

  // Each instance the ray's span crosses, bisected as the scene's Field is.
  InstanceHit walk_instances(const Ray& ray, double t_min, double eps, bool any) {
    return walk_->cast(ray, t_min, any, [&](Field& f, double a, double b) {
      const BisectionResult r = bisector_.run(f, ray, a, b, eps, s_.job->max_steps);
      stats.interval_evals += r.evals;
      return r;
    });
  }

  static std::unique_ptr<Field> bound_clone(const Shared& s) {
    if (!s.field) return nullptr;
    std::unique_ptr<Field> f = s.field->clone();
    f->set_inputs(s.job->t, s.setup.params);
    return f;
  }

  const Shared& s_;
  std::unique_ptr<Field> field_;
  std::optional<RayCaster> caster_;   // the scene's Field, or
  std::optional<InstanceWalk> walk_;  // its instances
  SegmentBisector bisector_;
};

image::Image render_shared(Shared& s, const SceneDesc& scene, const RenderJob& job, RenderStats* stats,
                           unsigned threads, std::chrono::steady_clock::time_point start) {
  s.job = &job;
  s.scene = &scene;
  s.setup = shading_setup(scene, job);

  image::Image img(job.width, job.height);
  // Rows are the items.
  const auto tracers = run_on_threads<Tracer>(
      job.height, threads,
      [&](Tracer& tracer, int j) {
        for (int i = 0; i < job.width; ++i)
          tracer.pixel(primary_ray(s.setup.frame, job.width, job.height, i, j), img, img.index(i, j));
      },
      s);

  if (stats) {
    for (const auto& t : tracers)
      if (t) stats->add(t->stats);
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return img;
}

}  // namespace

image::Image render_reference(const Field& field, const SceneDesc& scene, const RenderJob& job, RenderStats* stats,
                              unsigned threads) {
  const auto start = std::chrono::steady_clock::now();
  if (stats) *stats = RenderStats{};
  if (job.width < 1 || job.height < 1 || scene.materials.empty()) return {};
  Shared s;
  s.field = &field;
  return render_shared(s, scene, job, stats, threads, start);
}

image::Image render_reference_instances(std::span<const Field* const> shapes, const SceneDesc& scene,
                                        const RenderJob& job, RenderStats* stats, unsigned threads) {
  const auto start = std::chrono::steady_clock::now();
  if (stats) *stats = RenderStats{};
  if (shapes.size() != scene.shapes.size() || !walks_instances(scene))
    throw std::invalid_argument("render_reference_instances: one Field per shape, and instances to walk");
  if (job.width < 1 || job.height < 1 || scene.materials.empty()) return {};
  Shared s;
  s.shapes = shapes;
  s.bvh.emplace(scene.instances);  // once per scene, shared by every thread
  return render_shared(s, scene, job, stats, threads, start);
}

}  // namespace csg::render
