#include "runtime/render/embree/render_embree.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "runtime/render/core/pixel_record.hpp"
#include "runtime/render/core/surface_shading.hpp"
#include "runtime/render/core/work_threads.hpp"
#include "runtime/render/embree/embree_caster.hpp"

namespace csg::render {

namespace {

using embree::EmbreeCaster;
using embree::EmbreeHit;
using embree::kPacket;

struct Shared {
  const RenderJob* job = nullptr;
  const SceneDesc* scene = nullptr;
  const Field* field = nullptr;
  const EmbreeOptions* options = nullptr;
  const embree::EmbreeScene* embree = nullptr;
  ShadingSetup setup;
};

// One thread's Field, caster and counters.
class Worker final : public SurfaceTracer {
 public:
  explicit Worker(const Shared& s)
      : s_(s), field_(bound_clone(s)), caster_(*s.embree, {field_.get()}, s.job->max_steps) {}

  EmbreeStats stats;

  std::optional<SurfaceHit> trace(const Ray& ray, double t_min, double eps) override {
    const std::int64_t before = caster_.interval_evals();
    const EmbreeHit h = caster_.intersect(ray, t_min, eps);
    return record(ray, h, before);
  }

  bool occluded(const Ray& ray, double eps) override {
    ++stats.rays;
    const std::int64_t before = caster_.interval_evals();
    const bool hit = caster_.occluded(ray, 0, eps);
    stats.interval_evals += caster_.interval_evals() - before;
    return hit;
  }

  void row(int j, image::Image& img) {
    const RenderJob& job = *s_.job;
    std::array<Ray, kPacket> rays;
    std::array<EmbreeHit, kPacket> hits;
    for (int i0 = 0; i0 < job.width; i0 += kPacket) {
      const std::size_t n = static_cast<std::size_t>(std::min(kPacket, job.width - i0));
      for (std::size_t k = 0; k < n; ++k)
        rays[k] = primary_ray(s_.setup.frame, job.width, job.height, i0 + static_cast<int>(k), j);
      const std::int64_t before = caster_.interval_evals();
      if (s_.options->packets) {
        caster_.intersect8({rays.data(), n}, 0, job.eps, hits);
      } else {
        for (std::size_t k = 0; k < n; ++k) hits[k] = caster_.intersect(rays[k], 0, job.eps);
      }
      stats.interval_evals += caster_.interval_evals() - before;
      for (std::size_t k = 0; k < n; ++k) pixel(rays[k], hits[k], img, img.index(i0 + static_cast<int>(k), j));
    }
  }

 private:
  static std::unique_ptr<Field> bound_clone(const Shared& s) {
    std::unique_ptr<Field> f = s.field->clone();
    f->set_inputs(s.job->t, s.setup.params);
    return f;
  }

  // Counts the ray; its hit record when it hit.
  std::optional<SurfaceHit> record(const Ray& ray, const EmbreeHit& h, std::int64_t evals_before) {
    ++stats.rays;
    stats.interval_evals += caster_.interval_evals() - evals_before;
    if (!h.hit) return std::nullopt;
    if (h.capped) ++stats.capped_rays;
    return surface_hit(*field_, *s_.scene, s_.setup, ray, h.t);
  }

  void pixel(const Ray& ray, const EmbreeHit& h, image::Image& img, std::size_t index) {
    const std::int64_t capped_before = stats.capped_rays;
    const std::optional<SurfaceHit> hit = record(ray, h, caster_.interval_evals());
    ++stats.primary_rays;
    stats.capped_primary += stats.capped_rays - capped_before;
    write_pixel(img, index, hit, shade_pixel(*this, *s_.scene, *s_.job, s_.setup, ray, hit));
  }

  const Shared& s_;
  std::unique_ptr<Field> field_;
  EmbreeCaster caster_;
};

}  // namespace

image::Image render_embree(const Field& field, const SceneDesc& scene, const RenderJob& job,
                           const EmbreeOptions& options, EmbreeStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  if (stats) *stats = EmbreeStats{};
  if (job.width < 1 || job.height < 1 || scene.materials.empty()) return {};

  // Today's one placed object: the scene's shape in its bounds.
  embree::Object object;
  std::copy_n(scene.bounds_lo, 3, object.lo);
  std::copy_n(scene.bounds_hi, 3, object.hi);
  const embree::EmbreeScene embree_scene({object}, options.threads);

  Shared s;
  s.job = &job;
  s.scene = &scene;
  s.field = &field;
  s.options = &options;
  s.embree = &embree_scene;
  s.setup = shading_setup(scene, job);

  image::Image img(job.width, job.height);
  const auto workers =
      run_on_threads<Worker>(job.height, options.threads, [&](Worker& w, int j) { w.row(j, img); }, s);

  if (stats) {
    for (const auto& w : workers)
      if (w) stats->add(w->stats);
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return img;
}

}  // namespace csg::render
