#include "runtime/render/cpu/render_cpu.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <vector>

#include "runtime/render/core/cut_face.hpp"
#include "runtime/render/core/instance_walk.hpp"
#include "runtime/render/core/ray_clip.hpp"
#include "runtime/render/core/pixel_record.hpp"
#include "runtime/render/core/surface_shading.hpp"
#include "runtime/render/core/work_threads.hpp"
#include "runtime/render/cpu/instance_tiles.hpp"
#include "runtime/render/cpu/packet_caster.hpp"
#include "runtime/render/cpu/tile_caster.hpp"

namespace csg::render {

namespace {

using cpu::LaneRay;
using cpu::LaneResult;
using cpu::TileRay;

struct Shared {
  const RenderJob* job = nullptr;
  const SceneDesc* scene = nullptr;
  const Field* field = nullptr;          // the scene's own (when no walk)
  std::span<const Field* const> shapes;  // a scene of instances: one per shape
  std::optional<InstanceBvh> bvh;        // set when the instances are walked
  const CpuOptions* options = nullptr;
  ShadingSetup setup;
  int tiles_x = 0, tiles_y = 0;
};

// One thread's Field, casters and counters. Primary rays go tile by tile
// through the TileCaster; the rays shading asks for (shadow, reflected,
// further layers) are cast one at a time over their whole span.
class Worker final : public SurfaceTracer {
 public:
  explicit Worker(const Shared& s)
      : s_(s),
        tiles_(*s.options, s.job->eps, s.job->max_steps, stats),
        instance_tiles_(tiles_),
        packet_(s.options->float_boxes, s.options->refine, s.options->float_boxes && s.options->lookahead) {
    if (s.bvh) {
      walk_.emplace(*s.bvh, *s.scene, s.shapes, s.job->t, s.setup.params);
      return;
    }
    field_ = s.field->clone();
    field_->set_inputs(s.job->t, s.setup.params);
  }

  CpuStats stats;

  std::optional<SurfaceHit> trace(const Ray& ray, double t_min, double eps) override {
    if (walk_) {
      ++stats.rays;
      return walk_hit_record(*walk_, walk_instances(ray, t_min, eps, false), s_.setup, ray, stats.capped_rays);
    }
    const std::optional<double> t = first_hit(ray, t_min, eps);
    if (!t) return std::nullopt;
    return surface_hit(*field_, *s_.scene, s_.setup, ray, *t);
  }

  // A shadow ray's answer needs no hit record (its normal and material).
  bool occluded(const Ray& ray, double eps) override {
    if (walk_) {
      ++stats.rays;
      return walk_instances(ray, 0, eps, true).hit;
    }
    return first_hit(ray, 0, eps).has_value();
  }

  void tile(int tx, int ty, image::Image& img) {
    const RenderJob& job = *s_.job;
    const int size = s_.options->tile;
    const int x0 = tx * size, y0 = ty * size;
    const int w = std::min(size, job.width - x0), h = std::min(size, job.height - y0);
    rays_.assign(static_cast<std::size_t>(w * h), TileRay{});
    entering_.clear();
    spans_.clear();
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        TileRay& r = rays_[static_cast<std::size_t>(y * w + x)];
        r.ray = primary_ray(s_.setup.frame, job.width, job.height, x0 + x, y0 + y);
        if (std::optional<Span> span = clip_to_box(r.ray, s_.scene->bounds_lo, s_.scene->bounds_hi, 0)) {
          r.in_bounds = true;
          r.t0 = span->t0;
          r.t1 = span->t1;
          entering_.push_back(r.ray);
          spans_.push_back(*span);
        }
      }
    // A scene of instances has no cut faces (each instance's box is proven).
    if (walk_) {
      instance_tiles_.cast(*walk_, rays_, w, h, instance_of_);
    } else {
      if (!job.open_bounds) cut_faces();
      tiles_.cast(*field_, rays_, w, h);
    }
    // The tile's hit records in one batch (the same records as one by one).
    hit_rays_.clear();
    hit_ts_.clear();
    hit_faces_.clear();
    hit_instances_.clear();
    for (std::size_t k = 0; k < rays_.size(); ++k)
      if (rays_[k].hit) {
        hit_rays_.push_back(rays_[k].ray);
        hit_ts_.push_back(rays_[k].t);
        hit_faces_.push_back(rays_[k].face);
        if (walk_) hit_instances_.push_back(instance_of_[k]);
      }
    hits_.resize(hit_rays_.size());
    if (walk_) instance_hit_records();
    else surface_hits(shading_field(), *s_.scene, s_.setup, hit_rays_, hit_ts_, hits_, hit_faces_);
    std::size_t next_hit = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const TileRay& r = rays_[static_cast<std::size_t>(y * w + x)];
        pixel(r, r.hit ? &hits_[next_hit++] : nullptr, img, img.index(x0 + x, y0 + y));
      }
  }

 private:
  // The tile's rays that enter the bounds inside the solid hit the face
  // there (render/core's rule, one Field call), before any region is
  // culled: a region proven f < 0 would drop them.
  void cut_faces() {
    inside_.resize(entering_.size());
    enters_solid(*field_, entering_, spans_, inside_);
    std::size_t k = 0;
    for (TileRay& r : rays_) {
      if (!r.in_bounds) continue;
      if (inside_[k]) {
        r.done = r.hit = true;
        r.t = spans_[k].t0;
        r.face = spans_[k].face;
        ++stats.interval_evals;
      }
      ++k;
    }
  }

  // A shading ray cast alone over its whole span: its hit's t.
  std::optional<double> first_hit(const Ray& ray, double t_min, double eps) {
    ++stats.rays;
    const std::optional<Span> span = clip_to_box(ray, s_.scene->bounds_lo, s_.scene->bounds_hi, t_min);
    if (!span) return std::nullopt;
    const LaneRay lane{ray, span->t0, span->t1, s_.job->max_steps};
    LaneResult r;
    packet_.cast(*field_, {&lane, 1}, eps, {&r, 1});
    stats.interval_evals += r.evals;
    if (!r.hit) return std::nullopt;
    if (r.capped) ++stats.capped_rays;
    return r.t;
  }

  void pixel(const TileRay& r, const SurfaceHit* record, image::Image& img, std::size_t index) {
    ++stats.rays;
    ++stats.primary_rays;
    if (r.capped) {
      ++stats.capped_rays;
      ++stats.capped_primary;
    }
    std::optional<SurfaceHit> hit;
    if (record) hit = *record;
    write_pixel(img, index, hit, shade_pixel(*this, *s_.scene, *s_.job, s_.setup, r.ray, hit));
  }

  // Each instance the ray's span crosses, bisected as the scene's Field is
  // (one ray in the packet caster).
  InstanceHit walk_instances(const Ray& ray, double t_min, double eps, bool any) {
    return walk_->cast(ray, t_min, any, [&](Field& f, double a, double b) {
      const LaneRay lane{ray, a, b, s_.job->max_steps};
      LaneResult r;
      packet_.cast(f, {&lane, 1}, eps, {&r, 1});
      stats.interval_evals += r.evals;
      return BisectionResult{r.hit, r.t, r.capped, r.evals};
    });
  }

  // The tile's hit records over instances: one batch per instance hit,
  // through its PlacedField (the same records as one by one).
  void instance_hit_records() {
    by_instance_.resize(hit_rays_.size());
    for (std::size_t i = 0; i < by_instance_.size(); ++i) by_instance_[i] = i;
    std::sort(by_instance_.begin(), by_instance_.end(), [&](std::size_t a, std::size_t b) {
      return hit_instances_[a] < hit_instances_[b] || (hit_instances_[a] == hit_instances_[b] && a < b);
    });
    for (std::size_t begin = 0, end = 0; begin < by_instance_.size(); begin = end) {
      const std::uint32_t instance = hit_instances_[by_instance_[begin]];
      run_rays_.clear();
      run_ts_.clear();
      for (end = begin; end < by_instance_.size() && hit_instances_[by_instance_[end]] == instance; ++end) {
        run_rays_.push_back(hit_rays_[by_instance_[end]]);
        run_ts_.push_back(hit_ts_[by_instance_[end]]);
      }
      run_hits_.resize(run_rays_.size());
      surface_hits(walk_->field(instance), *s_.scene, s_.setup, run_rays_, run_ts_, run_hits_);
      for (std::size_t i = begin; i < end; ++i) hits_[by_instance_[i]] = run_hits_[i - begin];
    }
  }

  // The Field the tile's hit records read: with specialization on and enough
  // hits, field_ specialized to the box around every sample point (hit
  // points +- 2h), where its point values are field_'s: the same records.
  Field& shading_field() {
    shading_.reset();
    if (!s_.options->specialize || hit_rays_.size() <= kSpecializeMinHits || !field_->specializable()) return *field_;
    Region r{{HUGE_VAL, HUGE_VAL, HUGE_VAL}, {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
    for (std::size_t i = 0; i < hit_rays_.size(); ++i) {
      const Vec3 p = hit_rays_[i].origin + hit_ts_[i] * hit_rays_[i].dir;
      const double c[3] = {p.x, p.y, p.z};
      for (int k = 0; k < 3; ++k) {
        r.lo[k] = std::min(r.lo[k], c[k]);
        r.hi[k] = std::max(r.hi[k], c[k]);
      }
    }
    for (int k = 0; k < 3; ++k) {
      // 2h, and far more than the rounding of p +- h.
      const double margin = 2 * s_.setup.h + 0x1p-48 * std::max(std::abs(r.lo[k]), std::abs(r.hi[k]));
      r.lo[k] -= margin;
      r.hi[k] += margin;
    }
    shading_ = field_->specialize(r);
    ++stats.specializations;
    return *shading_;
  }

  static constexpr std::size_t kSpecializeMinHits = 16;

  const Shared& s_;
  std::unique_ptr<Field> field_;      // the scene's Field, or
  std::optional<InstanceWalk> walk_;  // its instances
  std::unique_ptr<Field> shading_;
  cpu::TileCaster tiles_;
  cpu::InstanceTiles instance_tiles_;
  cpu::PacketCaster packet_;
  std::vector<TileRay> rays_;
  std::vector<Ray> hit_rays_;
  std::vector<double> hit_ts_;
  std::vector<Vec3> hit_faces_;
  std::vector<SurfaceHit> hits_;
  std::vector<Ray> entering_;  // the tile's rays that meet the bounds, and their spans
  std::vector<Span> spans_;
  std::vector<std::uint8_t> inside_;
  std::vector<std::uint32_t> instance_of_, hit_instances_;  // a scene of instances: each ray's, each hit's
  std::vector<std::size_t> by_instance_;
  std::vector<Ray> run_rays_;
  std::vector<double> run_ts_;
  std::vector<SurfaceHit> run_hits_;
};

image::Image render_shared(Shared& s, const SceneDesc& scene, const RenderJob& job, const CpuOptions& options,
                           CpuStats* stats, std::chrono::steady_clock::time_point start) {
  s.job = &job;
  s.scene = &scene;
  s.options = &options;
  s.setup = shading_setup(scene, job);
  s.tiles_x = (job.width + options.tile - 1) / options.tile;
  s.tiles_y = (job.height + options.tile - 1) / options.tile;
  const int tiles = s.tiles_x * s.tiles_y;

  image::Image img(job.width, job.height);
  // Each pixel depends only on its own tile: the same image for any thread count.
  const auto workers = run_on_threads<Worker>(
      tiles, options.threads, [&](Worker& w, int k) { w.tile(k % s.tiles_x, k / s.tiles_x, img); }, s);

  if (stats) {
    for (const auto& w : workers)
      if (w) stats->add(w->stats);
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return img;
}

}  // namespace

image::Image render_cpu(const Field& field, const SceneDesc& scene, const RenderJob& job, const CpuOptions& options,
                        CpuStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  if (stats) *stats = CpuStats{};
  if (job.width < 1 || job.height < 1 || scene.materials.empty() || options.tile < 1) return {};
  Shared s;
  s.field = &field;
  return render_shared(s, scene, job, options, stats, start);
}

image::Image render_cpu_instances(std::span<const Field* const> shapes, const SceneDesc& scene, const RenderJob& job,
                                  const CpuOptions& options, CpuStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  if (stats) *stats = CpuStats{};
  if (shapes.size() != scene.shapes.size() || !walks_instances(scene))
    throw std::invalid_argument("render_cpu_instances: one Field per shape, and instances to walk");
  if (job.width < 1 || job.height < 1 || scene.materials.empty() || options.tile < 1) return {};
  Shared s;
  s.shapes = shapes;
  s.bvh.emplace(scene.instances);  // once per scene, shared by every thread
  return render_shared(s, scene, job, options, stats, start);
}

}  // namespace csg::render
