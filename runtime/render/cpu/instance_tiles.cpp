#include "runtime/render/cpu/instance_tiles.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "runtime/render/core/ray_clip.hpp"

namespace csg::render::cpu {

namespace {

// The box holding every point of every ray's span (its ends in
// round-to-nearest, widened by their error bound: ray_clip.hpp); false when
// no ray meets the bounds.
bool frustum_box(const std::vector<TileRay>& rays, Box& box) {
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}, scale[3] = {0, 0, 0};
  bool any = false;
  for (const TileRay& r : rays) {
    if (!r.in_bounds) continue;
    any = true;
    const double o[3] = {r.ray.origin.x, r.ray.origin.y, r.ray.origin.z};
    const double d[3] = {r.ray.dir.x, r.ray.dir.y, r.ray.dir.z};
    for (int k = 0; k < 3; ++k) {
      const NearestRange c = nearest_range(o[k], d[k], r.t0, r.t1);
      lo[k] = std::min(lo[k], c.lo);
      hi[k] = std::max(hi[k], c.hi);
      scale[k] = std::max(scale[k], c.scale);
    }
  }
  for (int k = 0; k < 3; ++k) {
    const ia::Interval<double> v = widen_nearest(lo[k], hi[k], scale[k]);
    box.lo[k] = v.lo;
    box.hi[k] = v.hi;
  }
  return any;
}

// The span of r inside `box` and before `limit` (its best hit so far).
std::optional<Span> span_in(const TileRay& r, const Box& box, double limit) {
  if (!r.in_bounds) return std::nullopt;
  std::optional<Span> s = clip_to_box(r.ray, box.lo, box.hi, r.t0);
  if (!s) return std::nullopt;
  s->t1 = std::min({s->t1, r.t1, limit});
  if (!(s->t0 <= s->t1)) return std::nullopt;
  return s;
}

}  // namespace

void InstanceTiles::cast(InstanceWalk& walk, std::vector<TileRay>& rays, int w, int h,
                         std::vector<std::uint32_t>& instance_of) {
  instance_of.assign(rays.size(), 0);
  Box frustum;
  if (!frustum_box(rays, frustum)) return;
  walk.bvh().box_query(frustum, candidates_);
  order_.clear();
  for (std::uint32_t c : candidates_) {
    double entry = HUGE_VAL;
    for (const TileRay& r : rays)
      if (const std::optional<Span> s = span_in(r, walk.bvh().box(c), HUGE_VAL)) entry = std::min(entry, s->t0);
    if (entry < HUGE_VAL) order_.push_back({c, entry});
  }
  std::sort(order_.begin(), order_.end(), [](const Entry& a, const Entry& b) {
    return a.t0 < b.t0 || (a.t0 == b.t0 && a.instance < b.instance);
  });
  for (const Entry& e : order_) {
    placed_rays_.assign(rays.size(), TileRay{});
    bool live = false;
    for (std::size_t k = 0; k < rays.size(); ++k) {
      TileRay& p = placed_rays_[k];
      p.ray = rays[k].ray;
      const std::optional<Span> s = span_in(rays[k], walk.bvh().box(e.instance), rays[k].hit ? rays[k].t : HUGE_VAL);
      if (!s) continue;
      p.in_bounds = live = true;
      p.t0 = s->t0;
      p.t1 = s->t1;
    }
    if (!live) continue;  // every ray's best hit lies before this box
    tiles_->cast(walk.field(e.instance), placed_rays_, w, h);
    for (std::size_t k = 0; k < rays.size(); ++k) {
      const TileRay& p = placed_rays_[k];
      TileRay& r = rays[k];
      if (!p.hit || (r.hit && !(p.t < r.t))) continue;
      r.hit = r.done = true;
      r.t = p.t;
      r.capped = p.capped;
      instance_of[k] = e.instance;
    }
  }
}

}  // namespace csg::render::cpu
