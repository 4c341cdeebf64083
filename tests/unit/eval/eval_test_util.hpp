#pragma once
// Shared by the tape VM tests: bitwise equality with NaN, random points and
// boxes inside a scene's bounds.
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

#include "compiler/ir/ir.hpp"
#include "csg/interval.hpp"

namespace csg::eval::test {

inline bool same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) || (std::isnan(a) && std::isnan(b));
}
inline bool same(float a, float b) {
  return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b) || (std::isnan(a) && std::isnan(b));
}
template <class T> bool same(ia::Interval<T> a, ia::Interval<T> b) {
  return (a.is_empty() && b.is_empty()) || (same(a.lo, b.lo) && same(a.hi, b.hi));
}

struct Box {
  double lo[3], hi[3];
};

// A box of a random size, from 1e-3 of the bounds to all of them.
inline Box random_box(const ir::Function& fn, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double frac = std::pow(10.0, -3.0 * unit(rng));
  Box b{};
  for (int a = 0; a < 3; ++a) {
    const double extent = fn.bounds_hi[a] - fn.bounds_lo[a], w = frac * extent;
    b.lo[a] = fn.bounds_lo[a] + unit(rng) * (extent - w);
    b.hi[a] = b.lo[a] + w;
  }
  return b;
}
// Corners for s < 8, then random points of the box.
inline void point_in(const Box& b, int s, std::mt19937_64& rng, double (&q)[3]) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int a = 0; a < 3; ++a) {
    const double u = s < 8 ? ((s >> a) & 1) : unit(rng);
    q[a] = std::fmin(b.lo[a] + u * (b.hi[a] - b.lo[a]), b.hi[a]);
  }
}
// A box inside b.
inline Box sub_box(const Box& b, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Box s{};
  for (int a = 0; a < 3; ++a) {
    const double u = unit(rng), v = unit(rng);
    s.lo[a] = b.lo[a] + std::fmin(u, v) * (b.hi[a] - b.lo[a]);
    s.hi[a] = std::fmin(b.lo[a] + std::fmax(u, v) * (b.hi[a] - b.lo[a]), b.hi[a]);
  }
  return s;
}

}  // namespace csg::eval::test
