// Arrays, `for` comprehensions and folds: values after unrolling, and the
// located errors of what only inlining decides (index, range, unroll limit).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/unit/lower/lower_helpers.hpp"

namespace csg::test {
namespace {

double field_at(const std::string& src, double x, double y, double z, const std::string& scene = "main") {
  Lowered l = lower_text(src);
  EXPECT_TRUE(l.ok()) << describe(*l.checked);
  if (!l.ok()) return NAN;
  return eval_at(l, x, y, z, 0, scene).field;
}

TEST(LowerArrays, LiteralIndexAndLen) {
  EXPECT_DOUBLE_EQ(field_at("let a = [3, 5, 7];\nscene main = x + a[2] + len(a);", 1, 0, 0), 1 + 7 + 3);
  EXPECT_DOUBLE_EQ(field_at("let v = [vec3(1, 2, 3), vec3(4, 5, 6)];\nscene main = x * v[1].y + v[0].z;", 2, 0, 0),
                   2 * 5 + 3);
  // An index computed from constants and from another array's element.
  EXPECT_DOUBLE_EQ(field_at("let a = [3, 5, 7];\nlet k = [2, 0];\nscene main = x + a[k[0] - 1] + a[len(a) - 1];", 0, 0, 0),
                   5 + 7);
}

TEST(LowerArrays, ArraysThroughFunctions) {
  const char* src =
      "fn dist2(c: vec3) -> num = (x - c.x)^2 + (y - c.y)^2 + (z - c.z)^2;\n"
      "fn nearest(cs: vec3[]) -> num = min(dist2(c) for c in cs);\n"
      "fn firsts(cs: vec3[]) -> num[] = [c.x for c in cs];\n"
      "let pts = [vec3(1, 0, 0), vec3(-2, 0, 0), vec3(0, 3, 0)];\n"
      "scene main = nearest(pts) + sum(firsts(pts));";
  EXPECT_DOUBLE_EQ(field_at(src, 0.5, 0, 0), 0.25 + (1 - 2 + 0));
  EXPECT_DOUBLE_EQ(field_at(src, -1.5, 1, 0), 0.25 + 1 + (-1));
}

TEST(LowerArrays, ComprehensionsUnrollInOrder) {
  // sum_{i<4} sum_{j<i} (10 i + j) x: clauses nest, the later sees the earlier variable.
  double want = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < i; ++j) want += 10 * i + j;
  EXPECT_DOUBLE_EQ(field_at("scene main = sum((10 * i + j) * x for i in 0..4 for j in 0..i);", 1, 0, 0), want);
  // The array keeps the order: the last clause varies fastest.
  EXPECT_DOUBLE_EQ(field_at("let a = [10 * i + j for i in 0..2 for j in 0..3];\nscene main = x + a[4];", 0, 0, 0), 11);
  // Empty ranges: sum 0 (and a zero vector); hi <= lo is empty, not an error.
  EXPECT_DOUBLE_EQ(field_at("scene main = x + sum(i for i in 3..3) + sum(i for i in 5..2);", 2, 0, 0), 2);
  EXPECT_DOUBLE_EQ(field_at("scene main = x + length(sum(vec2(i) for i in 0..0));", 2, 0, 0), 2);
  EXPECT_DOUBLE_EQ(field_at("scene main = x + max(vec2(i, -i) for i in -2..3).y;", 0, 0, 0), 2);
}

TEST(LowerArrays, ShapeArraysAreClosuresAndKeepMaterials) {
  const char* src =
      "import transforms;\n"
      "let red = material(color: vec3(1, 0, 0));\n"
      "let blue = material(color: vec3(0, 0, 1));\n"
      "let balls = [paint(x^2 + y^2 + z^2 - 0.25, red), paint(x^2 + y^2 + z^2 - 0.25, blue)];\n"
      "scene main = union(translate(balls[i], vec3(2 * i, 0, 0)) for i in 0..2);\n"
      "scene both = intersection([x - 1, -x - 1, y - 1]);";
  Lowered l = lower_text(src);
  ASSERT_TRUE(l.ok()) << describe(*l.checked);
  At a = eval_at(l, 0, 0, 0);
  EXPECT_DOUBLE_EQ(a.field, -0.25);
  EXPECT_EQ(a.material, material_id(l, "red"));
  At b = eval_at(l, 2, 0.1, 0);
  EXPECT_DOUBLE_EQ(b.field, 0.01 - 0.25);
  EXPECT_EQ(b.material, material_id(l, "blue"));
  EXPECT_DOUBLE_EQ(eval_at(l, 0.5, 3, 0, 0, "both").field, 2);
}

TEST(LowerArrays, FoldsOverManyElements) {
  // 1000 terms, pairwise: the value is the sum.
  EXPECT_NEAR(field_at("scene main = x + sum(i for i in 0..1000);", 0, 0, 0), 999 * 1000 / 2, 1e-9);
  EXPECT_DOUBLE_EQ(field_at("scene main = union(x - i for i in 0..37);", 40, 0, 0), 40 - 36);
}

struct LowerError {
  const char* name;
  const char* source;
  const char* kind;
  std::uint32_t line, col;
  const char* word;
};
void PrintTo(const LowerError& c, std::ostream* os) { *os << c.name; }

class ArrayError : public ::testing::TestWithParam<LowerError> {};

// One located error, at sema or lowering, never a crash or a hang.
TEST_P(ArrayError, IsOneLocatedError) {
  const LowerError& c = GetParam();
  expect_one_located_error(lower_text(c.source), c.kind, c.line, c.col, c.word);
}

const LowerError kErrors[] = {
    {"index_past_end", "let a = [1, 2];\nscene main = x + a[2];", "index-out-of-range", 2, 20, "out of range"},
    {"index_negative", "let a = [1, 2];\nscene main = x + a[-1];", "index-out-of-range", 2, 20, "out of range"},
    {"index_fraction", "let a = [1, 2];\nscene main = x + a[0.5];", "index-out-of-range", 2, 20, "integer"},
    {"index_in_function", "fn f(a: num[], i: num) = a[i];\nscene main = x + f([1], 3);", "index-out-of-range", 1, 28,
     "out of range"},
    {"index_by_point", "let a = [1, 2];\nscene main = a[x];", "not-constant", 2, 16, "point"},
    {"index_by_param", "param k = 0 in [0, 1];\nlet a = [1, 2];\nscene main = x + a[k];", "not-constant", 3, 20, "param"},
    {"index_through_fn_by_point", "fn f(a: num[], i: num) = a[i];\nscene main = f([1], x);", "not-constant", 1, 28,
     "constant"},
    {"hyperfun_x1", "scene main = x[1];", "type-mismatch", 1, 14, "x, y, z"},
    {"range_param", "param n = 3 in [1, 5];\nscene main = sum(x for i in 0..n);", "not-constant", 2, 32, "param"},
    {"range_point", "scene main = sum(x for i in 0..y);", "not-constant", 1, 32, "point"},
    {"range_fraction", "scene main = sum(x for i in 0..2.5);", "invalid-range", 1, 32, "integer"},
    {"range_fraction_in_fn", "fn f(v: num[]) = sum(v[3 * k] for k in 0..len(v) / 3);\nscene main = x + f([1, 2]);",
     "invalid-range", 1, 43, "integer"},
    {"range_huge", "scene main = sum(x for i in 0..1e18);", "unroll-limit", 1, 20, "65536"},
    {"range_inf_like", "scene main = sum(x for i in 0..1e300);", "invalid-range", 1, 32, "about 1e+300"},
    {"nested_multiply", "scene main = sum(x for i in 0..1000 for j in 0..1000);", "unroll-limit", 1, 37, "65536"},
    {"nested_through_fn",
     "fn row(k: num) -> num = sum(x for j in 0..k);\nscene main = sum(row(1000) for i in 0..1000);", "unroll-limit", 1,
     31, "65536"},
    {"empty_union", "scene main = union(x - i for i in 0..0);", "empty-fold", 1, 20, "empty"},
    {"for_over_num", "scene main = sum(x for i in 3);", "type-mismatch", 1, 29, "range"},
    {"array_of_bools", "scene main = x + len([x < 1]);", "invalid-condition", 1, 23, "condition"},
    {"mixed_elements", "scene main = x + len([1, vec2(1)]);", "type-mismatch", 1, 26, "vec2"},
    {"array_in_if", "scene main = x + len(if x < 0 then [1] else [2]);", "type-mismatch", 1, 36, "array"},
    {"array_as_num", "scene main = x + [1, 2];", "type-mismatch", 1, 18, "num[]"},
    {"union_of_vectors", "scene main = union([vec2(1), vec2(2)]);", "type-mismatch", 1, 20, "vec2[]"},
    {"sum_of_num", "scene main = sum(x);", "type-mismatch", 1, 18, "array"},
    {"array_param_type", "fn f(a: num[]) = a[0];\nscene main = x + f(1);", "type-mismatch", 2, 20, "num[]"},
    {"loop_var_reserved", "scene main = sum(x for p in 0..2);", "reserved-name", 1, 24, "'p'"},
};

INSTANTIATE_TEST_SUITE_P(Arrays, ArrayError, ::testing::ValuesIn(kErrors),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(ArraySyntax, ParseErrors) {
  struct Case {
    const char* source;
    const char* kind;
    const char* word;
  } cases[] = {
      {"scene main = x + len([]);", "expected-expression", "at least one"},
      {"fn f(a: bool[]) = 1;\nscene main = x;", "expected-type", "no arrays of bool"},
      {"scene main = if x = 1 then x else y;", "expected-token", "'=='"},
      {"scene main = sum(x for i 0..2);", "expected-token", "'in'"},
      {"scene main = sum(x, x for i in 0..2);", "expected-token", "only argument"},
  };
  for (const Case& c : cases) {
    auto checked = check_text(c.source);
    auto diags = located(*checked);
    ASSERT_FALSE(diags.empty()) << c.source;
    EXPECT_EQ(diags[0].kind, c.kind) << c.source << "\n" << describe(*checked);
    EXPECT_NE(diags[0].message.find(c.word), std::string::npos) << c.source << "\n" << describe(*checked);
  }
}

TEST(HyperFunHints, UnknownNamesSayWhatToWrite) {
  struct Case {
    const char* source;
    const char* word;
  } cases[] = {
      {"scene main = sphere(r: 1);", "add 'import primitives;'"},
      {"scene main = translate(x, vec3(1));", "add 'import transforms;'"},
      {"scene main = hfSphere(x, vec3(0), 1);", "'sphere' here, with 'import primitives;'"},
      {"scene main = hfCylinderX(x, vec3(0), 1);", "'cylinder_x'"},
      {"scene main = hfEllCylZ(x, vec3(0), 1, 2);", "'ellcylinder_z'"},
      {"scene main = hfConvCurve(x, vec3(0), 1);", "'conv_curve'"},
      {"scene main = hfTwistY(x);", "'twist_y' here, with 'import transforms;'"},
      {"scene main = hfDUni(x, y, 0.2, 0.3);", "'sardef_union' here, with 'import operators;'"},
      {"scene main = hfConvArc(x, vec3(0), 1);", "'conv_arc'"},
      {"scene main = hfSawtooth(x, 4, 1, 1);", "'sawtooth'"},
      {"import primitives;\nscene main = sphre(1);", "did you mean 'sphere'?"},
  };
  for (const Case& c : cases) {
    auto checked = check_text(c.source);
    auto diags = located(*checked);
    ASSERT_EQ(diags.size(), 1u) << c.source << "\n" << describe(*checked);
    EXPECT_EQ(diags[0].kind, "unknown-name") << describe(*checked);
    EXPECT_NE(diags[0].message.find(c.word), std::string::npos) << c.source << "\n" << describe(*checked);
  }
}

}  // namespace
}  // namespace csg::test
