#include "runtime/render/cpu/packet_caster.hpp"

#include <cmath>
#include <utility>

#include "csg/interval.hpp"
#include "runtime/render/core/ray_clip.hpp"
#include "runtime/render/cpu/leaf_refine.hpp"

namespace csg::render::cpu {

namespace {
using I = ia::Interval<double>;
using If = ia::Interval<float>;

template <class T> bool may_hold_zero(ia::Interval<T> f) {
  if (std::isnan(f.lo) || std::isnan(f.hi)) return true;  // NaN never drops
  return !f.is_empty() && f.contains_zero();
}
}  // namespace

PacketCaster::PacketCaster(bool float_boxes, bool refine, bool lookahead)
    : float_boxes_(float_boxes), refine_(refine), lookahead_(lookahead) {
  for (auto& s : stacks_) s.reserve(64);
}

namespace {
// A lane's bisection state as its next steps would leave it: the segment
// [a, b], and its stack of far ends as the lane's real stack less `pops`
// of its top, plus `pushed` on top.
struct Lookahead {
  double a, b;
  std::size_t pops;
  int pushed_count;
  double pushed[kLanes];
};

// Whether [a, b], holding 0, is the hit leaf (step 2's test).
bool is_leaf(double a, double b, double eps) {
  const double mid = 0.5 * (a + b);
  return b - a <= eps || mid <= a || mid >= b;
}
}  // namespace

void PacketCaster::cast(Field& field, std::span<const LaneRay> rays, double eps, std::span<LaneResult> out) {
  const std::size_t n = rays.size();
  // Lane i works on ray r[i] over [a[i], b[i]], its far ends in stacks_[i];
  // lanes 0..count-1 work, and a lane whose ray finishes takes the next ray.
  double a[kLanes], b[kLanes];
  std::size_t r[kLanes];
  std::size_t count = 0, next = 0;
  auto refill = [&] {
    for (; count < kLanes && next < n; ++count, ++next) {
      out[next] = LaneResult{};
      r[count] = next;
      a[count] = rays[next].a;
      b[count] = rays[next].b;
      stacks_[count].clear();
    }
  };
  // Keeps lane i as lane `kept` (lanes below i that finished are dropped).
  auto keep = [&](std::size_t i, std::size_t& kept) {
    if (i != kept) {
      r[kept] = r[i];
      a[kept] = a[i];
      b[kept] = b[i];
      std::swap(stacks_[kept], stacks_[i]);
    }
    ++kept;
  };
  // One call's boxes: entry j is segment [ea[j], eb[j]] of lane el[j]; the
  // first `count` are the lanes' own segments, the rest (lookahead) the
  // segments their next steps would take, either way each step goes.
  double ea[kLanes], eb[kLanes];
  std::size_t el[kLanes];
  std::size_t entries = 0;
  auto add = [&](std::size_t lane, double sa, double sb) {
    ea[entries] = sa;
    eb[entries] = sb;
    el[entries++] = lane;
  };
  // Up to kLanes - count more segments, a breadth-first level of each
  // lane's outcomes at a time, lanes in turn.
  Lookahead frontier[kLanes][kLanes];
  std::size_t front_begin[kLanes], front_end[kLanes];
  auto look_ahead = [&] {
    for (std::size_t i = 0; i < count; ++i) {
      frontier[i][0] = Lookahead{a[i], b[i], 0, 0, {}};
      front_begin[i] = 0;
      front_end[i] = 1;
    }
    bool grew = true;
    while (entries < kLanes && grew) {
      grew = false;
      for (std::size_t i = 0; i < count && entries < kLanes; ++i) {
        if (front_begin[i] == front_end[i]) continue;
        const Lookahead st = frontier[i][front_begin[i]++];
        const std::vector<double>& stack = stacks_[i];
        // It holds 0 and splits: its near half next, its far half pushed.
        if (!is_leaf(st.a, st.b, eps) && st.pushed_count < kLanes) {
          Lookahead near = st;
          const double mid = 0.5 * (st.a + st.b);
          near.pushed[near.pushed_count++] = st.b;
          near.b = mid;
          add(i, near.a, near.b);
          if (front_end[i] < kLanes) frontier[i][front_end[i]++] = near;
          grew = true;
        }
        if (entries == kLanes) break;
        // It is dropped: the next far segment.
        Lookahead far = st;
        bool has_far = true;
        if (far.pushed_count > 0) {
          far.b = far.pushed[--far.pushed_count];
        } else if (far.pops < stack.size()) {
          far.b = stack[stack.size() - 1 - far.pops];
          ++far.pops;
        } else {
          has_far = false;  // a miss
        }
        if (has_far) {
          far.a = st.b;
          add(i, far.a, far.b);
          if (front_end[i] < kLanes) frontier[i][front_end[i]++] = far;
          grew = true;
        }
      }
    }
  };
  std::array<I, kLanes> bx, by, bz;
  std::array<If, kLanes> fx, fy, fz;
  std::array<bool, kLanes> maybe;
  while (true) {
    // Lanes out of budget answer the cap before the next evaluation (a
    // refilled ray too, which may start without budget).
    std::size_t kept = 0;
    do {
      refill();
      kept = 0;
      for (std::size_t i = 0; i < count; ++i) {
        const std::size_t k = r[i];
        if (out[k].evals >= rays[k].budget) {
          out[k].hit = true;
          out[k].capped = true;
          out[k].t = 0.5 * (a[i] + b[i]);
        } else {
          keep(i, kept);
        }
      }
      count = kept;
    } while (count < kLanes && next < n);
    if (count == 0) break;
    entries = 0;
    for (std::size_t i = 0; i < count; ++i) add(i, a[i], b[i]);
    if (lookahead_ && count < kLanes) look_ahead();
    const std::size_t m = entries;
    if (float_boxes_) {
      std::array<If, kLanes> f;
      for (std::size_t j = 0; j < m; ++j) {
        const SegmentBoxF box = segment_box_float(rays[r[el[j]]].ray, ea[j], eb[j]);
        fx[j] = box.x;
        fy[j] = box.y;
        fz[j] = box.z;
      }
      field.boxes(BoxBatch<float>{{fx.data(), m}, {fy.data(), m}, {fz.data(), m}}, {f.data(), m});
      for (std::size_t j = 0; j < m; ++j) maybe[j] = may_hold_zero(f[j]);
    } else {
      std::array<I, kLanes> f;
      for (std::size_t j = 0; j < m; ++j) {
        const SegmentBox box = segment_box(rays[r[el[j]]].ray, ea[j], eb[j]);
        bx[j] = box.x;
        by[j] = box.y;
        bz[j] = box.z;
      }
      field.boxes(BoxBatch<double>{{bx.data(), m}, {by.data(), m}, {bz.data(), m}}, {f.data(), m});
      for (std::size_t j = 0; j < m; ++j) maybe[j] = may_hold_zero(f[j]);
    }
    // Each lane takes its steps while the call evaluated the segment it is
    // on: the same steps, evaluations and cap as one call per step.
    auto evaluated = [&](std::size_t i, bool& result) {
      for (std::size_t j = 0; j < m; ++j)
        if (el[j] == i && ea[j] == a[i] && eb[j] == b[i]) {
          result = maybe[j];
          return true;
        }
      return false;
    };
    kept = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t k = r[i];
      std::vector<double>& stack = stacks_[i];
      bool working = true, holds = false;
      while (evaluated(i, holds)) {
        if (out[k].evals >= rays[k].budget) break;  // the cap answers at the next round
        ++out[k].evals;
        if (!holds) {
          if (stack.empty()) {  // every segment dropped: a miss
            working = false;
            break;
          }
          a[i] = b[i];
          b[i] = stack.back();
          stack.pop_back();
          continue;
        }
        const double mid = 0.5 * (a[i] + b[i]);
        if (is_leaf(a[i], b[i], eps)) {
          out[k].hit = true;
          out[k].t = mid;
          out[k].leaf_a = a[i];
          out[k].leaf_b = b[i];
          working = false;
          break;
        }
        stack.push_back(b[i]);
        b[i] = mid;
      }
      if (working) keep(i, kept);
    }
    count = kept;
  }
  if (refine_) refine(field, rays, out);
}

void PacketCaster::refine(Field& field, std::span<const LaneRay> rays, std::span<LaneResult> out) {
  hits_.clear();
  hit_rays_.clear();
  for (std::size_t k = 0; k < rays.size(); ++k)
    if (out[k].hit && !out[k].capped) {
      hits_.push_back(LeafHit{&rays[k].ray, out[k].leaf_a, out[k].leaf_b, out[k].t});
      hit_rays_.push_back(k);
    }
  if (hits_.empty()) return;
  refine_in_leaves(field, hits_);
  for (std::size_t i = 0; i < hits_.size(); ++i) {
    out[hit_rays_[i]].t = hits_[i].t;
    out[hit_rays_[i]].refined = hits_[i].refined;
  }
}

}  // namespace csg::render::cpu
