#include "runtime/render/core/camera.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace csg::render {

Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Vec3 normalize(Vec3 a) {
  double l = std::sqrt(dot(a, a));
  return l > 0 ? (1 / l) * a : a;
}

namespace {
constexpr double kPi = 3.14159265358979323846;
}

CameraFrame camera_frame(const Camera& c) {
  CameraFrame f;
  f.eye = c.eye;
  f.forward = normalize(c.at - c.eye);
  f.right = normalize(cross(f.forward, c.up));
  f.up = cross(f.right, f.forward);
  f.tan_half_fov = std::tan(c.fov_deg * kPi / 360.0);
  f.ortho_half_width = c.ortho_width > 0 ? 0.5 * c.ortho_width : 0;
  return f;
}

Ray primary_ray(const CameraFrame& f, int width, int height, int i, int j) {
  double aspect = static_cast<double>(width) / height;
  if (f.ortho_half_width > 0) {
    double ox = (2 * (i + 0.5) / width - 1) * f.ortho_half_width;
    double oy = (1 - 2 * (j + 0.5) / height) * f.ortho_half_width / aspect;
    return {f.eye + ox * f.right + oy * f.up, f.forward};
  }
  double px = (2 * (i + 0.5) / width - 1) * f.tan_half_fov * aspect;
  double py = (1 - 2 * (j + 0.5) / height) * f.tan_half_fov;
  return {f.eye, normalize(f.forward + px * f.right + py * f.up)};
}

Camera default_camera(const double lo[3], const double hi[3], int width, int height) {
  Vec3 centre{0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
  Vec3 half{0.5 * (hi[0] - lo[0]), 0.5 * (hi[1] - lo[1]), 0.5 * (hi[2] - lo[2])};
  double radius = std::sqrt(dot(half, half));
  Camera c;
  c.fov_deg = 40;
  double half_fov = c.fov_deg * kPi / 360.0;
  if (width < height) half_fov = std::atan(std::tan(half_fov) * width / height);
  double distance = radius / std::sin(half_fov);
  c.at = centre;
  c.eye = centre + distance * normalize(Vec3{0.9, 0.7, 1.6});
  c.up = {0, 1, 0};
  return c;
}

namespace {

bool parse_vec(const std::string& text, Vec3& out) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    char* end = nullptr;
    double d = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !std::isfinite(d)) return false;
    v.push_back(d);
  }
  if (v.size() != 3) return false;
  out = {v[0], v[1], v[2]};
  return true;
}

}  // namespace

std::optional<Camera> parse_camera(const std::string& text, const Camera& base, std::string& error) {
  Camera c = base;
  // Split at the commas that precede a key ("eye=", "at=", "up=", "fov=").
  std::vector<std::pair<std::string, std::string>> items;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t eq = text.find('=', pos);
    if (eq == std::string::npos) {
      error = "--camera: expected KEY=VALUE at '" + text.substr(pos) + "'";
      return std::nullopt;
    }
    std::string key = text.substr(pos, eq - pos);
    std::size_t next = text.size();
    for (const char* k : {",eye=", ",at=", ",up=", ",fov=", ",ortho="}) {
      std::size_t f = text.find(k, eq);
      if (f != std::string::npos && f < next) next = f;
    }
    items.emplace_back(key, text.substr(eq + 1, next - eq - 1));
    pos = next == text.size() ? next : next + 1;
  }
  bool fov_given = false, ortho_given = false;
  for (const auto& [key, value] : items) {
    bool ok = true;
    if (key == "eye") ok = parse_vec(value, c.eye);
    else if (key == "at") ok = parse_vec(value, c.at);
    else if (key == "up") ok = parse_vec(value, c.up);
    else if (key == "fov") {
      char* end = nullptr;
      c.fov_deg = std::strtod(value.c_str(), &end);
      ok = !value.empty() && *end == '\0' && c.fov_deg > 0 && c.fov_deg < 180;
      c.ortho_width = 0;
      fov_given = true;
    } else if (key == "ortho") {
      char* end = nullptr;
      c.ortho_width = std::strtod(value.c_str(), &end);
      ok = !value.empty() && *end == '\0' && std::isfinite(c.ortho_width) && c.ortho_width > 0;
      ortho_given = true;
    } else {
      error = "--camera: unknown key '" + key + "' (keys: eye, at, up, fov, ortho)";
      return std::nullopt;
    }
    if (!ok) {
      error = "--camera: bad value for " + key + ": '" + value + "'" +
              (key == "fov"     ? " (degrees, 0 < fov < 180)"
               : key == "ortho" ? " (the view's width in scene units, > 0)"
                                : " (want X,Y,Z)");
      return std::nullopt;
    }
  }
  if (fov_given && ortho_given) {
    error = "--camera: fov (perspective) and ortho (orthographic) exclude each other";
    return std::nullopt;
  }
  Vec3 view = c.at - c.eye;
  if (dot(view, view) == 0) {
    error = "--camera: eye and at are the same point";
    return std::nullopt;
  }
  Vec3 side = cross(normalize(view), c.up);
  if (dot(side, side) < 1e-12) {
    error = "--camera: up is parallel to the view direction";
    return std::nullopt;
  }
  return c;
}

std::string format_camera(const Camera& c) {
  const auto num = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    // The shortest of %.15g..%.17g that reads back exactly.
    for (int digits = 15; digits < 17; ++digits) {
      char shorter[32];
      std::snprintf(shorter, sizeof shorter, "%.*g", digits, v);
      if (std::strtod(shorter, nullptr) == v) return std::string(shorter);
    }
    return std::string(buf);
  };
  const auto vec = [&](Vec3 v) { return num(v.x) + "," + num(v.y) + "," + num(v.z); };
  std::string s = "eye=" + vec(c.eye) + ",at=" + vec(c.at) + ",up=" + vec(c.up);
  s += c.ortho_width > 0 ? ",ortho=" + num(c.ortho_width) : ",fov=" + num(c.fov_deg);
  return s;
}

}  // namespace csg::render
