#include "runtime/render/embree/render_embree.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "runtime/render/core/cut_face.hpp"
#include "runtime/render/core/pixel_record.hpp"
#include "runtime/render/core/placed_field.hpp"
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
  std::span<const Field* const> shapes;  // one Field (the scene's), or one per shape of scene->instances
  const EmbreeOptions* options = nullptr;
  const embree::EmbreeScene* embree = nullptr;
  ShadingSetup setup;
};

// One thread's Fields: its clone of each shape, bound to the job's inputs,
// and the Field of each Embree object (the scene's own, or each instance's
// shape placed).
struct WorkerFields {
  std::vector<std::unique_ptr<Field>> shapes;
  std::vector<std::unique_ptr<PlacedField>> placed;
  std::vector<Field*> objects;

  explicit WorkerFields(const Shared& s) {
    for (const Field* f : s.shapes) {
      shapes.push_back(f->clone());
      shapes.back()->set_inputs(s.job->t, s.setup.params);
    }
    if (s.scene->instances.empty()) {
      objects.push_back(shapes.front().get());
      return;
    }
    for (const Instance& in : s.scene->instances) {
      placed.push_back(std::make_unique<PlacedField>(*shapes[in.placement.shape], in.placement));
      objects.push_back(placed.back().get());
    }
  }
};

// One thread's Fields, caster and counters.
class Worker final : public SurfaceTracer {
 public:
  explicit Worker(const Shared& s) : s_(s), fields_(s), caster_(*s.embree, fields_.objects, s.job->max_steps) {}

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
    std::array<Ray, kPacket> rays, rest;
    std::array<EmbreeHit, kPacket> hits, rest_hits;
    std::array<Vec3, kPacket> faces;
    std::array<std::size_t, kPacket> rest_index;
    for (int i0 = 0; i0 < job.width; i0 += kPacket) {
      const std::size_t n = static_cast<std::size_t>(std::min(kPacket, job.width - i0));
      // The rays that meet a cut face are answered; Embree casts the rest.
      std::size_t m = 0;
      for (std::size_t k = 0; k < n; ++k) {
        rays[k] = primary_ray(s_.setup.frame, job.width, job.height, i0 + static_cast<int>(k), j);
        faces[k] = Vec3{};
        if (!cut_face(rays[k], hits[k], faces[k])) {
          rest[m] = rays[k];
          rest_index[m++] = k;
        }
      }
      const std::int64_t before = caster_.interval_evals();
      if (s_.options->packets) {
        if (m > 0) caster_.intersect8({rest.data(), m}, 0, job.eps, rest_hits);
      } else {
        for (std::size_t k = 0; k < m; ++k) rest_hits[k] = caster_.intersect(rest[k], 0, job.eps);
      }
      for (std::size_t k = 0; k < m; ++k) hits[rest_index[k]] = rest_hits[k];
      stats.interval_evals += caster_.interval_evals() - before;
      for (std::size_t k = 0; k < n; ++k)
        pixel(rays[k], hits[k], faces[k], img, img.index(i0 + static_cast<int>(k), j));
    }
  }

 private:
  // render/core's cut face at the primary ray's entry into the scene's
  // bounds, through the object whose box holds the entry point (objects
  // whose box does not hold it have no solid there).
  bool cut_face(const Ray& ray, EmbreeHit& hit, Vec3& face) {
    if (s_.job->open_bounds) return false;
    const std::optional<Span> span = clip_to_box(ray, s_.scene->bounds_lo, s_.scene->bounds_hi, 0);
    if (!span) return false;
    const Vec3 p = ray.origin + span->t0 * ray.dir;
    const double c[3] = {p.x, p.y, p.z};
    const std::vector<embree::Object>& objects = s_.embree->objects();
    for (std::size_t k = 0; k < objects.size(); ++k) {
      const embree::Object& o = objects[k];
      bool holds = true;
      for (int a = 0; a < 3; ++a) {
        // The entry lies on a face up to rounding: a margin far above it.
        const double margin = 0x1p-20 * (o.hi[a] - o.lo[a]) + 0x1p-40 * std::abs(c[a]);
        holds = holds && c[a] >= o.lo[a] - margin && c[a] <= o.hi[a] + margin;
      }
      if (!holds) continue;
      ++stats.interval_evals;
      if (!enters_solid(*fields_.objects[k], ray, *span)) continue;
      hit = EmbreeHit{true, span->t0, false, static_cast<std::uint32_t>(k)};
      face = span->face;
      return true;
    }
    return false;
  }

  // Counts the ray; its hit record when it hit.
  std::optional<SurfaceHit> record(const Ray& ray, const EmbreeHit& h, std::int64_t evals_before, Vec3 face = {}) {
    ++stats.rays;
    stats.interval_evals += caster_.interval_evals() - evals_before;
    if (!h.hit) return std::nullopt;
    if (h.capped) ++stats.capped_rays;
    return surface_hit(*fields_.objects[h.object], *s_.scene, s_.setup, ray, h.t, face);
  }

  void pixel(const Ray& ray, const EmbreeHit& h, Vec3 face, image::Image& img, std::size_t index) {
    const std::int64_t capped_before = stats.capped_rays;
    const std::optional<SurfaceHit> hit = record(ray, h, caster_.interval_evals(), face);
    ++stats.primary_rays;
    stats.capped_primary += stats.capped_rays - capped_before;
    write_pixel(img, index, hit, shade_pixel(*this, *s_.scene, *s_.job, s_.setup, ray, hit));
  }

  const Shared& s_;
  WorkerFields fields_;
  EmbreeCaster caster_;
};

image::Image render_with(std::span<const Field* const> shapes, const SceneDesc& scene, const RenderJob& job,
                         const EmbreeOptions& options, EmbreeStats* stats,
                         std::chrono::steady_clock::time_point start, const embree::EmbreeScene& embree_scene) {
  Shared s;
  s.job = &job;
  s.scene = &scene;
  s.shapes = shapes;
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

}  // namespace

image::Image render_embree(const Field& field, const SceneDesc& scene, const RenderJob& job,
                           const EmbreeOptions& options, EmbreeStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  if (stats) *stats = EmbreeStats{};
  if (job.width < 1 || job.height < 1 || scene.materials.empty()) return {};
  // One placed object: the scene's shape in its bounds (its instances, if
  // any, are render_embree_instances' to walk).
  SceneDesc plain = scene;
  plain.instances.clear();
  embree::Object object;
  std::copy_n(scene.bounds_lo, 3, object.lo);
  std::copy_n(scene.bounds_hi, 3, object.hi);
  const embree::EmbreeScene embree_scene({object}, options.threads);
  const Field* one[] = {&field};
  return render_with(one, plain, job, options, stats, start, embree_scene);
}

image::Image render_embree_instances(std::span<const Field* const> shapes, const SceneDesc& scene,
                                     const RenderJob& job, const EmbreeOptions& options, EmbreeStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  if (stats) *stats = EmbreeStats{};
  if (shapes.size() != scene.shapes.size() || scene.instances.empty())
    throw std::invalid_argument("render_embree_instances: one Field per shape, and instances to place them");
  if (job.width < 1 || job.height < 1 || scene.materials.empty()) return {};
  std::vector<embree::Object> boxes;
  for (const Box& b : scene.shapes) {
    embree::Object o;
    std::copy_n(b.lo, 3, o.lo);
    std::copy_n(b.hi, 3, o.hi);
    boxes.push_back(o);
  }
  std::vector<embree::PlacedObject> placed;
  for (const Instance& in : scene.instances) {
    embree::PlacedObject p;
    std::copy_n(in.world.lo, 3, p.world.lo);
    std::copy_n(in.world.hi, 3, p.world.hi);
    p.placement = in.placement;
    placed.push_back(p);
  }
  const embree::EmbreeScene embree_scene(std::move(boxes), placed, options.threads);
  return render_with(shapes, scene, job, options, stats, start, embree_scene);
}

}  // namespace csg::render
