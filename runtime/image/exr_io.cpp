// EXR through Imf::OutputFile / InputFile with an explicit channel list.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <half.h>

#include <exception>
#include <vector>

#include "runtime/image/atomic_file.hpp"
#include "runtime/image/io.hpp"

namespace csg::image {

namespace {

constexpr const char* kRgbaNames[4] = {"R", "G", "B", "A"};
constexpr const char* kNormalNames[3] = {"N.X", "N.Y", "N.Z"};
constexpr const char* kMaterialName = "materialId";

bool valid_size(const Image& img) {
  std::size_t n = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  return img.width > 0 && img.height > 0 && img.rgba.size() == 4 * n && img.depth.size() == n &&
         img.normal.size() == 3 * n && img.material.size() == n;
}

}  // namespace

WriteResult write_exr(const std::string& path, const Image& img) {
  if (!valid_size(img)) return {"write_exr " + path + ": empty or inconsistent image"};
  const std::size_t n = img.depth.size();
  std::vector<Imath::half> rgba(4 * n);
  for (std::size_t k = 0; k < rgba.size(); ++k) rgba[k] = Imath::half(img.rgba[k]);

  std::string error = detail::write_atomically(path, [&](const std::string& temp) -> std::string {
    Imf::Header header(img.width, img.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const char* c : kRgbaNames) header.channels().insert(c, Imf::Channel(Imf::HALF));
    header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
    for (const char* c : kNormalNames) header.channels().insert(c, Imf::Channel(Imf::FLOAT));
    header.channels().insert(kMaterialName, Imf::Channel(Imf::UINT));

    const std::size_t w = static_cast<std::size_t>(img.width);
    Imf::FrameBuffer fb;
    for (std::size_t c = 0; c < 4; ++c)
      fb.insert(kRgbaNames[c], Imf::Slice(Imf::HALF, reinterpret_cast<char*>(rgba.data() + c), 4 * sizeof(Imath::half),
                                          4 * sizeof(Imath::half) * w));
    fb.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(img.depth.data())), sizeof(float),
                              sizeof(float) * w));
    for (std::size_t c = 0; c < 3; ++c)
      fb.insert(kNormalNames[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(img.normal.data() + c)),
                                            3 * sizeof(float), 3 * sizeof(float) * w));
    fb.insert(kMaterialName,
              Imf::Slice(Imf::UINT, reinterpret_cast<char*>(const_cast<std::uint32_t*>(img.material.data())),
                         sizeof(std::uint32_t), sizeof(std::uint32_t) * w));
    Imf::OutputFile file(temp.c_str(), header);
    file.setFrameBuffer(fb);
    file.writePixels(img.height);
    return "";
  });
  if (!error.empty() && error.rfind("write_exr", 0) != 0) error = "write_exr " + path + ": " + error;
  return {error};
}

ReadResult read_exr(const std::string& path) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    const long long w = static_cast<long long>(dw.max.x) - dw.min.x + 1;
    const long long h = static_cast<long long>(dw.max.y) - dw.min.y + 1;
    if (w <= 0 || h <= 0 || w > (1 << 16) || h > (1 << 16))
      return {std::nullopt, "read_exr " + path + ": unsupported data window"};
    Image img(static_cast<int>(w), static_cast<int>(h));
    const std::size_t n = img.depth.size();
    std::vector<Imath::half> rgba(4 * n, Imath::half(0.0f));
    const Imf::ChannelList& channels = file.header().channels();
    Imf::FrameBuffer fb;
    // Only the channels the file has: a missing one keeps the Image default.
    auto add = [&](const char* name, Imf::PixelType type, void* base, std::size_t stride) {
      if (channels.findChannel(name) == nullptr) return;
      fb.insert(name, Imf::Slice::Make(type, base, dw, stride, stride * static_cast<std::size_t>(w)));
    };
    for (std::size_t c = 0; c < 4; ++c) add(kRgbaNames[c], Imf::HALF, rgba.data() + c, 4 * sizeof(Imath::half));
    add("Z", Imf::FLOAT, img.depth.data(), sizeof(float));
    for (std::size_t c = 0; c < 3; ++c) add(kNormalNames[c], Imf::FLOAT, img.normal.data() + c, 3 * sizeof(float));
    add(kMaterialName, Imf::UINT, img.material.data(), sizeof(std::uint32_t));
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    for (std::size_t k = 0; k < rgba.size(); ++k) img.rgba[k] = static_cast<float>(rgba[k]);
    return {std::move(img), ""};
  } catch (const std::exception& e) {
    return {std::nullopt, "read_exr " + path + ": " + e.what()};
  }
}

}  // namespace csg::image
