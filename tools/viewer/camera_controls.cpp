#include "tools/viewer/camera_controls.hpp"

#include <cmath>
#include <numbers>

namespace csg::viewer {
namespace {

using render::Vec3;

// Rodrigues: v turned by `deg` about the unit axis k.
Vec3 rotate(Vec3 v, Vec3 k, double deg) {
  const double a = deg * std::numbers::pi / 180, c = std::cos(a), s = std::sin(a);
  return c * v + s * render::cross(k, v) + ((1 - c) * render::dot(k, v)) * k;
}

double length(Vec3 v) { return std::sqrt(render::dot(v, v)); }

}  // namespace

void orbit(render::Camera& c, double dx_deg, double dy_deg) {
  const Vec3 up = render::normalize(c.up);
  Vec3 off = rotate(c.eye - c.at, up, dx_deg);
  const Vec3 right = render::normalize(render::cross(-1.0 * off, up));
  const Vec3 pitched = rotate(off, right, -dy_deg);
  // Keep the view direction at least a degree away from up, so the frame stays defined.
  const double cos_to_up = render::dot(pitched, up) / length(pitched);
  if (std::fabs(cos_to_up) < std::cos(std::numbers::pi / 180)) off = pitched;
  c.eye = c.at + off;
}

void pan(render::Camera& c, double dx_px, double dy_px, int width, int height) {
  const render::CameraFrame f = render::camera_frame(c);
  const double per_px = f.ortho_half_width > 0 ? 2 * f.ortho_half_width / (width > 0 ? width : 1)
                                              : 2 * length(c.eye - c.at) * f.tan_half_fov / (height > 0 ? height : 1);
  const Vec3 move = (-dx_px * per_px) * f.right + (dy_px * per_px) * f.up;
  c.eye = c.eye + move;
  c.at = c.at + move;
}

void zoom(render::Camera& c, double factor) {
  c.eye = c.at + factor * (c.eye - c.at);
  if (c.ortho_width > 0) c.ortho_width *= factor;
}

}  // namespace csg::viewer
