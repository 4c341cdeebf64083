#include "runtime/mesh/qef.hpp"

#include <cmath>

namespace csg::mesh {
namespace {

using Mat3 = std::array<std::array<double, 3>, 3>;

// Cyclic Jacobi on a symmetric 3x3: a = v diag(w) v^T.
void eigen_symmetric(Mat3 a, std::array<double, 3>& w, Mat3& v) {
  v = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  for (int sweep = 0; sweep < 32; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    if (off < 1e-30) break;
    for (std::size_t p = 0; p < 2; ++p)
      for (std::size_t q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const double t = std::copysign(1.0, theta) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (std::size_t k = 0; k < 3; ++k) {  // a <- a J
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (std::size_t k = 0; k < 3; ++k) {  // a <- J^T a
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (std::size_t k = 0; k < 3; ++k) {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  for (std::size_t i = 0; i < 3; ++i) w[i] = a[i][i];
}

}  // namespace

std::array<double, 3> solve_qef(const std::vector<Plane>& planes, double rel_cutoff) {
  std::array<double, 3> mass{0, 0, 0};
  for (const Plane& p : planes)
    for (std::size_t i = 0; i < 3; ++i) mass[i] += p.point[i];
  for (std::size_t i = 0; i < 3; ++i) mass[i] /= static_cast<double>(planes.size());
  // Normal equations about the mass point: (sum n n^T) d = sum n (n.(p - mass)).
  Mat3 ata{};
  std::array<double, 3> atb{0, 0, 0};
  for (const Plane& p : planes) {
    const auto& n = p.normal;
    const double b = n[0] * (p.point[0] - mass[0]) + n[1] * (p.point[1] - mass[1]) + n[2] * (p.point[2] - mass[2]);
    for (std::size_t i = 0; i < 3; ++i) {
      atb[i] += n[i] * b;
      for (std::size_t j = 0; j < 3; ++j) ata[i][j] += n[i] * n[j];
    }
  }
  std::array<double, 3> w{};
  Mat3 v{};
  eigen_symmetric(ata, w, v);
  const double wmax = std::fmax(std::fabs(w[0]), std::fmax(std::fabs(w[1]), std::fabs(w[2])));
  std::array<double, 3> x = mass;
  if (!(wmax > 0)) return x;
  for (std::size_t k = 0; k < 3; ++k) {
    if (std::fabs(w[k]) < rel_cutoff * wmax) continue;
    const double proj = v[0][k] * atb[0] + v[1][k] * atb[1] + v[2][k] * atb[2];
    for (std::size_t i = 0; i < 3; ++i) x[i] += v[i][k] * proj / w[k];
  }
  return x;
}

}  // namespace csg::mesh
