// PNG and EXR round trips; errors come back as messages, never a partial file.
#include <gtest/gtest.h>

#include <Imath/half.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "runtime/image/io.hpp"

namespace csg::image {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("csg_render_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                             "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::create_directories(d);
  return d;
}

Image sample_image() {
  Image img(7, 5);
  for (int j = 0; j < img.height; ++j)
    for (int i = 0; i < img.width; ++i) {
      std::size_t p = img.index(i, j);
      for (std::size_t c = 0; c < 4; ++c) img.rgba[4 * p + c] = static_cast<float>((i * 7 + j * 3 + static_cast<int>(c)) % 11) / 10.0f;
      if ((i + j) % 3 == 0) continue;  // a miss: depth +inf, normal 0, kNoMaterial
      img.depth[p] = 1.0f + 0.123456789f * static_cast<float>(i) + 1e-7f * static_cast<float>(j);
      img.normal[3 * p + 0] = 0.6f;
      img.normal[3 * p + 1] = -0.8f * static_cast<float>(j) / 4.0f;
      img.normal[3 * p + 2] = 1.0f / 3.0f;
      img.material[p] = static_cast<std::uint32_t>(i + 100000 * j);
    }
  return img;
}

bool no_temp_files(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos) return false;
  return true;
}

TEST(ImageIo, ExrRoundTripKeepsEveryChannel) {
  fs::path dir = temp_dir();
  Image img = sample_image();
  std::string path = (dir / "frame.exr").string();
  ASSERT_TRUE(write_exr(path, img).ok());
  ReadResult back = read_exr(path);
  ASSERT_TRUE(back.ok()) << back.error;
  const Image& r = *back.image;
  ASSERT_EQ(r.width, img.width);
  ASSERT_EQ(r.height, img.height);
  for (std::size_t k = 0; k < img.rgba.size(); ++k)
    EXPECT_EQ(r.rgba[k], static_cast<float>(Imath::half(img.rgba[k]))) << k;  // half: exact after one rounding
  for (std::size_t k = 0; k < img.rgba.size(); ++k) EXPECT_NEAR(r.rgba[k], img.rgba[k], 1e-3 * double{img.rgba[k]} + 1e-7);
  for (std::size_t p = 0; p < img.depth.size(); ++p) {
    if (std::isinf(img.depth[p])) EXPECT_TRUE(std::isinf(r.depth[p]) && r.depth[p] > 0);
    else EXPECT_EQ(r.depth[p], img.depth[p]);
    EXPECT_EQ(r.material[p], img.material[p]);
  }
  EXPECT_EQ(r.normal, img.normal);
  EXPECT_TRUE(no_temp_files(dir));
  fs::remove_all(dir);
}

TEST(ImageIo, PngRoundTripWithinOneStep) {
  fs::path dir = temp_dir();
  Image img = sample_image();
  std::string path = (dir / "frame.png").string();
  ASSERT_TRUE(write_png(path, img).ok());
  ReadResult back = read_png(path);
  ASSERT_TRUE(back.ok()) << back.error;
  const Image& r = *back.image;
  ASSERT_EQ(r.width, img.width);
  for (std::size_t k = 0; k < img.rgba.size(); ++k) {
    if (k % 4 == 3) {
      EXPECT_NEAR(r.rgba[k], img.rgba[k], 0.5 / 255 + 1e-6);
    } else {
      // One 8-bit step of the sRGB encoding, mapped back to linear.
      EXPECT_NEAR(linear_to_srgb(r.rgba[k]), linear_to_srgb(img.rgba[k]), 0.5 / 255 + 1e-5) << k;
    }
  }
  EXPECT_TRUE(no_temp_files(dir));
  fs::remove_all(dir);
}

TEST(ImageIo, SrgbCurveInverts) {
  for (int v = 0; v <= 100; ++v) {
    float x = static_cast<float>(v) / 100.0f;
    EXPECT_NEAR(srgb_to_linear(linear_to_srgb(x)), x, 1e-5);
  }
  EXPECT_EQ(linear_to_srgb(std::numeric_limits<float>::quiet_NaN()), 0.0f);
  EXPECT_EQ(linear_to_srgb(2.0f), 1.0f);
}

TEST(ImageIo, ErrorsAreMessagesAndLeaveNoFile) {
  fs::path dir = temp_dir();
  Image img = sample_image();
  std::string missing_dir = (dir / "no" / "such" / "frame.exr").string();
  WriteResult w = write_exr(missing_dir, img);
  EXPECT_FALSE(w.ok());
  EXPECT_FALSE(write_png((dir / "no" / "frame.png").string(), img).ok());
  EXPECT_FALSE(write_png((dir / "empty.png").string(), Image()).ok());
  EXPECT_FALSE(write_exr((dir / "empty.exr").string(), Image()).ok());
  EXPECT_FALSE(fs::exists(dir / "empty.png"));
  EXPECT_FALSE(fs::exists(dir / "empty.exr"));

  EXPECT_FALSE(read_png((dir / "absent.png").string()).ok());
  ReadResult absent = read_exr((dir / "absent.exr").string());
  EXPECT_FALSE(absent.ok());
  EXPECT_NE(absent.error.find("absent.exr"), std::string::npos);
  {
    std::ofstream junk(dir / "junk.exr", std::ios::binary);
    junk << "this is not an image";
  }
  EXPECT_FALSE(read_exr((dir / "junk.exr").string()).ok());
  fs::copy_file(dir / "junk.exr", dir / "junk.png");
  EXPECT_FALSE(read_png((dir / "junk.png").string()).ok());
  // A truncated EXR: the header survives, the pixels do not.
  ASSERT_TRUE(write_exr((dir / "good.exr").string(), img).ok());
  fs::resize_file(dir / "good.exr", fs::file_size(dir / "good.exr") / 2);
  EXPECT_FALSE(read_exr((dir / "good.exr").string()).ok());
  EXPECT_TRUE(no_temp_files(dir));
  fs::remove_all(dir);
}

TEST(ImageIo, ByExtension) {
  fs::path dir = temp_dir();
  Image img = sample_image();
  ASSERT_TRUE(write_image((dir / "a.EXR").string(), img).ok());
  ReadResult r = read_image((dir / "a.EXR").string());
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.image->material, img.material);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace csg::image
