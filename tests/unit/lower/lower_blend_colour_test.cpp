// Every stdlib blend keeps its operands' materials (docs/stdlib.md,
// "operators"): the colour is a's + (b's - a's) w with the blend's own weight
// w of b, the material id a's where w < 1/2, each operand's own in its part,
// and the field is the same as the blend of unpainted shapes.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tests/unit/lower/lower_helpers.hpp"

namespace csg::test {
namespace {

using P = std::array<double, 3>;

// The weight the stdlib's paint_weight gives: 1/2 at a tie, else linear in
// fa - fb over [-width, width], clamped.
double pw(double fa, double fb, double width) {
  return fa == fb ? 0.5 : std::clamp(0.5 + 0.5 * (fa - fb) / width, 0.0, 1.0);
}
double logistic(double u, double k) { return 1 / (1 + std::exp(-k * u)); }

struct Case {
  const char* name;
  const char* expr;  // A and B stand for the operands
  std::function<double(double fa, double fb, double x)> weight;
  std::optional<P> in_a, in_b;  // points of a's part and of b's part
  std::optional<P> mid;         // a point of the blend region
  double far_tol;               // how close to a's or b's colour the parts are
};

// a: the unit sphere (gold), b: the half-space x < 0.5 (ruby).
const P kUnionA{0.9, 0, 0}, kUnionB{-3, 0, 0}, kJoint{0.45, 0.85, 0};
const P kInterA{-1.5, 0, 0}, kInterB{0.7, 0, 0};

std::vector<Case> cases() {
  const double hk = 1e-4;  // hyperbolic k: a thin fillet, so the parts are close to pure
  auto hyper = [hk](double fa, double fb) { return std::sqrt((fa - fb) * (fa - fb) + 4 * hk); };
  auto rel = [](double fa, double fb) { return std::abs(fa) + std::abs(fb); };
  return {
      {"lerp_mid", "lerp(A, B, 0.3)", [](double, double, double) { return 0.3; }, {}, {}, kJoint, 0},
      {"lerp_low", "lerp(A, B, -0.5)", [](double, double, double) { return 0.0; }, kUnionA, {}, {}, 0},
      {"lerp_high", "lerp(A, B, 1.5)", [](double, double, double) { return 1.0; }, {}, kUnionA, {}, 0},
      {"sigmoid_blend", "sigmoid_blend(A, B, x, k: 4)", [](double, double, double x) { return logistic(x, 4); },
       P{-3, 0, 0}, P{3, 0, 0}, P{0.1, 0, 0}, 1e-4},
      {"gaussian_blend", "gaussian_blend(A, B, k: 20)",
       [](double fa, double fb, double) { return logistic(fa - fb, 20); }, kUnionA, kUnionB, kJoint, 1e-4},
      {"hyperbolic_union", "hyperbolic_union(A, B, k: 0.0001)",
       [=](double fa, double fb, double) { return pw(fa, fb, hyper(fa, fb)); }, kUnionA, kUnionB, kJoint, 1e-3},
      {"hyperbolic_intersection", "hyperbolic_intersection(A, B, k: 0.0001)",
       [=](double fa, double fb, double) { return pw(-fa, -fb, hyper(fa, fb)); }, kInterA, kInterB, kJoint, 1e-3},
      {"superelliptic_union", "superelliptic_union(A, B, r: 0.3)",
       [](double fa, double fb, double) { return pw(fa, fb, 0.3); }, kUnionA, kUnionB, kJoint, 0},
      {"superelliptic_intersection", "superelliptic_intersection(A, B, r: 0.3)",
       [](double fa, double fb, double) { return pw(-fa, -fb, 0.3); }, kInterA, kInterB, kJoint, 0},
      {"fillet_union", "fillet_union(A, B, r: 0.3)", [](double fa, double fb, double) { return pw(fa, fb, 0.3); },
       kUnionA, kUnionB, kJoint, 0},
      {"fillet_intersection", "fillet_intersection(A, B, r: 0.3)",
       [](double fa, double fb, double) { return pw(fb, fa, 0.3); }, kInterA, kInterB, kJoint, 0},
      {"r_union", "r_union(A, B)", [=](double fa, double fb, double) { return pw(fa, fb, rel(fa, fb)); }, kUnionA,
       kUnionB, kJoint, 0},
      {"r_intersection", "r_intersection(A, B, alpha: 0.5)",
       [=](double fa, double fb, double) { return pw(-fa, -fb, rel(fa, fb)); }, kInterA, kInterB, kJoint, 0},
      {"r_difference", "r_difference(A, B)", [=](double fa, double fb, double) { return pw(-fa, fb, rel(fa, fb)); },
       P{1.5, 0, 0}, P{0, 0, 0}, kUnionA, 0},
      {"sardef_union", "sardef_union(A, B)", [](double fa, double fb, double) { return pw(fa, fb, 0.2); }, kUnionA,
       kUnionB, kJoint, 0},
      {"sardef_intersection", "sardef_intersection(A, B)",
       [](double fa, double fb, double) { return pw(fb, fa, 0.2); }, kInterA, kInterB, kJoint, 0},
      {"sardef_difference", "sardef_difference(A, B)", [](double fa, double fb, double) { return pw(-fb, fa, 0.2); },
       P{1.5, 0, 0}, P{0, 0, 0}, kJoint, 0},
      {"blend_union", "blend_union(A, B)", [=](double fa, double fb, double) { return pw(fa, fb, rel(fa, fb)); },
       kUnionA, kUnionB, kJoint, 0},
      {"blend_union_scaled", "blend_union(A, B, a0: 0.3, a1: 2, a2: 0.5)",
       [=](double fa, double fb, double) { return pw(fa / 2, fb / 0.5, rel(fa / 2, fb / 0.5)); }, kUnionA, kUnionB,
       kJoint, 0},
      {"blend_intersection", "blend_intersection(A, B, a0: -0.2)",
       [=](double fa, double fb, double) { return pw(-fa, -fb, rel(fa, fb)); }, kInterA, kInterB, kJoint, 0},
  };
}

std::string substitute(std::string expr, const std::string& a, const std::string& b) {
  std::string out;
  for (char c : expr) out += c == 'A' ? a : c == 'B' ? b : std::string(1, c);
  return out;
}

// Each case twice: painted (gold a, ruby b) and plain, for the field check.
std::string program() {
  std::string text = "import primitives;\nimport operators;\nimport materials;\n";
  for (const Case& c : cases()) {
    text += std::string("scene ") + c.name + " = " +
            substitute(c.expr, "paint(sphere(), gold)", "paint(shape { x - 0.5 }, ruby)") + ";\n";
    text += std::string("scene ") + c.name + "_plain = " + substitute(c.expr, "sphere()", "shape { x - 0.5 }") + ";\n";
  }
  return text;
}

struct Rgbs {
  std::array<double, 4> v{};
};
Rgbs colour_at(const Lowered& l, const ir::Function& fn, const P& p) {
  Rgbs out;
  const std::vector<double> ps = ir::default_params(*l.module);
  for (std::size_t k = 0; k < 4; ++k)
    out.v[k] = ir::eval_point<double>(ir::colour_function(fn, k), p[0], p[1], p[2], 0.0, ps).field;
  return out;
}

class BlendColour : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { lowered_ = new Lowered(lower_text(program())); }
  static void TearDownTestSuite() { delete lowered_; }
  static const Lowered& l() { return *lowered_; }
  static Rgbs mix(double w) {
    const auto& gold = l().module->materials[static_cast<std::size_t>(material_id(l(), "gold"))];
    const auto& ruby = l().module->materials[static_cast<std::size_t>(material_id(l(), "ruby"))];
    Rgbs out;
    for (std::size_t c = 0; c < 3; ++c) out.v[c] = gold.color[c] + (ruby.color[c] - gold.color[c]) * w;
    out.v[3] = gold.specular + (ruby.specular - gold.specular) * w;
    return out;
  }
  static inline Lowered* lowered_ = nullptr;
};

double fa_at(const P& p) { return p[0] * p[0] + p[1] * p[1] + p[2] * p[2] - 1; }
double fb_at(const P& p) { return p[0] - 0.5; }

const std::vector<P> kGrid = [] {
  std::vector<P> ps;
  for (double x = -1.6; x <= 1.6; x += 0.4)
    for (double y = -1.2; y <= 1.2; y += 0.3) ps.push_back({x, y, 0.1 * x - 0.05});
  ps.push_back(kJoint);
  ps.push_back({0.5, std::sqrt(0.75), 0});  // a tie: fa = fb = 0
  return ps;
}();

TEST_F(BlendColour, ColourFollowsEachBlendsWeight) {
  ASSERT_TRUE(l().ok()) << describe(*l().checked);
  const double gold = material_id(l(), "gold"), ruby = material_id(l(), "ruby");
  for (const Case& c : cases()) {
    const ir::Function& fn = l().scene(c.name);
    ASSERT_TRUE(fn.colour.has_value()) << c.name;
    for (const P& p : kGrid) {
      const double w = c.weight(fa_at(p), fb_at(p), p[0]);
      const Rgbs got = colour_at(l(), fn, p), want = mix(w);
      for (std::size_t k = 0; k < 4; ++k)
        EXPECT_NEAR(got.v[k], want.v[k], 1e-12) << c.name << " at " << p[0] << "," << p[1] << " channel " << k;
      EXPECT_EQ(eval_at(l(), p[0], p[1], p[2], 0, c.name).material, w < 0.5 ? gold : ruby) << c.name;
    }
  }
}

TEST_F(BlendColour, EachPartKeepsItsOperandsMaterialAndTheJointMixes) {
  ASSERT_TRUE(l().ok());
  const double gold = material_id(l(), "gold"), ruby = material_id(l(), "ruby");
  auto expect_near_mix = [&](const Case& c, const P& p, double w, const char* where) {
    const Rgbs got = colour_at(l(), l().scene(c.name), p), want = mix(w);
    for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(got.v[k], want.v[k], c.far_tol) << c.name << " " << where;
  };
  for (const Case& c : cases()) {
    if (c.in_a) {
      expect_near_mix(c, *c.in_a, 0, "a's part");
      EXPECT_EQ(eval_at(l(), (*c.in_a)[0], (*c.in_a)[1], (*c.in_a)[2], 0, c.name).material, gold) << c.name;
    }
    if (c.in_b) {
      expect_near_mix(c, *c.in_b, 1, "b's part");
      EXPECT_EQ(eval_at(l(), (*c.in_b)[0], (*c.in_b)[1], (*c.in_b)[2], 0, c.name).material, ruby) << c.name;
    }
    if (c.mid) {
      const double w = c.weight(fa_at(*c.mid), fb_at(*c.mid), (*c.mid)[0]);
      EXPECT_GT(w, 0.05) << c.name;
      EXPECT_LT(w, 0.95) << c.name;
    }
  }
}

TEST_F(BlendColour, FieldIsTheUnpaintedBlends) {
  ASSERT_TRUE(l().ok());
  for (const Case& c : cases()) {
    const std::string plain = std::string(c.name) + "_plain";
    EXPECT_FALSE(l().scene(plain).colour.has_value()) << plain;
    for (const P& p : kGrid)
      EXPECT_EQ(eval_at(l(), p[0], p[1], p[2], 0, c.name).field, eval_at(l(), p[0], p[1], p[2], 0, plain).field)
          << c.name;
  }
}

}  // namespace
}  // namespace csg::test
