// The listing every suite walks (tests/support): each file's scenes by their
// declarations, and the `// render-skip:` convention in that one place.
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/support/example_files.hpp"

namespace csg::test {
namespace {

bool listed(const std::vector<ExampleScene>& scenes, const std::string& file, const std::string& scene) {
  return std::any_of(scenes.begin(), scenes.end(),
                     [&](const ExampleScene& e) { return e.file == file && e.scene == scene; });
}

TEST(ExampleList, EveryFileDeclaresAScene) {
  const std::vector<ExampleScene> scenes = example_scenes();
  for (const std::string& f : example_files())
    EXPECT_TRUE(std::any_of(scenes.begin(), scenes.end(), [&](const ExampleScene& e) { return e.file == f; })) << f;
}

TEST(ExampleList, RenderSkipKeepsAScene_OutOfTheRenderOnly) {
  const std::string file = "examples/hyperfun/arrays.csg";
  ASSERT_NE(read_source(file).find("// render-skip: curve200"), std::string::npos);
  EXPECT_TRUE(listed(example_scenes(), file, "curve200"));
  EXPECT_FALSE(listed(rendered_example_scenes(), file, "curve200"));
  EXPECT_TRUE(listed(rendered_example_scenes(), file, "blobby50"));
  EXPECT_EQ(example_scenes().size(), rendered_example_scenes().size() + 1);
}

TEST(ExampleList, PaperMainScenesAreThePaperFiles) {
  const std::vector<ExampleScene> mains = paper_main_scenes();
  const std::vector<std::string> files = paper_files();
  ASSERT_GE(files.size(), 20u);
  EXPECT_EQ(mains.size(), files.size());
  for (const std::string& f : files) EXPECT_TRUE(listed(mains, f, "main")) << f;
}

}  // namespace
}  // namespace csg::test
