#include "tests/conformance/analytic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace csg::conformance {

// Tolerances (the reference's analytic test, tests/render, plus precision):
// - crossing rays hit (sound enclosures), except within pos_slop of the
//   silhouette, where the backend's own ray may pass outside;
// - a miss may hit only inside the eps band: min f <= eps spread + A eps^2
//   (+ pos_slop |grad|);
// - depth within eps (1/2 + 1.1 spread / |f'|): the first leaf holding 0
//   precedes the root by at most eps spread / |f'| (convexity) and ends
//   after it by at most eps / 2; plus rounding: 16 u (float) of the
//   coordinates scaled the same way, and the float depth channel (2^-24 t).
namespace {
// The outward normal of the bounds face nearest to p (a point on the box).
render::Vec3 face_normal(render::Vec3 p, const driver::SceneJob& job) {
  const double c[3] = {p.x, p.y, p.z};
  double best = HUGE_VAL, n[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k)
    for (double side : {-1.0, 1.0}) {
      const double d = std::fabs(c[k] - (side < 0 ? job.scene->bounds_lo[k] : job.scene->bounds_hi[k]));
      if (d < best) best = d, n[0] = n[1] = n[2] = 0, n[k] = side;
    }
  return {n[0], n[1], n[2]};
}
}  // namespace

AnalyticReport check_quadric(const Backend& b, const Rendered& r, const driver::SceneJob& job, const Quadric& q,
                             double pos_slop, double normal_cos) {
  AnalyticReport rep;
  const image::Image& img = r.img;
  const render::CameraFrame frame = render::camera_frame(job.camera);
  const double u = b.single_precision ? 16 * b.unit_roundoff : 0x1p-24;
  int reported = 0;
  auto fail = [&](const std::string& m) {
    if (reported++ < 6) ADD_FAILURE() << b.name << ": " << m;
  };
  for (int j = 0; j < job.height; ++j)
    for (int i = 0; i < job.width; ++i) {
      const render::Ray ray = render::primary_ray(frame, job.width, job.height, i, j);
      const std::size_t p = img.index(i, j);
      const bool hit = img.hit(i, j);
      const auto span = render::clip_to_box(ray, job.scene->bounds_lo, job.scene->bounds_hi, 0);
      const std::optional<double> found = span ? q.first_root(ray, span->t0, span->t1) : std::nullopt;
      const double root = found.value_or(0);
      double where = 0;
      const double fmin = span ? q.min_on(ray, span->t0, span->t1, where) : 1e300;
      const render::Vec3 gw = q.gradient(ray.origin + where * ray.dir);
      const double slop_f = pos_slop * std::sqrt(render::dot(gw, gw)) * 1.5;
      const std::string at = "pixel " + std::to_string(i) + "," + std::to_string(j);
      // The cut face (docs/rendering.md, step 1): a ray entering the box
      // from outside where the solid is hits the face at the entry.
      if (!job.open_bounds && span && span->t0 > 0) {
        const double f0 = q.f(ray, span->t0);
        const double band0 = (b.single_precision ? 1e-5 : 1e-12) + slop_f;
        if (f0 < -band0) {
          ++rep.hits;
          if (!hit) {
            ++rep.mask_errors, fail(at + " misses its cut face at t = " + std::to_string(span->t0));
            continue;
          }
          const double t = double{img.depth[p]}, tol = 4 * u * std::max(1.0, span->t0) + 2 * pos_slop;
          rep.worst_depth_ratio = std::max(rep.worst_depth_ratio, std::fabs(t - span->t0) / tol);
          if (std::fabs(t - span->t0) > tol)
            ++rep.depth_errors, fail(at + " cut face depth " + std::to_string(t) + " vs " + std::to_string(span->t0));
          const render::Vec3 face = face_normal(ray.origin + span->t0 * ray.dir, job);
          const double c = face.x * double{img.normal[3 * p]} + face.y * double{img.normal[3 * p + 1]} +
                           face.z * double{img.normal[3 * p + 2]};
          if (!(c >= normal_cos)) ++rep.normal_errors, fail(at + " cut face normal off: cos " + std::to_string(c));
          continue;
        }
        if (f0 < 0) {  // within rounding of the rim: a cut face or the surface just past it
          ++rep.exempt;
          continue;
        }
      }
      if (!found) {
        if (!hit) continue;
        const double band = 1.01 * (job.eps * q.spread(ray, where) + q.curvature(ray) * job.eps * job.eps) + slop_f;
        if (fmin <= band) ++rep.exempt;
        else ++rep.mask_errors, fail(at + " hits but the ray misses (min f " + std::to_string(fmin) + ")");
        continue;
      }
      if (!hit) {
        if (fmin >= -slop_f) ++rep.exempt;
        else ++rep.mask_errors, fail(at + " misses; the surface is at t = " + std::to_string(root));
        continue;
      }
      ++rep.hits;
      const double t = img.depth[p];
      const double ratio = q.spread(ray, root) / std::fabs(q.slope(ray, root));
      const double tol = job.eps * (0.5 + 1.1 * ratio) + (u * std::max(1.0, root) + 2 * pos_slop) * (1 + ratio);
      const double err = std::fabs(t - root);
      rep.worst_depth_ratio = std::max(rep.worst_depth_ratio, err / tol);
      if (err > tol)
        ++rep.depth_errors, fail(at + " depth " + std::to_string(t) + " vs " + std::to_string(root) +
                                     " (tolerance " + std::to_string(tol) + ")");
      render::Vec3 n = render::normalize(q.gradient(ray.origin + t * ray.dir));
      if (render::dot(n, ray.dir) > 0) n = -1.0 * n;
      const double c = n.x * double{img.normal[3 * p]} + n.y * double{img.normal[3 * p + 1]} +
                       n.z * double{img.normal[3 * p + 2]};
      if (!(c >= normal_cos)) ++rep.normal_errors, fail(at + " normal off: cos " + std::to_string(c));
    }
  return rep;
}

}  // namespace csg::conformance
