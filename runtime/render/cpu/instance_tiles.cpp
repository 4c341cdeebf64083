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
    // The rays that cross the box before their best hit, and the rect of
    // pixels around them: the tile caster runs on that rect alone.
    spans_.assign(rays.size(), std::nullopt);
    int x0 = w, x1 = -1, y0 = h, y1 = -1;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t k = static_cast<std::size_t>(y * w + x);
        spans_[k] = span_in(rays[k], walk.bvh().box(e.instance), rays[k].hit ? rays[k].t : HUGE_VAL);
        if (!spans_[k]) continue;
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
    if (x1 < 0) continue;  // every ray's best hit lies before this box
    const int rw = x1 - x0 + 1, rh = y1 - y0 + 1;
    placed_rays_.assign(static_cast<std::size_t>(rw * rh), TileRay{});
    for (int y = 0; y < rh; ++y)
      for (int x = 0; x < rw; ++x) {
        const std::size_t k = static_cast<std::size_t>((y0 + y) * w + x0 + x);
        TileRay& p = placed_rays_[static_cast<std::size_t>(y * rw + x)];
        p.ray = rays[k].ray;
        if (!spans_[k]) continue;
        p.in_bounds = true;
        p.t0 = spans_[k]->t0;
        p.t1 = spans_[k]->t1;
      }
    tiles_->cast(walk.field(e.instance), placed_rays_, rw, rh);
    for (int y = 0; y < rh; ++y)
      for (int x = 0; x < rw; ++x) {
        const std::size_t k = static_cast<std::size_t>((y0 + y) * w + x0 + x);
        const TileRay& p = placed_rays_[static_cast<std::size_t>(y * rw + x)];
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
