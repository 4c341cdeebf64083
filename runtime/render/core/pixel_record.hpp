#pragma once
// A primary pixel into the frame: its hit record (depth, normal, material,
// alpha) and its shaded colour, as every CPU renderer writes it.
#include <cstddef>
#include <optional>

#include "runtime/image/image.hpp"
#include "runtime/render/core/surface_shading.hpp"

namespace csg::render {

inline void write_pixel(image::Image& img, std::size_t index, const std::optional<SurfaceHit>& hit, const Vec3& color) {
  if (hit) {
    img.depth[index] = static_cast<float>(hit->t);
    img.normal[3 * index + 0] = static_cast<float>(hit->n.x);
    img.normal[3 * index + 1] = static_cast<float>(hit->n.y);
    img.normal[3 * index + 2] = static_cast<float>(hit->n.z);
    img.material[index] = hit->material;
    img.rgba[4 * index + 3] = 1;
  }
  img.rgba[4 * index + 0] = static_cast<float>(color.x);
  img.rgba[4 * index + 1] = static_cast<float>(color.y);
  img.rgba[4 * index + 2] = static_cast<float>(color.z);
}

}  // namespace csg::render
