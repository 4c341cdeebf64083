#include "runtime/render/cpu/packet_caster.hpp"

#include <cmath>

#include "csg/interval.hpp"

namespace csg::render::cpu {

namespace {
using I = ia::Interval<double>;

// The ray's coordinate over a segment: o + seg d, outward rounded.
I coordinate(double o, double d, I seg) { return I::point(o) + seg * I::point(d); }

bool may_hold_zero(I f) {
  if (std::isnan(f.lo) || std::isnan(f.hi)) return true;  // NaN never drops
  return !f.is_empty() && f.contains_zero();
}
}  // namespace

PacketCaster::PacketCaster() {
  for (auto& s : stacks_) s.reserve(64);
}

void PacketCaster::cast(Field& field, std::span<const LaneRay> rays, double eps, std::span<LaneResult> out) {
  const std::size_t n = rays.size();
  double a[kLanes], b[kLanes];
  std::size_t active[kLanes];
  std::size_t count = 0;
  for (std::size_t k = 0; k < n; ++k) {
    out[k] = LaneResult{};
    a[k] = rays[k].a;
    b[k] = rays[k].b;
    stacks_[k].clear();
    active[count++] = k;
  }
  std::array<I, kLanes> bx, by, bz, f;
  while (count > 0) {
    // Lanes out of budget answer the cap before the next evaluation.
    std::size_t kept = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t k = active[i];
      if (out[k].evals >= rays[k].budget) {
        out[k].hit = true;
        out[k].capped = true;
        out[k].t = 0.5 * (a[k] + b[k]);
      } else {
        active[kept++] = k;
      }
    }
    count = kept;
    if (count == 0) break;
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t k = active[i];
      const Ray& r = rays[k].ray;
      const I seg = I::of(a[k], b[k]);
      bx[i] = coordinate(r.origin.x, r.dir.x, seg);
      by[i] = coordinate(r.origin.y, r.dir.y, seg);
      bz[i] = coordinate(r.origin.z, r.dir.z, seg);
    }
    const std::size_t m = count;
    field.boxes(BoxBatch<double>{{bx.data(), m}, {by.data(), m}, {bz.data(), m}}, {f.data(), m});
    kept = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const std::size_t k = active[i];
      ++out[k].evals;
      std::vector<double>& stack = stacks_[k];
      if (!may_hold_zero(f[i])) {
        if (stack.empty()) continue;  // every segment dropped: a miss
        a[k] = b[k];
        b[k] = stack.back();
        stack.pop_back();
        active[kept++] = k;
        continue;
      }
      const double mid = 0.5 * (a[k] + b[k]);
      if (b[k] - a[k] <= eps || mid <= a[k] || mid >= b[k]) {
        out[k].hit = true;
        out[k].t = mid;
        continue;
      }
      stack.push_back(b[k]);
      b[k] = mid;
      active[kept++] = k;
    }
    count = kept;
  }
}

}  // namespace csg::render::cpu
