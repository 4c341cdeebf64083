#include "runtime/render/cpu/tile_caster.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "csg/interval.hpp"
#include "runtime/render/core/ray_clip.hpp"

namespace csg::render::cpu {

namespace {
using I = ia::Interval<double>;

template <class T> bool may_hold_zero(ia::Interval<T> f) {
  if (std::isnan(f.lo) || std::isnan(f.hi)) return true;  // NaN never drops
  return !f.is_empty() && f.contains_zero();
}

// Whether the ray still looks for its first hit somewhere in [ta, tb].
bool live_in(const TileRay& r, double ta, double tb) { return r.in_bounds && !r.done && r.t0 <= tb && r.t1 >= ta; }
}  // namespace

TileCaster::TileCaster(const CpuOptions& options, double eps, std::int64_t max_steps,
                       CpuStats& stats)
    : options_(options), eps_(eps), max_steps_(max_steps), stats_(stats), packets_(options.float_boxes) {}

void TileCaster::cast(Field& field, std::vector<TileRay>& rays, int w, int h) {
  rays_ = &rays;
  width_ = w;
  field_for_cap_ = &field;
  if (!options_.region_cull) {
    std::vector<TileRay*> group;
    for (TileRay& r : rays) {
      if (!r.in_bounds) continue;
      group.push_back(&r);
      if (group.size() == kLanes) {
        bisect(field, group, -HUGE_VAL, HUGE_VAL);
        group.clear();
      }
    }
    if (!group.empty()) bisect(field, group, -HUGE_VAL, HUGE_VAL);
    return;
  }
  double ta = HUGE_VAL, tb = -HUGE_VAL;
  for (const TileRay& r : rays) {
    if (!r.in_bounds) continue;
    ta = std::min(ta, r.t0);
    tb = std::max(tb, r.t1);
  }
  if (ta <= tb) node(field, 0, 0, w, h, ta, tb);
}

// One (rect, [ta, tb]) of the subdivision: the box enclosing o + t d for
// every live ray of the rect and t in its span within [ta, tb]; dropped
// when the field's enclosure over it excludes 0, else split (the rect while
// it holds more rays than a packet and is wider than the segment is deep,
// else the segment, near half first) or, once small, bisected per ray.
void TileCaster::node(Field& field, int x0, int y0, int w, int h, double ta, double tb) {
  std::vector<TileRay>& rays = *rays_;
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  double dlo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, dhi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  int live = 0;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) {
      const TileRay& r = rays[static_cast<std::size_t>(y * width_ + x)];
      if (!live_in(r, ta, tb)) continue;
      ++live;
      const SegmentBox box = segment_box(r.ray, std::max(ta, r.t0), std::min(tb, r.t1));
      const I c3[3] = {box.x, box.y, box.z};
      const double d[3] = {r.ray.dir.x, r.ray.dir.y, r.ray.dir.z};
      for (int k = 0; k < 3; ++k) {
        const I c = c3[k];
        lo[k] = std::min(lo[k], c.lo);
        hi[k] = std::max(hi[k], c.hi);
        dlo[k] = std::min(dlo[k], d[k]);
        dhi[k] = std::max(dhi[k], d[k]);
      }
    }
  if (live == 0) return;
  ++stats_.region_evals;
  const SegmentBox node_box{I::of(lo[0], hi[0]), I::of(lo[1], hi[1]), I::of(lo[2], hi[2])};
  bool maybe;
  if (options_.float_boxes) {
    const SegmentBoxF fb = narrow_outward(node_box);
    maybe = may_hold_zero(field.box(fb.x, fb.y, fb.z));
  } else {
    maybe = may_hold_zero(field.box(node_box.x, node_box.y, node_box.z));
  }
  if (!maybe) {
    ++stats_.regions_culled;
    return;
  }
  std::unique_ptr<Field> specialized;
  Field* f = &field;
  if (options_.specialize) {
    specialized = field.specialize(Region{{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}});
    ++stats_.specializations;
    f = specialized.get();
  }
  const double depth = tb - ta;
  const double spread = std::max({dhi[0] - dlo[0], dhi[1] - dlo[1], dhi[2] - dlo[2]});
  const double lateral = spread * std::max(std::abs(ta), std::abs(tb));
  const double mid = 0.5 * (ta + tb);
  const bool can_split_segment = depth > eps_ && mid > ta && mid < tb;
  if (live > kLanes && (lateral >= depth || !can_split_segment)) {
    if (w >= h) {
      node(*f, x0, y0, w / 2, h, ta, tb);
      node(*f, x0 + w / 2, y0, w - w / 2, h, ta, tb);
    } else {
      node(*f, x0, y0, w, h / 2, ta, tb);
      node(*f, x0, y0 + h / 2, w, h - h / 2, ta, tb);
    }
    return;
  }
  if (can_split_segment && (depth > lateral || live > kLanes)) {
    node(*f, x0, y0, w, h, ta, mid);
    node(*f, x0, y0, w, h, mid, tb);
    return;
  }
  TileRay* group[kLanes];
  std::size_t n = 0;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) {
      TileRay& r = rays[static_cast<std::size_t>(y * width_ + x)];
      if (!live_in(r, ta, tb)) continue;
      group[n++] = &r;
      if (n == kLanes) {
        bisect(*f, {group, n}, ta, tb);
        n = 0;
      }
    }
  if (n > 0) bisect(*f, {group, n}, ta, tb);
}

void TileCaster::bisect(Field& field, std::span<TileRay* const> rays, double ta, double tb) {
  LaneRay lanes[kLanes];
  LaneResult results[kLanes];
  for (std::size_t k = 0; k < rays.size(); ++k) {
    const TileRay& r = *rays[k];
    lanes[k] = LaneRay{r.ray, std::max(ta, r.t0), std::min(tb, r.t1), max_steps_ - r.evals};
  }
  packets_.cast(field, {lanes, rays.size()}, eps_, {results, rays.size()});
  for (std::size_t k = 0; k < rays.size(); ++k) {
    TileRay& r = *rays[k];
    const LaneResult& res = results[k];
    r.evals += res.evals;
    stats_.interval_evals += res.evals;
    if (res.capped && options_.region_cull) {
      // The cap's answer is defined on the ray's own tree of halvings of
      // [t0, t1] (docs/rendering.md): cast it again that way, as it is rare.
      const LaneRay whole{r.ray, r.t0, r.t1, max_steps_};
      LaneResult plain;
      packets_.cast(*field_for_cap_, {&whole, 1}, eps_, {&plain, 1});
      stats_.interval_evals += plain.evals;
      r.done = true;
      r.hit = plain.hit;
      r.capped = plain.capped;
      r.t = plain.t;
    } else if (res.hit) {
      r.done = r.hit = true;
      r.capped = res.capped;
      r.t = res.t;
    } else if (tb >= r.t1) {
      r.done = true;  // the rest of its span was dropped: a miss
    }
  }
}

}  // namespace csg::render::cpu
