#pragma once
// The camera convention every renderer shares (docs/rendering.md):
// pixel column i, row j counted from the top, looks through the image-plane
// point ((2(i+0.5)/W - 1) tan(fov/2) W/H, (1 - 2(j+0.5)/H) tan(fov/2)) at
// distance 1 along the view direction. An orthographic camera (ortho_width
// > 0) casts parallel rays along the view direction instead, from the point
// ((2(i+0.5)/W - 1) w/2, (1 - 2(j+0.5)/H) (w/2) H/W) of the image plane
// through the eye, w the view's width in scene units.
#include <optional>
#include <string>

namespace csg::render {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};
Vec3 operator+(Vec3 a, Vec3 b);
Vec3 operator-(Vec3 a, Vec3 b);
Vec3 operator*(double s, Vec3 a);
double dot(Vec3 a, Vec3 b);
Vec3 cross(Vec3 a, Vec3 b);
Vec3 normalize(Vec3 a);

struct Camera {
  Vec3 eye{0, 0, 5};
  Vec3 at{0, 0, 0};
  Vec3 up{0, 1, 0};
  double fov_deg = 40;
  double ortho_width = 0;  // > 0: orthographic, the view's width in scene units (fov unused)
};

// An orthonormal frame: forward points from eye to at, right = forward x up,
// up' = right x forward.
struct CameraFrame {
  Vec3 eye, right, up, forward;
  double tan_half_fov = 0;
  double ortho_half_width = 0;  // > 0: orthographic (Camera::ortho_width / 2)
};
CameraFrame camera_frame(const Camera& c);

struct Ray {
  Vec3 origin, dir;  // dir has unit length
};
Ray primary_ray(const CameraFrame& f, int width, int height, int i, int j);

// Frames the box [lo, hi]: looks at its centre from the direction
// (0.9, 0.7, 1.6) (above, right, in front), far enough that the bounding sphere
// fills the smaller field of view.
Camera default_camera(const double lo[3], const double hi[3], int width, int height);

// "eye=X,Y,Z,at=X,Y,Z,up=X,Y,Z,fov=DEG" or "...,ortho=WIDTH"; every key
// optional, starting from `base` (fov makes it perspective, ortho
// orthographic). nullopt with a message in `error` on malformed text, a
// degenerate frame (eye == at, up parallel to the view), a fov outside
// (0, 180), an ortho width that is not finite and > 0, or both fov and ortho.
std::optional<Camera> parse_camera(const std::string& text, const Camera& base, std::string& error);

// The text parse_camera reads back to the same camera (every number in
// shortest round-trip form): "eye=X,Y,Z,at=X,Y,Z,up=X,Y,Z,fov=DEG" or with
// "ortho=WIDTH" in place of fov (the viewer's copy-camera).
std::string format_camera(const Camera& c);

}  // namespace csg::render
