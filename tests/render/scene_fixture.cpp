#include "tests/render/scene_fixture.hpp"

#include <algorithm>

namespace csg::render::testing {

// Tolerances (see the proofs in the comments; rounding adds ~1e-12 here):
// - A ray that crosses the surface always hits (the enclosure is sound),
//   and its hit segment [a, b] starts at or before the first root t*.
// - Entering (f(a) > 0), the segment is kept only if F.lo <= 0, and
//   F.lo >= f(a) - w spread(a) (each term is convex, so it lies above its
//   tangent at a); convexity along the ray gives f(a) >= |f'(t*)| (t* - a),
//   so t* - a <= eps spread / |f'(t*)|, and the midpoint is within
//   eps (1/2 + spread / |f'(t*)|) of t*.
// - A ray that misses can still hit where its closest approach is within
//   the same widening: min f <= eps spread(t_min) + A eps^2. Those pixels are
//   exempt from the mask check (only from a reference hit, never a miss).
AnalyticReport check_against_quadric(const SceneJob& job, const Quadric& quad) {
  AnalyticReport rep;
  image::Image img = render_reference(job);
  const CameraFrame frame = camera_frame(job.camera);
  for (int j = 0; j < job.height; ++j)
    for (int i = 0; i < job.width; ++i) {
      ++rep.pixels;
      const Ray ray = primary_ray(frame, job.width, job.height, i, j);
      const std::size_t p = img.index(i, j);
      const bool hit = img.hit(i, j);
      std::optional<Span> span = clip_to_box(ray, job.scene->bounds_lo, job.scene->bounds_hi, 0);
      std::optional<double> root = span ? quad.first_root(ray, span->t0, span->t1) : std::nullopt;
      if (!root) {
        if (!hit) continue;
        double where = 0;
        const double fmin = span ? quad.min_on(ray, span->t0, span->t1, where) : 1e300;
        const double band = 1.01 * (job.eps * quad.spread(ray, where) + quad.curvature(ray) * job.eps * job.eps) + 1e-12;
        if (fmin <= band) {
          ++rep.exempt;
        } else {
          ++rep.mask_errors;
          ADD_FAILURE() << "pixel " << i << "," << j << " hit at " << img.depth[p] << " but the ray misses (min f " << fmin << ")";
        }
        continue;
      }
      ++rep.hits;
      if (!hit) {
        ++rep.mask_errors;
        ADD_FAILURE() << "pixel " << i << "," << j << " missed; the surface is at t = " << *root;
        continue;
      }
      const double t = img.depth[p];
      const double slope = std::fabs(quad.slope(ray, *root));
      const double tol = job.eps * (0.5 + 1.1 * quad.spread(ray, *root) / slope) + 1e-9 * std::max(1.0, *root);
      // The depth is stored as float: allow its rounding too.
      const double err = std::fabs(t - *root) - std::fabs(double{static_cast<float>(*root)} - *root);
      rep.worst_depth_ratio = std::max(rep.worst_depth_ratio, err / tol);
      if (err > tol) {
        ++rep.depth_errors;
        ADD_FAILURE() << "pixel " << i << "," << j << " depth " << t << " vs " << *root << " (tolerance " << tol << ")";
      }
      // Central differences are exact for a quadric: the normal is its gradient
      // at the hit point, facing the ray.
      Vec3 n = normalize(quad.gradient(ray.origin + t * ray.dir));
      if (dot(n, ray.dir) > 0) n = -1.0 * n;
      const double c = n.x * double{img.normal[3 * p]} + n.y * double{img.normal[3 * p + 1]} + n.z * double{img.normal[3 * p + 2]};
      if (!(c > 1 - 1e-6)) {
        ++rep.normal_errors;
        ADD_FAILURE() << "pixel " << i << "," << j << " normal off by cos " << c;
      }
    }
  return rep;
}

}  // namespace csg::render::testing
