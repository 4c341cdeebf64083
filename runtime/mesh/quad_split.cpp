#include "runtime/mesh/quad_split.hpp"

#include <cmath>
#include <cstddef>

namespace csg::mesh {
namespace {

using Vec = std::array<double, 3>;

double distance2(const Vec& p, const Vec& q) {
  double d = 0;
  for (std::size_t k = 0; k < 3; ++k) d += (p[k] - q[k]) * (p[k] - q[k]);
  return d;
}

}  // namespace

double triangle_area(const Vec& a, const Vec& b, const Vec& c) {
  const Vec u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const Vec n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

bool split_on_first_diagonal(const Vec& q0, const Vec& q1, const Vec& q2, const Vec& q3) {
  const double first = std::fmin(triangle_area(q0, q1, q2), triangle_area(q0, q2, q3));
  const double second = std::fmin(triangle_area(q1, q2, q3), triangle_area(q1, q3, q0));
  const bool shorter_first = distance2(q0, q2) <= distance2(q1, q3);
  return shorter_first ? !(first < 0.1 * second) : second < 0.1 * first;
}

}  // namespace csg::mesh
