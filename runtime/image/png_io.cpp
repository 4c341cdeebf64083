// PNG through libpng's simplified API (no setjmp in our code).
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "runtime/image/atomic_file.hpp"
#include "runtime/image/io.hpp"

namespace csg::image {

float linear_to_srgb(float v) {
  if (!(v > 0.0f)) return 0.0f;  // NaN goes to 0 too
  if (v >= 1.0f) return 1.0f;
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

float srgb_to_linear(float v) {
  if (!(v > 0.0f)) return 0.0f;
  if (v >= 1.0f) return 1.0f;
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

namespace {

png_byte to_byte(float v) {
  if (!(v > 0.0f)) return 0;
  return static_cast<png_byte>(std::lround(std::min(v, 1.0f) * 255.0f));
}

bool valid_size(const Image& img) {
  std::size_t n = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  return img.width > 0 && img.height > 0 && img.rgba.size() == 4 * n;
}

}  // namespace

WriteResult write_png(const std::string& path, const Image& img) {
  if (!valid_size(img)) return {"write_png " + path + ": empty or inconsistent image"};
  std::vector<png_byte> bytes(img.rgba.size());
  for (std::size_t p = 0; p < img.rgba.size() / 4; ++p) {
    for (std::size_t c = 0; c < 3; ++c) bytes[4 * p + c] = to_byte(linear_to_srgb(img.rgba[4 * p + c]));
    bytes[4 * p + 3] = to_byte(img.rgba[4 * p + 3]);
  }
  std::string error = detail::write_atomically(path, [&](const std::string& temp) -> std::string {
    png_image pi;
    std::memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    pi.width = static_cast<png_uint_32>(img.width);
    pi.height = static_cast<png_uint_32>(img.height);
    pi.format = PNG_FORMAT_RGBA;
    if (!png_image_write_to_file(&pi, temp.c_str(), 0, bytes.data(), 0, nullptr)) {
      std::string msg = pi.message;
      png_image_free(&pi);
      return "write_png " + path + ": " + msg;
    }
    return "";
  });
  return {error};
}

WriteResult write_gray_png(const std::string& path, int width, int height, std::span<const std::uint8_t> bytes) {
  if (width <= 0 || height <= 0 || bytes.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    return {"write_gray_png " + path + ": empty or inconsistent image"};
  std::string error = detail::write_atomically(path, [&](const std::string& temp) -> std::string {
    png_image pi;
    std::memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    pi.width = static_cast<png_uint_32>(width);
    pi.height = static_cast<png_uint_32>(height);
    pi.format = PNG_FORMAT_GRAY;
    if (!png_image_write_to_file(&pi, temp.c_str(), 0, bytes.data(), 0, nullptr)) {
      std::string msg = pi.message;
      png_image_free(&pi);
      return "write_gray_png " + path + ": " + msg;
    }
    return "";
  });
  return {error};
}

ReadResult read_png(const std::string& path) {
  png_image pi;
  std::memset(&pi, 0, sizeof pi);
  pi.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&pi, path.c_str())) {
    std::string msg = pi.message;
    png_image_free(&pi);
    return {std::nullopt, "read_png " + path + ": " + msg};
  }
  pi.format = PNG_FORMAT_RGBA;
  if (pi.width == 0 || pi.height == 0 || pi.width > 1u << 16 || pi.height > 1u << 16) {
    png_image_free(&pi);
    return {std::nullopt, "read_png " + path + ": unsupported size"};
  }
  std::vector<png_byte> bytes(std::size_t{pi.width} * std::size_t{pi.height} * 4);
  if (!png_image_finish_read(&pi, nullptr, bytes.data(), 0, nullptr)) {
    std::string msg = pi.message;
    png_image_free(&pi);
    return {std::nullopt, "read_png " + path + ": " + msg};
  }
  Image img(static_cast<int>(pi.width), static_cast<int>(pi.height));
  float lut[256];
  for (int v = 0; v < 256; ++v) lut[v] = srgb_to_linear(static_cast<float>(v) / 255.0f);
  for (std::size_t p = 0; p < img.rgba.size() / 4; ++p) {
    for (std::size_t c = 0; c < 3; ++c) img.rgba[4 * p + c] = lut[bytes[4 * p + c]];
    img.rgba[4 * p + 3] = static_cast<float>(bytes[4 * p + 3]) / 255.0f;
  }
  return {std::move(img), ""};
}

namespace {
bool is_exr(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".exr";
}
}  // namespace

WriteResult write_image(const std::string& path, const Image& img) {
  return is_exr(path) ? write_exr(path, img) : write_png(path, img);
}
ReadResult read_image(const std::string& path) { return is_exr(path) ? read_exr(path) : read_png(path); }

}  // namespace csg::image
