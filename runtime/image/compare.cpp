#include "runtime/image/compare.hpp"

#include <algorithm>
#include <cmath>

namespace csg::image {

namespace {

bool consistent(const Image& img) {
  std::size_t n = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  return img.width >= 0 && img.height >= 0 && img.rgba.size() == 4 * n && img.depth.size() == n &&
         img.normal.size() == 3 * n && img.material.size() == n;
}

double angle_deg(const float* nf, const float* mf) {
  const double n[3] = {static_cast<double>(nf[0]), static_cast<double>(nf[1]), static_cast<double>(nf[2])};
  const double m[3] = {static_cast<double>(mf[0]), static_cast<double>(mf[1]), static_cast<double>(mf[2])};
  double ln = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  double lm = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
  if (!(ln > 0) || !(lm > 0)) return 180;  // a missing normal counts as the worst angle
  double c = (n[0] * m[0] + n[1] * m[1] + n[2] * m[2]) / (ln * lm);
  return std::acos(std::clamp(c, -1.0, 1.0)) * 57.29577951308232;
}

float unit(double v) { return static_cast<float>(std::clamp(v, 0.0, 1.0)); }

}  // namespace

CompareResult compare(const Image& a, const Image& b, const CompareOptions& options) {
  CompareResult r;
  if (!consistent(a) || !consistent(b)) {
    r.error = "inconsistent image buffers";
    return r;
  }
  if (a.width != b.width || a.height != b.height) {
    r.error = "sizes differ: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " vs " +
              std::to_string(b.width) + "x" + std::to_string(b.height);
    return r;
  }
  CompareStats& s = r.stats;
  r.diff = Image(a.width, a.height);
  const std::size_t n = a.depth.size();
  s.pixels = n;
  double depth_sq = 0, angle_sum = 0, color_sq = 0;
  std::size_t material_diff = 0;
  for (std::size_t p = 0; p < n; ++p) {
    double pixel_color_sq = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      double d = static_cast<double>(a.rgba[4 * p + c]) - static_cast<double>(b.rgba[4 * p + c]);
      pixel_color_sq += d * d;
    }
    color_sq += pixel_color_sq;
    bool ha = a.material[p] != kNoMaterial, hb = b.material[p] != kNoMaterial;
    float* out = &r.diff.rgba[4 * p];
    out[3] = 1;
    if (ha != hb) {
      ++s.mask_mismatches;
      out[0] = 1;
      continue;
    }
    if (!ha) {
      float g = unit(options.color_gain * std::sqrt(pixel_color_sq / 3));
      out[0] = out[1] = out[2] = g;
      continue;
    }
    ++s.both_hit;
    double dz = std::fabs(static_cast<double>(a.depth[p]) - static_cast<double>(b.depth[p]));
    if (std::isnan(dz)) dz = HUGE_VAL;  // a NaN depth is the worst mismatch
    depth_sq += dz * dz;
    s.depth_max = std::max(s.depth_max, dz);
    double ang = angle_deg(&a.normal[3 * p], &b.normal[3 * p]);
    angle_sum += ang;
    s.normal_max_deg = std::max(s.normal_max_deg, ang);
    if (a.material[p] != b.material[p]) ++material_diff;
    out[1] = unit(dz / options.depth_scale);
    out[2] = unit(ang / options.angle_scale_deg);
  }
  if (n > 0) {
    s.mask_mismatch = static_cast<double>(s.mask_mismatches) / static_cast<double>(n);
    s.color_rmse = std::sqrt(color_sq / (3 * static_cast<double>(n)));
  }
  if (s.both_hit > 0) {
    const double m = static_cast<double>(s.both_hit);
    s.depth_rms = std::sqrt(depth_sq / m);
    s.normal_mean_deg = angle_sum / m;
    s.material_mismatch = static_cast<double>(material_diff) / m;
  }
  return r;
}

}  // namespace csg::image
