// place(...) (docs/language.md, "Placed instances"): a union of places is a
// scene of instances, each distinct shape once; the flattened union is, at
// every point, the min of the shapes placed by PlacedField (runtime/render/
// core), bit for bit; bad placements are located errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "compiler/ir/interpreter_field.hpp"
#include "compiler/ir/printer.hpp"
#include "compiler/passes/pipeline.hpp"
#include "runtime/render/core/placed_field.hpp"
#include "tests/unit/lower/lower_helpers.hpp"

namespace csg::test {
namespace {

const char* const kRows =
    "fn ball(r: num) -> shape = shape { x^2 + y^2 + z^2 - r^2 };\n"
    "fn ring(R: num, r: num) -> shape = shape { (R - sqrt(x^2 + y^2))^2 + z^2 - r^2 };\n"
    "let red = material(color: vec3(1, 0, 0));\n"
    "scene main = union(place(ball(0.3), at: vec3(i, 0, 0), material: red) for i in 0..4)\n"
    "  | union(place(ring(0.3, 0.1), at: vec3(i, 1, 0), rotate: vec3(0.5 * i, 0.3, 0.2), scale: 1 + 0.25 * i)"
    " for i in 0..3);\n"
    "scene mixed = place(ball(0.3), at: vec3(1, 0, 0)) | ball(0.2);\n";

TEST(LowerPlace, AUnionOfPlacesIsAnInstanceListOverDistinctShapes) {
  Lowered l = lower_text(kRows);
  ASSERT_TRUE(l.ok()) << describe(*l.checked);
  const ir::Function& main = l.scene();
  ASSERT_EQ(main.instances.size(), 7u);
  ASSERT_EQ(l.module->shapes.size(), 2u) << "four balls are one shape, three rings another";
  for (int i = 0; i < 4; ++i) {
    const render::Placement& pl = main.instances[static_cast<std::size_t>(i)];
    EXPECT_EQ(pl.shape, main.instances[0].shape);
    EXPECT_EQ(pl.translation[0], i);
    EXPECT_EQ(pl.material, material_id(l, "red"));
  }
  for (std::size_t i = 4; i < 7; ++i) {
    EXPECT_NE(main.instances[i].shape, main.instances[0].shape);
    EXPECT_EQ(main.instances[i].scale, 1 + 0.25 * static_cast<double>(i - 4));
    EXPECT_EQ(main.instances[i].material, -1) << "keeps the shape's materials";
  }
  EXPECT_TRUE(l.scene("mixed").instances.empty()) << "a union with a term that is not a place is a field";
}

// For a renderer that walks the instances the optimizer leaves a scene of
// instances' flattened union as lowered, and still optimizes its shapes and
// every other scene (each has work for it: x * 1, and x - x under a param).
std::string text_of(const Lowered& l, const ir::Function& fn) {
  std::ostringstream os;
  ir::print_function(os, *l.module, fn);
  return os.str();
}

TEST(LowerPlace, TheOptimizerCanSkipTheFlattenedUnion) {
  const char* const text =
      "param k = 1 in [0, 2];\n"
      "fn ball() -> shape = shape { (x * 1)^2 + y^2 + z^2 - 0.09 + (x - x) * k };\n"
      "scene main = union(place(ball(), at: vec3(i, 0, 0)) for i in 0..3);\n"
      "scene plain = shape { (x * 1)^2 + y^2 + z^2 - 1 + (y - y) * k };\n";
  Lowered lowered = lower_text(text), skipped = lower_text(text), optimized = lower_text(text);
  ASSERT_TRUE(lowered.ok()) << describe(*lowered.checked);
  passes::PipelineOptions skip;
  skip.skip_scenes_of_instances = true;
  passes::run_pipeline(*skipped.module, skip);
  passes::run_pipeline(*optimized.module, {});
  EXPECT_EQ(text_of(skipped, skipped.scene()), text_of(lowered, lowered.scene()));
  EXPECT_NE(text_of(optimized, optimized.scene()), text_of(lowered, lowered.scene())) << "the union has work";
  EXPECT_EQ(text_of(skipped, skipped.scene("plain")), text_of(optimized, optimized.scene("plain")));
  EXPECT_NE(text_of(skipped, skipped.scene("plain")), text_of(lowered, lowered.scene("plain")));
  ASSERT_EQ(skipped.module->shapes.size(), 1u);
  EXPECT_EQ(text_of(skipped, skipped.module->shapes[0]), text_of(optimized, optimized.module->shapes[0]));
  EXPECT_NE(text_of(skipped, skipped.module->shapes[0]), text_of(lowered, lowered.module->shapes[0]));
}

TEST(LowerPlace, TheFlattenedUnionIsTheMinOfThePlacedShapes) {
  Lowered l = lower_text(kRows);
  ASSERT_TRUE(l.ok()) << describe(*l.checked);
  const ir::Function& main = l.scene();
  const auto flat = ir::interpreter_field(*l.module, main);
  std::vector<std::unique_ptr<render::Field>> shapes;
  for (const ir::Function& s : l.module->shapes) shapes.push_back(ir::interpreter_field(*l.module, s));
  std::vector<render::PlacedField> placed;
  for (const render::Placement& pl : main.instances) placed.emplace_back(*shapes[pl.shape], pl);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 4);
  for (int k = 0; k < 500; ++k) {
    const double x = u(rng), y = u(rng) * 0.5, z = u(rng) * 0.3;
    double m = HUGE_VAL;
    for (render::PlacedField& f : placed) m = std::min(m, f.point(x, y, z));
    EXPECT_EQ(flat->point(x, y, z), m) << x << " " << y << " " << z;
    // A box around the point: the placed enclosure holds the point's value.
    using I = ia::Interval<double>;
    const I bx = I::of(x - 0.01, x + 0.01), by = I::of(y - 0.01, y + 0.01), bz = I::of(z - 0.01, z + 0.01);
    for (render::PlacedField& f : placed) {
      const I e = f.box(bx, by, bz);
      const double v = f.point(x, y, z);
      EXPECT_TRUE(e.lo <= v && v <= e.hi) << v << " not in [" << e.lo << ", " << e.hi << "]";
    }
  }
}

struct PlaceError {
  const char* name;
  const char* source;
  const char* kind;
  std::uint32_t line, col;
};
void PrintTo(const PlaceError& c, std::ostream* os) { *os << c.name; }

class PlaceErrors : public ::testing::TestWithParam<PlaceError> {};

TEST_P(PlaceErrors, IsOneLocatedError) {
  const PlaceError& c = GetParam();
  expect_one_located_error(lower_text(std::string("fn ball() -> shape = shape { x^2 + y^2 + z^2 - 1 };\n") + c.source),
                           c.kind, c.line, c.col);
}

const PlaceError kErrors[] = {
    {"non_uniform", "scene main = place(ball(), scale: vec3(1, 2, 1));", "non-uniform-scale", 2, 35},
    {"zero_scale", "scene main = place(ball(), scale: 0);", "invalid-placement", 2, 35},
    {"nan_at", "scene main = union(place(ball(), at: vec3(1 / (i - 1))) for i in 0..3);", "invalid-placement", 2, 38},
    {"at_by_param", "param k = 1 in [0, 2];\nscene main = place(ball(), at: vec3(k));", "not-constant", 3, 32},
    {"at_by_point", "scene main = place(ball(), at: vec3(x));", "not-constant", 2, 32},
    {"unknown_shape", "scene main = place(bal(), at: vec3(1));", "unknown-name", 2, 20},
    {"huge_count", "scene main = union(place(ball(), at: vec3(i)) for i in 0..1e9);", "unroll-limit", 2, 47},
    {"rotate_num", "scene main = place(ball(), rotate: 1);", "type-mismatch", 2, 36},
};
INSTANTIATE_TEST_SUITE_P(Lower, PlaceErrors, ::testing::ValuesIn(kErrors),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace csg::test
