#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "compiler/ir/interpreter.hpp"
#include "compiler/ir/printer.hpp"
#include "compiler/ir/verifier.hpp"
#include "compiler/passes/passes.hpp"
#include "compiler/passes/pipeline.hpp"
#include "compiler/support/internal_error.hpp"
#include "tests/unit/ir/ir_test_util.hpp"

namespace csg::passes {
namespace {

using ir::test::parse_ok;

// A module with one scene whose body is `body` (instr lines, field, material).
ir::Module scene(const std::string& body) {
  return parse_ok("csgir 1\nparam p = 1 in [0, 2]\nmaterial 0 \"d\" color(0, 0, 0) specular 0 shininess 0 "
                  "reflect 0 transparency 0\nscene s {\n" + body + "}\n");
}

// The instruction lines of the scene after `pass`.
std::string after(bool (*pass)(ir::Function&), const std::string& body, bool expect_change = true) {
  ir::Module m = scene(body);
  EXPECT_EQ(pass(m.scenes[0]), expect_change) << body;
  EXPECT_TRUE(ir::verify_module(m).empty()) << ir::print_module(m);
  EXPECT_FALSE(pass(m.scenes[0])) << "second run changed: " << ir::print_module(m);
  std::string out = ir::print_module(m);
  return out.substr(out.find('{') + 2);
}

TEST(Dce, DropsDeadAndRenumbers) {
  EXPECT_EQ(after(dce, "  %0 = x\n  %1 = y\n  %2 = sqr %1\n  %3 = const 0\n  field %2\n  material %3\n"),
            "  %0 = y\n  %1 = sqr %0\n  %2 = const 0\n  field %1\n  material %2\n}\n");
  after(dce, "  %0 = x\n  field %0\n  material %0\n", false);
}

TEST(Cse, SharesDuplicatesAndOrdersCommutativeOperands) {
  EXPECT_EQ(after(cse, "  %0 = x\n  %1 = y\n  %2 = add %1, %0\n  %3 = add %0, %1\n  %4 = mul %2, %3\n"
                       "  %5 = const 0\n  field %4\n  material %5\n"),
            "  %0 = x\n  %1 = y\n  %2 = add %0, %1\n  %3 = mul %2, %2\n  %4 = const 0\n  field %3\n  material %4\n}\n");
  // min is not commutative at ties (-0 vs +0): kept apart.
  const std::string out = after(cse, "  %0 = x\n  %1 = y\n  %2 = min %1, %0\n  %3 = min %0, %1\n  %4 = sub %2, %3\n"
                                     "  %5 = const 0\n  %6 = const 0\n  field %4\n  material %6\n");
  EXPECT_NE(out.find("min %1, %0"), std::string::npos) << out;
  EXPECT_NE(out.find("min %0, %1"), std::string::npos) << out;
  // 0 and -0 are different constants.
  const std::string z = after(cse, "  %0 = const 0\n  %1 = const -0\n  %2 = add %0, %1\n  %3 = const 0\n  field %2\n  material %3\n");
  EXPECT_NE(z.find("const -0"), std::string::npos) << z;
}

TEST(ConstFold, FoldsButNeverToNaN) {
  EXPECT_EQ(after(const_fold, "  %0 = const 2\n  %1 = const 3\n  %2 = mul %0, %1\n  %3 = sqrt %2\n"
                              "  %4 = const 0\n  field %3\n  material %4\n"),
            "  %0 = const 2.449489742783178 [2.449489742783178, 2.4494897427831783]\n  %1 = const 0\n"
            "  field %0\n  material %1\n}\n");
  const std::string nan = after(const_fold, "  %0 = const -1\n  %1 = sqrt %0\n  %2 = const 0\n  field %1\n  material %2\n", false);
  EXPECT_NE(nan.find("sqrt %0"), std::string::npos);
  const std::string inf = after(const_fold, "  %0 = const inf\n  %1 = const 0\n  %2 = mul %0, %1\n  field %2\n  material %1\n", false);
  EXPECT_NE(inf.find("mul"), std::string::npos);
}

// Constants denote reals: an exact result stays a point, an inexact one
// becomes its enclosure, and an undecided comparison keeps the select.
TEST(ConstFold, FoldsToEnclosuresOfTheRealResult) {
  EXPECT_EQ(after(const_fold, "  %0 = const 0.25\n  %1 = const 3\n  %2 = mul %0, %1\n  %3 = const 0\n  field %2\n  material %3\n"),
            "  %0 = const 0.75\n  %1 = const 0\n  field %0\n  material %1\n}\n");
  EXPECT_EQ(after(const_fold, "  %0 = const 1\n  %1 = const 3\n  %2 = div %0, %1\n  %3 = const 0\n  field %2\n  material %3\n"),
            "  %0 = const 0.3333333333333333 [0.3333333333333333, 0.33333333333333337]\n  %1 = const 0\n"
            "  field %0\n  material %1\n}\n");
  const std::string tiny = "  %0 = x\n  %1 = const 1\n  %2 = const 1e-20 [1e-20, 1.0000000000000001e-20]\n";
  EXPECT_EQ(after(const_fold, tiny + "  %3 = add %1, %2\n  %4 = gt %3, %1\n  %5 = select %4, %0, %1\n"
                                     "  %6 = const 0\n  field %5\n  material %6\n"),
            "  %0 = x\n  %1 = const 1\n  %2 = const 1 [1, 1.0000000000000002]\n  %3 = gt %2, %1\n"
            "  %4 = select %3, %0, %1\n  %5 = const 0\n  field %4\n  material %5\n}\n");
  // A decided comparison of enclosures still folds.
  EXPECT_EQ(after(const_fold, tiny + "  %3 = lt %2, %1\n  %4 = select %3, %0, %1\n  %5 = const 0\n  field %4\n  material %5\n"),
            "  %0 = x\n  %1 = const 0\n  field %0\n  material %1\n}\n");
}

TEST(ConstFold, ConditionsAndSelects) {
  EXPECT_EQ(after(const_fold, "  %0 = x\n  %1 = y\n  %2 = const 1\n  %3 = const 2\n  %4 = lt %2, %3\n"
                              "  %5 = select %4, %0, %1\n  %6 = const 0\n  field %5\n  material %6\n"),
            "  %0 = x\n  %1 = const 0\n  field %0\n  material %1\n}\n");
  // and(true, c) = c, or(true, c) = true
  EXPECT_EQ(after(const_fold, "  %0 = x\n  %1 = y\n  %2 = lt %0, %1\n  %3 = bconst 1\n  %4 = and %3, %2\n"
                              "  %5 = or %4, %3\n  %6 = not %5\n  %7 = select %6, %0, %1\n  %8 = const 0\n"
                              "  field %7\n  material %8\n"),
            "  %0 = y\n  %1 = const 0\n  field %0\n  material %1\n}\n");
}

struct Rule { const char* body; const char* want; const char* not_want; };

TEST(Simplify, Rules) {
  const Rule rules[] = {
      {"  %0 = x\n  %1 = const 1\n  %2 = mul %0, %1\n  field %2\n", "field %0", "mul"},
      {"  %0 = x\n  %1 = const 1\n  %2 = div %0, %1\n  field %2\n", "field %0", "div"},
      {"  %0 = x\n  %1 = const 0\n  %2 = sub %0, %1\n  field %2\n", "field %0", "sub"},
      {"  %0 = x\n  %1 = const -0\n  %2 = add %0, %1\n  field %2\n", "field %0", "add"},
      {"  %0 = x\n  %1 = const 0\n  %2 = add %0, %1\n  field %2\n", "add", nullptr},        // x may be -0
      {"  %0 = x\n  %1 = abs %0\n  %2 = const 0\n  %3 = add %1, %2\n  field %3\n", "field %1", "add"},
      {"  %0 = x\n  %1 = const 0\n  %2 = mul %0, %1\n  field %2\n", "mul", nullptr},        // x*0 kept
      {"  %0 = x\n  %1 = neg %0\n  %2 = neg %1\n  field %2\n", "field %0", "neg"},
      {"  %0 = x\n  %1 = pown %0, 1\n  field %1\n", "field %0", "pown"},
      {"  %0 = x\n  %1 = pown %0, 0\n  field %1\n", "const 1", "pown"},
      {"  %0 = x\n  %1 = pown %0, 2\n  field %1\n", "sqr %0", "pown"},
      {"  %0 = x\n  %1 = pown %0, -1\n  field %1\n", "recip %0", "pown"},
      {"  %0 = x\n  %1 = const 3\n  %2 = pow %0, %1\n  field %2\n", "pow %0, %1", "pown"},  // odd c: x may be -0
      {"  %0 = x\n  %1 = const 0.5\n  %2 = pow %0, %1\n  field %2\n", "pow", "pown"},
      {"  %0 = x\n  %1 = sqr %0\n  %2 = pown %1, 3\n  field %2\n", "pown %0, 6", "sqr"},
      {"  %0 = x\n  %1 = pown %0, 3\n  %2 = pown %1, -5\n  field %2\n", "pown %0, -15", nullptr},
      {"  %0 = x\n  %1 = neg %0\n  %2 = sqr %1\n  field %2\n", "sqr %0", "neg"},
      {"  %0 = x\n  %1 = neg %0\n  %2 = abs %1\n  field %2\n", "abs %0", "neg"},
      {"  %0 = x\n  %1 = min %0, %0\n  field %1\n", "field %0", "min"},
      {"  %0 = x\n  %1 = sub %0, %0\n  field %1\n", "const 0", "sub"},
      {"  %0 = x\n  %1 = y\n  %2 = lt %0, %1\n  %3 = select %2, %0, %0\n  field %3\n", "field %0", "select"},
      {"  %0 = x\n  %1 = y\n  %2 = lt %0, %1\n  %3 = not %2\n  %4 = select %3, %0, %1\n  field %4\n",
       "select %2, %1, %0", "not"},
      {"  %0 = x\n  %1 = y\n  %2 = neg %1\n  %3 = add %0, %2\n  field %3\n", "sub %0, %1", "add"},
      {"  %0 = x\n  %1 = mul %0, %0\n  field %1\n", "sqr %0", "mul"},
  };
  for (const Rule& r : rules) {
    // The material is the first value: a number, always present.
    const std::string body = std::string(r.body) + "  material %0\n";
    ir::Module m = scene(body);
    simplify(m.scenes[0]);
    const std::string out = ir::print_module(m);
    EXPECT_TRUE(ir::verify_module(m).empty()) << out;
    EXPECT_NE(out.find(r.want), std::string::npos) << r.body << "\ngot:\n" << out;
    if (r.not_want) {
      EXPECT_EQ(out.find(r.not_want, out.find('{')), std::string::npos) << r.body << "\ngot:\n" << out;
    }
  }
}

// Equal, both NaN, NaN refined into a number, or close: pown merging rounds
// differently, and mod/sin/floor downstream can amplify that.
bool preserved(double before, double after) {
  if (std::isnan(before)) return true;
  if (before == after) return true;
  return std::fabs(before - after) <= 1e-6 * std::fmax(std::fabs(before), std::fabs(after));
}

TEST(Pipeline, PreservesPointValuesOnRandomDags) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-3, 3);
  int shrunk = 0;
  for (std::uint32_t seed = 1; seed <= 300; ++seed) {
    const ir::Module before = ir::test::random_module(seed, {.size = 30});
    ir::Module after_m = before;
    run_pipeline(after_m, {});
    shrunk += after_m.scenes[0].instrs.size() < before.scenes[0].instrs.size();
    const auto params = ir::default_params(before);
    ir::PointEvaluator<double> f(before.scenes[0]), g(after_m.scenes[0]);
    for (int k = 0; k < 20; ++k) {
      const double x = u(rng), y = u(rng), z = u(rng), t = u(rng);
      const auto a = f.eval(x, y, z, t, params), b = g.eval(x, y, z, t, params);
      ASSERT_TRUE(preserved(a.field, b.field) && preserved(a.material, b.material))
          << "seed " << seed << " at " << x << "," << y << "," << z << ": " << a.field << " -> " << b.field
          << "\nbefore:\n" << ir::print_module(before) << "after:\n" << ir::print_module(after_m);
    }
  }
  EXPECT_GT(shrunk, 250);
}

TEST(Pipeline, DumpsAfterEachPassAndVerifies) {
  ir::Module m = scene("  %0 = x\n  %1 = const 1\n  %2 = mul %0, %1\n  %3 = const 0\n  field %2\n  material %3\n");
  ASSERT_EQ(m.scenes.size(), 1u);
  std::ostringstream dump;
  run_pipeline(m, {.verify_each = true, .dump_after_each = &dump});
  const std::string d = dump.str();
  for (const char* name : {"# after dce", "# after const_fold", "# after simplify", "# after cse"})
    EXPECT_NE(d.find(name), std::string::npos) << name;
  EXPECT_NE(d.find("csgir 1"), std::string::npos);
  ir::Module bad = m;
  bad.scenes[0].field = 77;
  EXPECT_THROW(run_pipeline(bad, {}), InternalError);
}

}  // namespace
}  // namespace csg::passes
