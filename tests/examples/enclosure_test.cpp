// For every example scene: the interval enclosure over random boxes holds
// the point values sampled inside them (double and float boxes), and every
// example compiles. The points are evaluated wider than the box (long double
// for double boxes, double for float boxes): nearer the real value than the
// box's own precision, so a bound rounded the wrong way shows. This is the fidget-style check of the whole pipeline: front end,
// lowering, passes and the interval interpreter together.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/examples/enclosure_check.hpp"
#include "tests/support/compile_example.hpp"

namespace csg::test {
namespace {

class EnclosureTest : public ::testing::TestWithParam<std::string> {};

TEST_P(EnclosureTest, BoxesHoldSampledPoints) {
  auto c = compile_or_fail(GetParam());
  if (!c->ok()) return;
  ASSERT_FALSE(c->module->scenes.empty()) << GetParam() << " has no scene";
  std::uint64_t seed = std::hash<std::string>{}(GetParam());
  for (const ir::Function& fn : c->module->scenes) {
    check_scene<double>(*c->module, fn, seed);
    check_scene<float>(*c->module, fn, seed + 1);
  }
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Examples, EnclosureTest, ::testing::ValuesIn(example_files()), test_name);

TEST(Examples, ThereAreExamples) {
  // Every primitive and scene of scenes.md ships (12 + 22), plus the tour.
  EXPECT_GE(example_files().size(), 34u);
}

}  // namespace
}  // namespace csg::test
