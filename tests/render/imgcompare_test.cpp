// csg-imgcompare: 0 within thresholds, 1 outside, 2 usage.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include "runtime/image/io.hpp"

namespace csg::image {
namespace {

namespace fs = std::filesystem;

int run(const std::string& args) {
  int status = std::system((std::string(CSG_IMGCOMPARE) + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ImgcompareTool, ExitCodes) {
  fs::path dir = fs::temp_directory_path() / "csg_imgcompare_test";
  fs::create_directories(dir);
  Image a(8, 8);
  for (std::size_t p = 0; p < a.depth.size(); ++p) {
    a.depth[p] = 3;
    a.material[p] = 0;
    a.normal[3 * p + 2] = 1;
  }
  Image b = a;
  b.depth[5] = 3.01f;
  const std::string pa = (dir / "a.exr").string(), pb = (dir / "b.exr").string(), diff = (dir / "diff.png").string();
  ASSERT_TRUE(write_exr(pa, a).ok());
  ASSERT_TRUE(write_exr(pb, b).ok());
  EXPECT_EQ(run(pa + " " + pa), 0);
  EXPECT_EQ(run(pa + " " + pb + " --max-depth-max 0.02 --max-mask-mismatch 0 --diff " + diff), 0);
  EXPECT_TRUE(fs::exists(diff));
  EXPECT_EQ(run(pa + " " + pb + " --max-depth-max 0.001"), 1);
  EXPECT_EQ(run(pa + " " + (dir / "missing.exr").string()), 1);
  EXPECT_EQ(run(pa), 2);
  EXPECT_EQ(run(pa + " " + pb + " --max-depth-rms"), 2);
  EXPECT_EQ(run(pa + " " + pb + " --max-bogus 1"), 2);
  EXPECT_EQ(run(pa + " " + pb + " --max-depth-rms x"), 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace csg::image
