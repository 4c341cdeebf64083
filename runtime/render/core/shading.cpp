#include "runtime/render/core/shading.hpp"

#include <algorithm>
#include <cmath>

namespace csg::render {

Vec3 light_direction(const CameraFrame& f) { return normalize(-0.35 * f.right + 0.6 * f.up - 0.7 * f.forward); }

Vec3 environment(Vec3 d) {
  const Vec3 horizon{0.92, 0.93, 0.96}, zenith{0.38, 0.52, 0.78};
  const double s = std::clamp(0.5 + 0.5 * d.y, 0.0, 1.0);
  return (1 - s) * horizon + s * zenith;
}

Vec3 reflect(Vec3 d, Vec3 n) { return d - (2 * dot(d, n)) * n; }

Vec3 blinn_phong(const Material& m, Vec3 n, Vec3 d, Vec3 light, double vis) {
  const Vec3 c{m.color[0], m.color[1], m.color[2]};
  const Vec3 h = normalize(light - d);
  const double diffuse = 0.12 + 0.88 * std::max(dot(n, light), 0.0) * vis;
  const double spec = m.specular * std::pow(std::max(dot(n, h), 0.0), m.shininess) * vis;
  return diffuse * c + Vec3{spec, spec, spec};
}

}  // namespace csg::render
