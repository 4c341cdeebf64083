#include "runtime/render/reference/render_reference.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <cmath>
#include <optional>
#include <vector>

#include "runtime/render/reference/ray_cast.hpp"
#include "runtime/render/core/pixel_record.hpp"
#include "runtime/render/core/surface_shading.hpp"
#include "runtime/render/core/work_threads.hpp"

namespace csg::render {

namespace {

// What every thread shares, read-only.
struct Shared {
  const RenderJob* job = nullptr;
  const SceneDesc* scene = nullptr;
  const Field* field = nullptr;
  ShadingSetup setup;
};

// Per-thread evaluators and counters.
class Tracer final : public SurfaceTracer {
 public:
  explicit Tracer(const Shared& s)
      : s_(s), field_(bound_clone(s)), caster_(*field_, s.scene->bounds_lo, s.scene->bounds_hi) {}

  RenderStats stats;

  std::optional<SurfaceHit> trace(const Ray& ray, double t_min, double eps) override {
    return cast(ray, {eps, s_.job->max_steps, t_min});
  }

  // A whole primary pixel: transparency layers composited front to back.
  // Only the primary ray meets the bounds' cut faces (docs/rendering.md).
  void pixel(const Ray& ray, image::Image& img, std::size_t index) {
    const std::int64_t capped_before = stats.capped_rays;
    const std::optional<SurfaceHit> hit = cast(ray, {s_.job->eps, s_.job->max_steps, 0, !s_.job->open_bounds});
    ++stats.primary_rays;
    stats.capped_primary += stats.capped_rays - capped_before;
    write_pixel(img, index, hit, shade_pixel(*this, *s_.scene, *s_.job, s_.setup, ray, hit));
  }

 private:
  std::optional<SurfaceHit> cast(const Ray& ray, const CastOptions& options) {
    CastResult r = caster_.cast(ray, options);
    ++stats.rays;
    stats.interval_evals += r.evals;
    if (!r.hit) return std::nullopt;
    if (r.hit->capped) ++stats.capped_rays;
    return surface_hit(*field_, *s_.scene, s_.setup, ray, r.hit->t, r.hit->face);
  }

  static std::unique_ptr<Field> bound_clone(const Shared& s) {
    std::unique_ptr<Field> f = s.field->clone();
    f->set_inputs(s.job->t, s.setup.params);
    return f;
  }

  const Shared& s_;
  std::unique_ptr<Field> field_;
  RayCaster caster_;
};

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

}  // namespace csg::render
