#pragma once
// A rendered frame: what every renderer produces and PNG/EXR writers take.
// Row 0 is the top row. Per pixel: linear RGBA, depth (distance along the
// unit primary ray, +inf where nothing is hit), the unit normal at the hit
// (0 where nothing is hit) and the material id (0 = default; kNoMaterial where
// nothing is hit).
#include <cstdint>
#include <limits>
#include <vector>

namespace csg::image {

inline constexpr std::uint32_t kNoMaterial = 0xffffffffu;

struct Image {
  int width = 0, height = 0;
  std::vector<float> rgba;       // 4 per pixel, linear, 0..1
  std::vector<float> depth;      // 1 per pixel
  std::vector<float> normal;     // 3 per pixel
  std::vector<std::uint32_t> material;  // 1 per pixel

  Image() = default;
  Image(int w, int h)
      : width(w), height(h), rgba(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0.0f),
        depth(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), std::numeric_limits<float>::infinity()),
        normal(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3, 0.0f),
        material(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), kNoMaterial) {}
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i);
  }
  bool hit(int i, int j) const { return material[index(i, j)] != kNoMaterial; }
};

}  // namespace csg::image
