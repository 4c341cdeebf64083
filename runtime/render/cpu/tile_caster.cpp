#include "runtime/render/cpu/tile_caster.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <type_traits>

#include "csg/interval.hpp"
#include "runtime/render/core/ray_clip.hpp"

namespace csg::render::cpu {

namespace {
using I = ia::Interval<double>;

template <class T> bool may_hold_zero(ia::Interval<T> f) {
  if (std::isnan(f.lo) || std::isnan(f.hi)) return true;  // NaN never drops
  return !f.is_empty() && f.contains_zero();
}

constexpr int kSpecializeMinRays = 2 * kLanes;

// Whether the ray still looks for its first hit somewhere in [ta, tb].
bool live_in(const TileRay& r, double ta, double tb) { return r.in_bounds && !r.done && r.t0 <= tb && r.t1 >= ta; }
}  // namespace

TileCaster::TileCaster(const CpuOptions& options, double eps, std::int64_t max_steps,
                       CpuStats& stats)
    : options_(options), eps_(eps), max_steps_(max_steps), stats_(stats), packets_(options.float_boxes, options.refine, options.float_boxes && options.lookahead) {}

void TileCaster::cast(Field& field, std::vector<TileRay>& rays, int w, int h) {
  rays_ = &rays;
  width_ = w;
  field_for_cap_ = &field;
  if (!options_.region_cull) {
    // The tile's rays in one cast: lanes refill as rays finish.
    for (TileRay& r : rays)
      if (r.in_bounds && !r.done) enqueue(field, r, -HUGE_VAL, HUGE_VAL);
    flush();
    return;
  }
  double ta = HUGE_VAL, tb = -HUGE_VAL;
  for (const TileRay& r : rays) {
    if (!r.in_bounds || r.done) continue;
    ta = std::min(ta, r.t0);
    tb = std::max(tb, r.t1);
  }
  if (ta <= tb) node(field, 0, 0, w, h, ta, tb);
  flush();
}

// The hull of the live rays of a rect over [ta, tb]: their ends in
// round-to-nearest (one error bound for all, in hull_box), origins, directions.
TileCaster::Hull TileCaster::hull(int x0, int y0, int w, int h, double ta, double tb) {
  const std::vector<TileRay>& rays = *rays_;
  Hull u;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) {
      const TileRay& r = rays[static_cast<std::size_t>(y * width_ + x)];
      // Whether a queued ray is still live is known once the queue is cast
      // (which touches no ray of this rect before it in the loop).
      if (r.queued) flush();
      if (!live_in(r, ta, tb)) continue;
      ++u.live;
      const double a = std::max(ta, r.t0), b = std::min(tb, r.t1);
      const double o[3] = {r.ray.origin.x, r.ray.origin.y, r.ray.origin.z};
      const double d[3] = {r.ray.dir.x, r.ray.dir.y, r.ray.dir.z};
      for (int k = 0; k < 3; ++k) {
        const NearestRange c = nearest_range(o[k], d[k], a, b);
        u.lo[k] = std::min(u.lo[k], c.lo);
        u.hi[k] = std::max(u.hi[k], c.hi);
        u.scale[k] = std::max(u.scale[k], c.scale);
        u.olo[k] = std::min(u.olo[k], o[k]);
        u.ohi[k] = std::max(u.ohi[k], o[k]);
        u.dlo[k] = std::min(u.dlo[k], d[k]);
        u.dhi[k] = std::max(u.dhi[k], d[k]);
      }
    }
  return u;
}

namespace {
// The widened box of a hull's coordinate k in T.
template <class T> ia::Interval<T> hull_box(const TileCaster::Hull& u, int k) {
  if constexpr (std::is_same_v<T, float>) return widen_nearest_float(u.lo[k], u.hi[k], u.scale[k]);
  else return widen_nearest(u.lo[k], u.hi[k], u.scale[k]);
}

template <class T>
void evaluate_in(Field& field, std::span<const TileCaster::Hull* const> hulls, bool* maybe, Region* regions) {
  const std::size_t n = hulls.size();
  ia::Interval<T> b[3][2], f[2];
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) b[k][i] = hull_box<T>(*hulls[i], k);
  field.boxes(BoxBatch<T>{{b[0], n}, {b[1], n}, {b[2], n}}, {f, n});
  for (std::size_t i = 0; i < n; ++i) {
    maybe[i] = may_hold_zero(f[i]);
    const auto d = [](T v) { return static_cast<double>(v); };
    regions[i] = Region{{d(b[0][i].lo), d(b[1][i].lo), d(b[2][i].lo)}, {d(b[0][i].hi), d(b[1][i].hi), d(b[2][i].hi)}};
  }
}
}  // namespace

// Whether the field may hold 0 over each hull's box (up to 2, one Field
// call), and the region each box spans.
void TileCaster::evaluate(Field& field, std::span<const Hull* const> hulls, bool* maybe, Region* regions) {
  stats_.region_evals += static_cast<std::int64_t>(hulls.size());
  if (options_.float_boxes) evaluate_in<float>(field, hulls, maybe, regions);
  else evaluate_in<double>(field, hulls, maybe, regions);
}

void TileCaster::node(Field& field, int x0, int y0, int w, int h, double ta, double tb) {
  const Hull u = hull(x0, y0, w, h, ta, tb);
  if (u.live == 0) return;
  const Hull* one[1] = {&u};
  bool maybe;
  Region region;
  evaluate(field, one, &maybe, &region);
  visit(field, x0, y0, w, h, ta, tb, u, maybe, region);
}

// One (rect, [ta, tb]) of the subdivision, its hull evaluated: dropped when
// the field's enclosure over it excludes 0, else split (the rect while it
// holds more rays than a packet and is wider than the segment is deep, else
// the segment, near half first) or, once small, bisected per ray. The two
// halves of a rect hold different rays, so their boxes go in one call.
void TileCaster::visit(Field& field, int x0, int y0, int w, int h, double ta, double tb, const Hull& u, bool maybe,
                       const Region& region) {
  if (!maybe) {
    ++stats_.regions_culled;
    return;
  }
  std::unique_ptr<Field> specialized;
  Field* f = &field;
  // A specialization costs a few box evaluations of the whole tape: it pays
  // only where many rays evaluate below it (measured, docs/performance.md).
  // Skipped where the Field has nothing left to prune (no choice on its
  // tapes, or every one decided above): its specialization would equal it.
  if (options_.specialize && u.live > kSpecializeMinRays && field.specializable()) {
    specialized = field.specialize(region);
    ++stats_.specializations;
    f = specialized.get();
  }
  descend(*f, x0, y0, w, h, ta, tb, u);
  // The queued rays are cast on the specialized Field before it goes.
  if (specialized && queue_field_ == specialized.get()) flush();
}

// A visited node's children (split rect or segment) or, at a leaf, its rays queued.
void TileCaster::descend(Field& field, int x0, int y0, int w, int h, double ta, double tb, const Hull& u) {
  std::vector<TileRay>& rays = *rays_;
  const int live = u.live;
  const double depth = tb - ta;
  // How wide the rect's rays spread over the segment: origins (orthographic
  // cameras) plus directions times distance (perspective).
  double lateral = 0;
  for (int k = 0; k < 3; ++k)
    lateral = std::max(lateral, (u.ohi[k] - u.olo[k]) + (u.dhi[k] - u.dlo[k]) * std::max(std::abs(ta), std::abs(tb)));
  const double mid = 0.5 * (ta + tb);
  const bool can_split_segment = depth > eps_ && mid > ta && mid < tb;
  if (live > kLanes && (lateral >= depth || !can_split_segment)) {
    int rx[2] = {x0, x0}, ry[2] = {y0, y0}, rw[2] = {w, w}, rh[2] = {h, h};
    if (w >= h) {
      rw[0] = w / 2;
      rx[1] = x0 + w / 2;
      rw[1] = w - w / 2;
    } else {
      rh[0] = h / 2;
      ry[1] = y0 + h / 2;
      rh[1] = h - h / 2;
    }
    const Hull halves[2] = {hull(rx[0], ry[0], rw[0], rh[0], ta, tb), hull(rx[1], ry[1], rw[1], rh[1], ta, tb)};
    const Hull* live_halves[2];
    int index[2];
    std::size_t n = 0;
    for (int i = 0; i < 2; ++i)
      if (halves[i].live > 0) {
        index[n] = i;
        live_halves[n++] = &halves[i];
      }
    if (n == 0) return;
    bool maybes[2];
    Region regions[2];
    evaluate(field, {live_halves, n}, maybes, regions);
    for (std::size_t j = 0; j < n; ++j) {
      const int i = index[j];
      visit(field, rx[i], ry[i], rw[i], rh[i], ta, tb, halves[i], maybes[j], regions[j]);
    }
    return;
  }
  if (can_split_segment && (depth > lateral || live > kLanes)) {
    node(field, x0, y0, w, h, ta, mid);
    node(field, x0, y0, w, h, mid, tb);
    return;
  }
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) {
      TileRay& r = rays[static_cast<std::size_t>(y * width_ + x)];
      if (live_in(r, ta, tb)) enqueue(field, r, ta, tb);
    }
}

void TileCaster::enqueue(Field& field, TileRay& r, double ta, double tb) {
  if (queue_field_ != &field) flush();
  queue_field_ = &field;
  r.queued = true;
  queued_.push_back(&r);
  queued_tb_.push_back(tb);
  lanes_.push_back(LaneRay{r.ray, std::max(ta, r.t0), std::min(tb, r.t1), max_steps_ - r.evals});
}

void TileCaster::flush() {
  if (queued_.empty()) {
    queue_field_ = nullptr;
    return;
  }
  results_.resize(lanes_.size());
  packets_.cast(*queue_field_, lanes_, eps_, results_);
  for (std::size_t k = 0; k < queued_.size(); ++k) {
    TileRay& r = *queued_[k];
    const LaneResult& res = results_[k];
    r.queued = false;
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
      stats_.refined_primary += plain.refined;
    } else if (res.hit) {
      stats_.refined_primary += res.refined;
      r.done = r.hit = true;
      r.capped = res.capped;
      r.t = res.t;
    } else if (queued_tb_[k] >= r.t1) {
      r.done = true;  // the rest of its span was dropped: a miss
    }
  }
  queued_.clear();
  queued_tb_.clear();
  lanes_.clear();
  queue_field_ = nullptr;
}

}  // namespace csg::render::cpu
