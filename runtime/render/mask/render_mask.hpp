#pragma once
// The 2D renderer (`csgc render --2d`): the f < 0 region of the plane z = 0
// over [-1, 1]^2 as a mask (docs/rendering.md, "2D masks"). Pixel (i, j),
// row 0 at the top, is inside where f < 0 at its centre x = -1 + (2i + 1)/W,
// y = 1 - (2j + 1)/H. The image is subdivided as a quadtree of pixel rects:
// a rect whose float box (enclosing its pixel centres) is certainly below or
// at least 0 is filled at once, else split; small rects are point-evaluated
// at the centres (double). Root tiles run over a thread pool; the Field may
// be specialized per rect, carried down. The mask does not depend on the
// thread count or the switches (up to rounding where f is within rounding
// of 0 at a centre: a box decides on the real value, a point on its double
// approximation).
#include <cstdint>
#include <span>
#include <vector>

#include "runtime/render/core/field.hpp"

namespace csg::render {

struct MaskOptions {
  unsigned threads = 0;     // 0: one per core
  int tile = 256;           // root tile side in pixels (a thread's unit of work): 256 -> 64 -> 16 -> 4
  bool specialize = true;   // Field::specialize per rect of side >= specialize_min
  int specialize_min = 16;  // pixels
  double z = 0;             // the plane
};

struct MaskStats {
  double seconds = 0;      // wall
  double cpu_seconds = 0;  // the process's CPU time over the render, all threads (steadier on a loaded machine)
  std::int64_t box_evals = 0;    // rects evaluated as one box
  std::int64_t point_evals = 0;  // pixel centres evaluated as points
  std::int64_t specializations = 0;
  std::int64_t pixels_by_box = 0;  // pixels decided by a box
};

struct Mask {
  int width = 0, height = 0;
  std::vector<std::uint8_t> inside;  // row-major from the top: 255 where f < 0, else 0
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i);
  }
  bool at(int i, int j) const { return inside[index(i, j)] != 0; }
};

// The centre of pixel column i (row j) of an image of `n` columns (rows).
double mask_x(int i, int n);
double mask_y(int j, int n);

// `field` with time and params already bound (set_inputs). An empty Mask
// (0x0) when a side is below 1.
Mask render_mask(const Field& field, int width, int height, const MaskOptions& options = {},
                 MaskStats* stats = nullptr);

}  // namespace csg::render
