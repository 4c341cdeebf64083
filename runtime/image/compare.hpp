#pragma once
// Comparing two frames of the same size: geometry (hit mask, depth,
// normal, material) and color, plus a diff image that shows where they differ.
#include <cstddef>
#include <string>

#include "runtime/image/image.hpp"

namespace csg::image {

struct CompareOptions {
  double depth_scale = 1e-3;  // a depth difference this large is full green in the diff
  double angle_scale_deg = 10;  // a normal angle this large is full blue in the diff
  double color_gain = 4;        // color differences are scaled by this in the diff
};

struct CompareStats {
  std::size_t pixels = 0;
  std::size_t both_hit = 0;        // pixels where both images hit
  std::size_t mask_mismatches = 0;  // pixels hit in exactly one image
  double mask_mismatch = 0;        // mask_mismatches / pixels
  double depth_rms = 0, depth_max = 0;                 // over both_hit pixels
  double normal_mean_deg = 0, normal_max_deg = 0;      // over both_hit pixels
  double material_mismatch = 0;    // fraction of both_hit pixels with different ids
  double color_rmse = 0;           // linear RGB over every pixel and channel
};

struct CompareResult {
  CompareStats stats;
  // Red: hit in one image only. Both hit: green = depth difference, blue =
  // normal angle (scaled by the options). Neither: grey = color difference.
  Image diff;
  std::string error;  // set (and the rest empty) when the sizes differ
  bool ok() const { return error.empty(); }
};

CompareResult compare(const Image& a, const Image& b, const CompareOptions& options = {});

}  // namespace csg::image
