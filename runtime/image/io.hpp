#pragma once
// Reading and writing frames. Errors come back as values with a message;
// a failed write leaves no file behind (each write goes to a temporary name
// in the same directory and is renamed into place).
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "runtime/image/image.hpp"

namespace csg::image {

struct WriteResult {
  std::string error;  // empty on success
  bool ok() const { return error.empty(); }
};

struct ReadResult {
  std::optional<Image> image;
  std::string error;  // set when image is empty
  bool ok() const { return image.has_value(); }
};

// 8-bit RGBA: the sRGB transfer curve applied to linear RGB (clamped to
// 0..1), alpha stored as is.
WriteResult write_png(const std::string& path, const Image& img);
// 8-bit grayscale (a 2D mask): `bytes` row-major from the top, width *
// height of them.
WriteResult write_gray_png(const std::string& path, int width, int height, std::span<const std::uint8_t> bytes);
// Linear RGBA (sRGB inverted). A PNG holds color only: depth is +inf, the
// normal 0 and the material kNoMaterial everywhere.
ReadResult read_png(const std::string& path);

// Channels R G B A (HALF, linear), Z (FLOAT, depth, +inf for a miss),
// N.X N.Y N.Z (FLOAT), materialId (UINT); ZIP compression.
WriteResult write_exr(const std::string& path, const Image& img);
// Reads every channel above; one the file lacks keeps the Image default
// (rgba 0, depth +inf, normal 0, material kNoMaterial).
ReadResult read_exr(const std::string& path);

// By extension: ".exr" (any case) is EXR, anything else PNG.
WriteResult write_image(const std::string& path, const Image& img);
ReadResult read_image(const std::string& path);

// The sRGB transfer curve and its inverse, on 0..1.
float linear_to_srgb(float v);
float srgb_to_linear(float v);

}  // namespace csg::image
