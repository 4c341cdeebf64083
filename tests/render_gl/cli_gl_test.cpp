// `csgc render --gl ...` through the shared render options and the driver's
// glsl entry, without the binary: parsing, the availability check and one
// frame per API.
#include "tools/csgc/render_options.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "compiler/driver/renderers.hpp"

namespace csg::cli {
namespace {

// One file per test: ctest runs tests in parallel.
std::string sphere_file(const char* name) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << "import primitives;\nscene main bounds(vec3(-1.5), vec3(1.5)) = sphere(r: 1);\n";
  return p.string();
}

bool parse(RenderArgs& a, std::vector<std::string> argv, const std::string& file = "sphere.csg") {
  CLI::App app;
  add_render_options(app, a);
  argv.insert(argv.begin(), file);
  std::reverse(argv.begin(), argv.end());  // CLI11 takes them last first
  try {
    app.parse(argv);
    return true;
  } catch (const CLI::ParseError&) {
    return false;
  }
}

TEST(CliGl, ParsesTheGlOption) {
  RenderArgs a;
  ASSERT_TRUE(parse(a, {}));
  EXPECT_EQ(a.gl, "auto");
  ASSERT_TRUE(parse(a, {"--gl", "egl"}));
  EXPECT_EQ(a.gl, "egl");
  RenderArgs b;
  EXPECT_FALSE(parse(b, {"--gl", "glx"}));
}

TEST(CliGl, EglAndOsmesaFramesAgree) {
  RenderArgs a;
  ASSERT_TRUE(parse(a, {"--size", "24x16", "--gl", "egl"}, sphere_file("csg_cli_gl_test_sphere.csg")));
  auto prepared = driver::prepare_render(a, std::cerr);
  ASSERT_TRUE(prepared);
  const driver::Renderer* glsl = driver::find_renderer(a.renderer);
  ASSERT_NE(glsl, nullptr);
  auto egl = glsl->render(prepared->job, {"egl", 0}, std::cerr);
  auto osmesa = glsl->render(prepared->job, {"osmesa", 0}, std::cerr);
  ASSERT_TRUE(egl && osmesa);
  EXPECT_NE(egl->summary.find("glsl (EGL "), std::string::npos) << egl->summary;
  EXPECT_NE(osmesa->summary.find("glsl (OSMesa, "), std::string::npos) << osmesa->summary;
  EXPECT_EQ(egl->image.width, 24);
  EXPECT_EQ(egl->image.material, osmesa->image.material);
  EXPECT_EQ(egl->image.depth, osmesa->image.depth);
}

}  // namespace
}  // namespace csg::cli
