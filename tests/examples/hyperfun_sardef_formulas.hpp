#pragma once
// HyperFun's SARDF set operations (hfDUni, hfDInt, hfDSub: Fayolle's
// uni_sardef_1 and int_sardef_1, f >= 0 inside), written from their
// definitions for hyperfun_test.cpp. The quartic's root is found here by
// bisection on what it means geometrically, apart from the stdlib's
// closed form.
#include <algorithm>
#include <cmath>

namespace csg::test::hf {

// The level s^2 (in units of R) of the point (u, v), u, v >= 0, on the
// variable-radius arcs: the circle about (2s, 2s) of radius 2s - s^2 passes
// through (u, v) with u, v <= 2s, s <= 1. Inside that circle below the root.
inline double sardef_arc_level(double u, double v) {
  double lo = std::max(u, v) / 2, hi = 1;
  for (int i = 0; i < 200 && lo < hi; ++i) {
    double m = (lo + hi) / 2;
    if (std::hypot(u - 2 * m, v - 2 * m) < 2 * m - m * m) lo = m;
    else hi = m;
  }
  double s = (lo + hi) / 2;
  return s * s;
}

// uni_sardef_1(x, y, R, alpha): max where the signs differ; both inside, the
// alpha-angle root of (t^2 + 2t - 1) d^2 - 2t(x + y) d + x^2 + y^2 = 0,
// t = tan(alpha); both outside, the arcs near the corner, then circles of
// radius R in the strip |x - y| <= R.
inline double sardef_union(double x, double y, double R, double alpha) {
  const double e = 1e-7;
  if (std::fabs(x) < e && std::fabs(y) < e) return 0;
  if (std::fabs(x) < e) return y > 0 ? y : 0;
  if (std::fabs(y) < e) return x > 0 ? x : 0;
  if (x * y < 0) return std::max(x, y);
  if (x > 0) {
    double g = 1 / std::tan(alpha), g2 = std::tan(alpha), gt = x / y;
    if (gt < g && gt > g2) {
      double t = std::tan(alpha), a = t * t + 2 * t - 1, b = -2 * t * (x + y), c = x * x + y * y;
      return (-b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
    }
    return gt >= g ? x : y;
  }
  double lim2 = (x + 2 * R) * (x + 2 * R) + (y + 2 * R) * (y + 2 * R);
  if (x >= -R || y >= -R || (x >= -2 * R && y >= -2 * R && lim2 >= R * R)) {
    double xx = -x * x / (4 * R), yy = -y * y / (4 * R);
    if (x <= yy && y <= xx) return -R * sardef_arc_level(-x / R, -y / R);
    return y > xx ? y : x;
  }
  if (y <= x + R && y >= x - R) {
    double b = -2 * x - 4 * R - 2 * y, c = x * x + y * y + R * R + 2 * x * R + 2 * y * R;
    return (-b - std::sqrt(b * b - 8 * c)) / 4;
  }
  return y < x - R ? x : y;
}

// int_sardef_1(x, y, R, alpha), its own branches: min where the signs
// differ; both inside, the arcs near the corner, then circles of radius R;
// both outside, the alpha-angle root of (1 - t^2 - 2t) d^2 + 2t(x + y) d -
// x^2 - y^2 = 0. hfDSub(f1, f2) is int_sardef_1(f1, -f2).
inline double sardef_intersection(double x, double y, double R, double alpha) {
  const double e = 1e-7;
  if (std::fabs(x) < e && std::fabs(y) < e) return 0;
  if (std::fabs(y) < e) return x > 0 ? 0 : x;
  if (std::fabs(x) < e) return y > 0 ? 0 : y;
  if (x * y < 0) return std::min(x, y);
  if (x > 0) {
    double lim = (x - 2 * R) * (x - 2 * R) + (y - 2 * R) * (y - 2 * R);
    if (x <= R || y <= R || (x <= 2 * R && y <= 2 * R && lim >= R * R)) {
      double xx = x * x / (4 * R), yy = y * y / (4 * R);
      if (xx <= y && yy <= x) return R * sardef_arc_level(x / R, y / R);
      return xx > y ? y : x;
    }
    if (y <= x + R && y >= x - R) {
      double b = -2 * x + 4 * R - 2 * y, c = x * x + y * y + R * R - 2 * x * R - 2 * y * R;
      return (-b + std::sqrt(b * b - 8 * c)) / 4;
    }
    return y < x - R ? y : x;
  }
  double g = 1 / std::tan(alpha), g2 = std::tan(alpha), gt = x / y;
  if (gt < g && gt > g2) {
    double t = std::tan(alpha), a = 1 - t * t - 2 * t, b = 2 * t * (x + y), c = -x * x - y * y;
    return (-b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
  }
  return gt >= g ? x : y;
}

}  // namespace csg::test::hf
