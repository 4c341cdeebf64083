#pragma once
// The enclosure check the example suites share: over 150 random boxes of a
// scene's bounds (a thousandth of it to all of it), the box enclosure holds
// the point values at the corners and at random points inside, evaluated
// wider than the box (long double for double boxes, double for float boxes).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "compiler/ir/interpreter.hpp"

namespace csg::test {

template <class T> struct Wider;
template <> struct Wider<double> { using type = long double; };
template <> struct Wider<float> { using type = double; };

template <class T>
inline void check_scene(const ir::Module& m, const ir::Function& fn, std::uint64_t seed) {
  using I = ia::Interval<T>;
  using W = typename Wider<T>::type;
  ir::PointEvaluator<W> point(fn);
  ir::BoxEvaluator<T> box(fn);
  std::vector<double> params = ir::default_params(m);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int failures = 0;
  for (int b = 0; b < 150 && failures < 5; ++b) {
    T lo[3], hi[3];
    // Box sizes from a thousandth of the scene to all of it.
    double frac = std::pow(10.0, -3.0 * unit(rng));
    for (int a = 0; a < 3; ++a) {
      double extent = fn.bounds_hi[a] - fn.bounds_lo[a];
      double w = frac * extent;
      double start = fn.bounds_lo[a] + unit(rng) * (extent - w);
      lo[a] = static_cast<T>(start);
      hi[a] = static_cast<T>(start + w);
      if (hi[a] < lo[a]) hi[a] = lo[a];
    }
    T t = static_cast<T>(unit(rng) * 3);
    I r = box.eval(I::of(lo[0], hi[0]), I::of(lo[1], hi[1]), I::of(lo[2], hi[2]), t, params);
    for (int s = 0; s < 24; ++s) {
      T q[3];
      for (int a = 0; a < 3; ++a) {
        // Corners first, then random interior points.
        double u = s < 8 ? ((s >> a) & 1) : unit(rng);
        q[a] = static_cast<T>(lo[a] + static_cast<T>(u) * (hi[a] - lo[a]));
        if (q[a] > hi[a]) q[a] = hi[a];
      }
      const W v = point.eval(static_cast<W>(q[0]), static_cast<W>(q[1]), static_cast<W>(q[2]), static_cast<W>(t),
                             params).field;
      if (std::isnan(v)) continue;  // undefined there: no surface, nothing to enclose
      bool inside = !r.is_empty() && static_cast<W>(r.lo) <= v && v <= static_cast<W>(r.hi);
      if (!inside) {
        ++failures;
        ADD_FAILURE() << fn.name << ": value " << static_cast<double>(v) << " at (" << q[0] << ", " << q[1] << ", " << q[2]
                      << ") t=" << t << " outside the enclosure [" << r.lo << ", " << r.hi << "] of box [" << lo[0]
                      << ", " << hi[0] << "] x [" << lo[1] << ", " << hi[1] << "] x [" << lo[2] << ", " << hi[2]
                      << "] (" << (sizeof(T) == 8 ? "double" : "float") << ")";
      }
    }
  }
}

}  // namespace csg::test
