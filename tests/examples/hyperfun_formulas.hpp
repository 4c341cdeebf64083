#pragma once
// HyperFun's library functions (f >= 0 inside), in double, written from the
// definitions HyperFun's sources give, for hyperfun_test.cpp. Array arguments
// of HyperFun become fixed-size ones here.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <initializer_list>

namespace csg::test::hf {

using V3 = std::array<double, 3>;
using Formula = std::function<double(double, double, double, double)>;

inline double sq(double v) { return v * v; }

// hfSphere: R^2 - |x - c|^2.
inline double sphere(V3 x, V3 c, double R) { return R * R - sq(x[0] - c[0]) - sq(x[1] - c[1]) - sq(x[2] - c[2]); }

// hfEllipsoid: 1 - ((x-x0)/a)^2 - ((y-y0)/b)^2 - ((z-z0)/c)^2.
inline double ellipsoid(V3 x, V3 c, double a, double b, double cc) {
  return 1 - sq((x[0] - c[0]) / a) - sq((x[1] - c[1]) / b) - sq((x[2] - c[2]) / cc);
}

// The two coordinates other than axis, in x, y, z order.
inline std::size_t other(std::size_t axis, std::size_t k) { return axis == 0 ? 1 + k : axis == 1 ? 2 * k : k; }

// hfCylinderX/Y/Z: R^2 minus the squared offsets off the axis.
inline double cylinder(V3 x, V3 c, double R, std::size_t axis) {
  std::size_t u = other(axis, 0), v = other(axis, 1);
  return R * R - sq(x[u] - c[u]) - sq(x[v] - c[v]);
}

// hfEllCylX/Y/Z: 1 - (u/a)^2 - (v/b)^2.
inline double ell_cylinder(V3 x, V3 c, double a, double b, std::size_t axis) {
  std::size_t u = other(axis, 0), v = other(axis, 1);
  return 1 - sq((x[u] - c[u]) / a) - sq((x[v] - c[v]) / b);
}

// hfEllConeX/Y/Z (hfConeX/Y/Z: a = b = R): w^2 - (u/a)^2 - (v/b)^2.
inline double ell_cone(V3 x, V3 c, double a, double b, std::size_t axis) {
  std::size_t u = other(axis, 0), v = other(axis, 1);
  return sq(x[axis] - c[axis]) - sq((x[u] - c[u]) / a) - sq((x[v] - c[v]) / b);
}

// hfTorusX/Y/Z: r0^2 - |x - c|^2 - R^2 + 2 R sqrt(u^2 + v^2).
inline double torus(V3 x, V3 c, double R, double r0, std::size_t axis) {
  std::size_t u = other(axis, 0), v = other(axis, 1);
  double uu = sq(x[u] - c[u]), vv = sq(x[v] - c[v]), ww = sq(x[axis] - c[axis]);
  return r0 * r0 - uu - vv - ww - R * R + 2 * R * std::sqrt(uu + vv);
}

// HyperFun's `&` and `|` with its global ALPHA in [0, 1] (default 0), as its
// interpreter computes them; `\\` is r_and(f1, -f2).
inline double r_and(double f1, double f2, double alpha = 0) {
  return (f1 + f2 - std::sqrt(std::abs(f1 * f1 + f2 * f2 - 2 * alpha * f1 * f2))) / (1 + alpha);
}
inline double r_or(double f1, double f2, double alpha = 0) {
  return (f1 + f2 + std::sqrt(std::abs(f1 * f1 + f2 * f2 - 2 * alpha * f1 * f2))) / (1 + alpha);
}

// hfDBlendUni / hfDBlendInt: the circular fillet of radius r in the strip
// |f1 - f2| <= r, the root of 2d^2 + bd + c = 0; max / min outside it.
inline double dblend_uni(double f1, double f2, double r) {
  if (f2 <= f1 + r && f2 >= f1 - r) {
    double b = -2 * f1 - 4 * r - 2 * f2, c = f1 * f1 + f2 * f2 + r * r + 2 * f1 * r + 2 * f2 * r;
    double ds = b * b - 8 * c;
    return ds >= 0 ? (-b - std::sqrt(ds)) / 4 : 0;
  }
  return f2 < f1 - r ? f1 : f2;
}
inline double dblend_int(double f1, double f2, double r) {
  if (f2 <= f1 + r && f2 >= f1 - r) {
    double b = -2 * f1 + 4 * r - 2 * f2, c = f1 * f1 + f2 * f2 + r * r - 2 * f1 * r - 2 * f2 * r;
    double ds = b * b - 8 * c;
    return ds >= 0 ? (-b + std::sqrt(ds)) / 4 : 0;
  }
  return f2 < f1 - r ? f2 : f1;
}

// hfBlock: the R-intersection of (x - v)(v + d - x) along each axis.
inline double block(V3 x, V3 vtx, double dx, double dy, double dz) {
  double xt = (x[0] - vtx[0]) * (vtx[0] + dx - x[0]);
  double yt = (x[1] - vtx[1]) * (vtx[1] + dy - x[1]);
  double zt = (x[2] - vtx[2]) * (vtx[2] + dz - x[2]);
  return r_and(r_and(xt, yt), zt);
}

// hfSuperell: 1 - (|x'/a|^(2/s2) + |y'/b|^(2/s2))^(s2/s1) - |z'/c|^(2/s1).
inline double superell(V3 x, V3 c, double a, double b, double cc, double s1, double s2) {
  double xp = std::pow(std::abs((x[0] - c[0]) / a), 2 / s2);
  double yp = std::pow(std::abs((x[1] - c[1]) / b), 2 / s2);
  double zp = std::pow(std::abs((x[2] - c[2]) / cc), 2 / s1);
  return 1 - std::pow(xp + yp, s2 / s1) - zp;
}

inline double dist2(V3 x, V3 c) { return sq(x[0] - c[0]) + sq(x[1] - c[1]) + sq(x[2] - c[2]); }

// One centre of a soft object with its coefficients.
struct Blob {
  V3 c;
  double a, b;  // hfBlobby: a, b; hfMetaball: b, d (in a, b); hfSoft: d (in a)
};

// hfBlobby: sum b exp(-a r^2) - T.
inline double blobby(V3 x, std::initializer_list<Blob> bs, double T) {
  double f = 0;
  for (const Blob& k : bs) f += k.b * std::exp(-k.a * dist2(x, k.c));
  return f - T;
}

// hfMetaball: sum of b(1 - 3r^2/d^2) for r <= d/3, 1.5b(1 - r/d)^2 for r < d,
// 0 beyond (terms with d <= 0 skipped), minus T. Blob{c, b, d}.
inline double metaball(V3 x, std::initializer_list<Blob> bs, double T) {
  double f = 0;
  for (const Blob& k : bs) {
    double b = k.a, d = k.b;
    if (d <= 0) continue;
    double r = std::sqrt(dist2(x, k.c)), rd = r / d;
    if (r <= d / 3)
      f += b * (1 - 3 * rd * rd);
    else if (r < d)
      f += 1.5 * b * sq(1 - rd);
  }
  return f - T;
}

// hfSoft: sum of 1 - 22r^2/9d^2 + 17r^4/9d^4 - 4r^6/9d^6 for r <= d, minus T.
// Blob{c, d}.
inline double soft(V3 x, std::initializer_list<Blob> bs, double T) {
  double f = 0;
  for (const Blob& k : bs) {
    double d = k.a, r2 = dist2(x, k.c), d2 = d * d;
    if (std::sqrt(r2) <= d)
      f += 1 - 22 * r2 / (9 * d2) + 17 * r2 * r2 / (9 * d2 * d2) - 4 * r2 * r2 * r2 / (9 * d2 * d2 * d2);
  }
  return f - T;
}

// hfConvPoint, one point: 1 / (1 + S^2 r^2)^2 - T.
inline double conv_point(V3 x, V3 c, double S, double T) { return 1 / sq(1 + S * S * dist2(x, c)) - T; }

// hfConvLine's term for one segment, as its source computes it (p, q from
// |d|^2 - xx^2 and |d|^2 + l^2 - 2 l xx).
inline double conv_line_term(V3 x, V3 b, V3 e, double S) {
  double l = std::sqrt(dist2(e, b));
  double ax = (e[0] - b[0]) / l, ay = (e[1] - b[1]) / l, az = (e[2] - b[2]) / l;
  double dx = x[0] - b[0], dy = x[1] - b[1], dz = x[2] - b[2];
  double xx = dx * ax + dy * ay + dz * az;
  double d2 = dx * dx + dy * dy + dz * dz;
  double p = std::sqrt(1 + S * S * (d2 - xx * xx));
  double q = std::sqrt(1 + S * S * (d2 + l * l - 2 * l * xx));
  return xx / (2 * p * p * (p * p + S * S * xx * xx)) + (l - xx) / (2 * p * p * q * q) +
         (std::atan(S * xx / p) + std::atan(S * (l - xx) / p)) / (2 * S * p * p * p);
}

// hfConvTriangle's term for one triangle, following its source's steps:
// rename so that a1 a2 is the longest edge, b the foot of the altitude from
// a3, then the closed form in u, v, h, a1, a2.
inline double conv_triangle_term(V3 x, V3 a1, V3 a2, V3 a3, double S) {
  auto len = [](V3 p, V3 q) { return std::sqrt(dist2(p, q)); };
  double l0 = len(a2, a1), l1 = len(a3, a2), l2 = len(a1, a3);
  if (l1 >= l2 && l1 > l0) {
    V3 t = a1;
    a1 = a2;
    a2 = a3;
    a3 = t;
  } else if (l2 >= l1 && l2 > l0) {
    V3 t = a1;
    a1 = a3;
    a3 = a2;
    a2 = t;
  }
  l0 = len(a2, a1);
  V3 a21, a13, b, d, uu, vv;
  for (std::size_t k = 0; k < 3; ++k) {
    a21[k] = a2[k] - a1[k];
    a13[k] = a1[k] - a3[k];
  }
  double t = -(a21[0] * a13[0] + a21[1] * a13[1] + a21[2] * a13[2]) / sq(l0);
  for (std::size_t k = 0; k < 3; ++k) {
    b[k] = a1[k] + t * a21[k];
    d[k] = x[k] - b[k];
  }
  double ul = len(a2, b), vl = len(a3, b);
  for (std::size_t k = 0; k < 3; ++k) {
    uu[k] = (a2[k] - b[k]) / ul;
    vv[k] = (a3[k] - b[k]) / vl;
  }
  double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  double u = d[0] * uu[0] + d[1] * uu[1] + d[2] * uu[2];
  double v = d[0] * vv[0] + d[1] * vv[1] + d[2] * vv[2];
  double h = len(a3, b), e1 = len(a1, b), e2 = len(a2, b);
  double g = v - h, m = e2 * g + u * h, k = u * h - e1 * g;
  double C2 = 1.0 / sq(S) + d2 - sq(u), C = std::sqrt(C2);
  double q = C2 - sq(v), w = C2 - 2.0 * v * h + sq(h);
  double A = std::sqrt(sq(e1) * w + sq(h) * (q + sq(u)) - 2.0 * e1 * h * u * g);
  double B = std::sqrt(sq(e2) * w + sq(h) * (q + sq(u)) + 2.0 * e2 * h * u * g);
  double n1 = e1 + u, n2 = e2 - u, n3 = e1 * n1 + v * h, n4 = -e1 * u - g * h, n5 = -e2 * n2 - v * h,
         n6 = -e2 * u + g * h;
  double arc1 = k * (std::atan(n3 / A) + std::atan(n4 / A)) / A;
  double arc2 = m * (std::atan(n5 / B) + std::atan(n6 / B)) / B;
  double arc3 = v * (std::atan(n1 / C) + std::atan(n2 / C)) / C;
  return (arc1 + arc2 + arc3) / (2.0 * q * S);
}

// hfNoiseG: the Gardner series product Serx Sery Serz.
inline double noise_g(V3 x, double amp, double freq, double phase) {
  double sx = std::sin(freq * x[0]), sy = std::sin(freq * x[1]), sz = std::sin(freq * x[2]);
  double a1d = amp / 1.17;
  double serx = amp * sx + a1d * std::sin(freq * x[0] / 1.35 + phase * sz);
  double sery = amp * sy + a1d * std::sin(freq * x[1] / 1.35 + phase * sx);
  double serz = amp * sz + a1d * std::sin(freq * x[2] / 1.35 + phase * sy);
  return serx * sery * serz;
}

// Space maps: HyperFun changes the point in place (inverse mapping) before
// the object is evaluated there.

// hfTwistX/Y/Z: t = (w - w1)/(w2 - w1), theta = (1 - t) theta1 + t theta2;
// (u, v) -> (u cos + v sin, -u sin + v cos) for the pairs (y, z), (z, x), (x, y).
inline V3 twist(V3 x, std::size_t axis, double w1, double w2, double theta1, double theta2) {
  double t = (x[axis] - w1) / (w2 - w1), th = (1 - t) * theta1 + t * theta2;
  std::size_t u = (axis + 1) % 3, v = (axis + 2) % 3;
  double ct = std::cos(th), st = std::sin(th);
  double ur = x[u] * ct + x[v] * st, vr = -x[u] * st + x[v] * ct;
  x[u] = ur;
  x[v] = vr;
  return x;
}

// hfTaperX/Y/Z: scale s1 below w1, s2 above w2, linear between; |scale| <
// EPS = 1e-6 taken as 1; the two other coordinates divided by it.
inline V3 taper(V3 x, std::size_t axis, double w1, double w2, double s1, double s2) {
  double scale;
  if (x[axis] < w1)
    scale = s1;
  else if (x[axis] > w2)
    scale = s2;
  else {
    double t = (x[axis] - w1) / (w2 - w1);
    scale = (1 - t) * s1 + t * s2;
  }
  if (std::abs(scale) < 1e-6) scale = 1;
  for (std::size_t k = 0; k < 3; ++k)
    if (k != axis) x[k] /= scale;
  return x;
}

// hfStretch3D: x' = x0 + (x - x0) / s per axis.
inline V3 stretch(V3 x, V3 x0, V3 s) {
  for (std::size_t k = 0; k < 3; ++k) x[k] = x0[k] + (x[k] - x0[k]) / s[k];
  return x;
}

// hfSpaceMapExp / hfSpaceMapCubic with one source/target pair.
inline V3 space_map(V3 x, V3 from, V3 to, V3 b, bool cubic) {
  V3 dt;
  double sum = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    dt[k] = to[k] - from[k];
    sum += sq((x[k] - to[k]) / (b[k] * (1.0 + std::sqrt(dt[k] * dt[k]))));
  }
  double w;
  if (!cubic) {
    w = std::exp(-sum);
  } else {
    double r = std::sqrt(sum);
    if (r > 1) return x;
    w = (1 - r) * (1 - r) * (1 - r) / (1 + r);
  }
  for (std::size_t k = 0; k < 3; ++k) x[k] -= w * dt[k];
  return x;
}

// hfFMapBlob with one centre: F - F0 / (1 + r^2/sigma^2) (skipped for
// sigma <= EPS), F0 the object's value at the centre.
inline double fmap_blob(V3 x, double F, V3 c, double F0, double sigma) {
  if (sigma <= 1e-6) return F;
  return F - F0 / (1 + dist2(x, c) / (sigma * sigma));
}

// hfConvLineR over the segments (b[i], e[i]): S = 1/R for R < 1 (else 1),
// the running sum clamped at 1 as its loop does, minus T of the last segment:
// l/(2 pT^2 qT2) + atan(S l/pT)/(2 S pT^3), pT^2 = 1 + S^2 R^2, qT2 = pT^2 + S^2 l^2.
inline double conv_line_r(V3 x, std::initializer_list<std::array<V3, 2>> segs, double R) {
  double S = R < 1 ? 1 / R : 1, f = 0, T = 0;
  for (const auto& be : segs) {
    double l = std::sqrt(dist2(be[1], be[0]));
    double pT = std::sqrt(1 + S * S * R * R), qT2 = 1 + S * S * (R * R + l * l);
    T = l / (2 * pT * pT * qT2) + std::atan(S * l / pT) / (2 * S * pT * pT * pT);
    if (f < 1) f = std::min(f + conv_line_term(x, be[0], be[1], S), 1.0);
  }
  return f - T;
}

// hfSawtooth(t, n, a, f): 2/(a pi) (0.5 - sum_{i=1}^{n-1} sin(2 pi i f t)/i),
// n cast to int; 0 for n <= 1.
inline double sawtooth(double t, double n, double a, double f) {
  int k = static_cast<int>(n);
  if (k <= 1) return 0;
  const double pi = 3.14159265358979323846;
  double res = 0.5;
  for (int i = 1; i < k; ++i) res -= std::sin(2 * pi * i * f * t) / i;
  return res * 2 / (a * pi);
}

// hfConvArc's closed form for the arc 0..th of radius r in the xy plane at
// the local point (x, y, z), as its source writes it (dividing by x and p2).
inline double conv_arc_piece(double x, double y, double z, double r, double th, double S) {
  double a = 2 * r * S * S, d2 = x * x + y * y + z * z, b = 1 + r * r * S * S + S * S * d2;
  double p2 = -sq(sq(r * S)) + 2 * r * r * S * S * (S * S * (d2 - 2 * z * z) - 1) - sq(1 + S * S * d2);
  double p1 = std::sqrt(std::fabs(p2)), p3 = p1 * p2;
  double f1 = (b * y) / (x * p2 * (a * x - b)) +
              (a * (x * x + y * y) * std::sin(th) - b * y) / (x * p2 * (a * (x * std::cos(th) + y * std::sin(th)) - b));
  double f2 = p2 < 0 ? 2 * b * (std::atan(-a * y / p1) + std::atan((a * y - (a * x + b) * std::tan(th / 2)) / p1)) / p3
                     : 2 * b * (std::atanh(a * y / p1) + std::atanh(((a * x + b) * std::tan(th / 2) - a * y) / p1)) / p3;
  return f1 + f2;
}

// One arc of hfConvArc(x, center, radius, theta, axis, angle, S, T): the
// point turned by -angle about the axis (its source's matrix), theta capped
// at 360 degrees, the part beyond 180 at the point turned by -180 about z.
// With the real pi and without the source's EPS offsets (csgc's choice,
// docs/stdlib.md); degrees as in HyperFun.
inline double conv_arc_term(V3 p, V3 c, double r, double theta, V3 axis, double angle, double S) {
  const double rd = 3.14159265358979323846 / 180;
  double len = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  double i = axis[0] / len, j = axis[1] / len, k = axis[2] / len;
  double co = std::cos(-angle * rd), s = std::sin(-angle * rd), oc = 1 - co;
  double dx = p[0] - c[0], dy = p[1] - c[1], dz = p[2] - c[2];
  double x = (co + i * i * oc) * dx + (-k * s + i * j * oc) * dy + (j * s + k * i * oc) * dz;
  double y = (k * s + i * j * oc) * dx + (co + j * j * oc) * dy + (-i * s + j * k * oc) * dz;
  double z = (-j * s + k * i * oc) * dx + (i * s + j * k * oc) * dy + (co + k * k * oc) * dz;
  theta = std::min(theta, 360.0);
  double f = 0;
  if (theta > 180) {
    f += conv_arc_piece(-x, -y, z, r, (theta - 180) * rd, S);
    theta = 180;
  }
  return f + conv_arc_piece(x, y, z, r, theta * rd, S);
}

}  // namespace csg::test::hf
