#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>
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

// Numbers equal or close: pown merging rounds differently, and mod/sin/floor
// downstream can amplify that.
bool close(double before, double after) {
  if (before == after) return true;
  return std::fabs(before - after) <= 1e-6 * std::fmax(std::fabs(before), std::fabs(after));
}

// True when the original evaluation at this point went through one of the
// refinements the pass contract allows (docs/ir.md): pow with an integer
// exponent on its NaN domain (pown defines it), or inf - inf or NaN - NaN
// (a - a -> 0, also once cse has made two equal operands one).
// Only there may the value after differ from the value before.
bool refinable(const ir::PointEvaluator<double>& f) {
  const auto v = f.values();
  for (std::size_t i = 0; i < f.tape().steps.size(); ++i) {
    const ir::Tape::Step& s = f.tape().steps[i];
    if (!std::isnan(v[i])) continue;
    const double a = v[s.a], b = v[s.b];
    if (s.op == ir::Op::Pow && std::floor(b) == b && (a < 0 || a == 0)) return true;
    if (s.op == ir::Op::Sub && ((std::isinf(a) && a == b) || (std::isnan(a) && std::isnan(b)))) return true;
  }
  return false;
}

struct Tally {
  long informative = 0;  // both numbers, equal or close
  long undefined = 0;    // NaN before and after
  long refined = 0;      // an allowed refinement at that point
};

// Before and after at one point: NaN-ness must agree and numbers stay close,
// except at a point where the original went through an allowed refinement.
bool compare(double before, double after, bool may_refine, Tally& n) {
  if (std::isnan(before) && std::isnan(after)) return ++n.undefined, true;
  if (!std::isnan(before) && !std::isnan(after) && close(before, after)) return ++n.informative, true;
  if (may_refine) return ++n.refined, true;
  return false;
}

// How many operands of the original are constants the rewrite rules look for.
int rule_constant_operands(const ir::Function& fn) {
  int n = 0;
  for (const ir::Instr& in : fn.instrs) {
    for (int k = 0; k < ir::op_info(in.op).arity; ++k) {
      const ir::Instr& a = fn.instrs[in.args[k]];
      if (a.op != ir::Op::Const) continue;
      n += a.imm == 0 || a.imm == 1 || a.imm == -1 || a.imm == 2 || a.imm == 0.5;
    }
  }
  return n;
}

// The point value, evaluated in long double (closer to the real value than
// either double evaluation), lies in the box.
bool holds(ia::Interval<double> r, long double v, long double rel_slack = 0) {
  if (!std::isfinite(v)) return true;  // undefined (or 1/0): no real value to enclose
  const long double slack = rel_slack * std::fabs(v);
  return !r.is_empty() && static_cast<long double>(r.lo) - slack <= v && v <= static_cast<long double>(r.hi) + slack;
}

// const_fold folds in double: a fold of an inexact op is a point that need
// not hold the real value (floor(1 / 0.001) folds to 1000; the real value for
// the double 0.001 is 999.99... and its floor 999). Until constants are
// enclosures, the result's enclosure is held to the original's double point
// value (within the rounding of pown merging), and the misses of the long
// double value are counted, not failed.
constexpr long double kMergeSlack = 1e-12L;

// The number-valued instructions that compute something (not inputs or
// constants): each becomes the field of one variant, so no rewrite hides in
// dead code or under an op that drops a sign.
std::vector<ir::ValueId> computed_numbers(const ir::Function& fn) {
  std::vector<ir::ValueId> out;
  for (std::size_t i = 0; i < fn.instrs.size(); ++i) {
    const ir::OpInfo& info = ir::op_info(fn.instrs[i].op);
    if (info.result == ir::ValueType::F && info.arity > 0) out.push_back(static_cast<ir::ValueId>(i));
  }
  return out;
}

TEST(Pipeline, PreservesPointValuesAndEnclosuresOnRandomDags) {
  using I = ia::Interval<double>;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-3, 3), unit(0, 1);
  int shrunk = 0, rule_operands = 0;
  Tally n;
  long total = 0, boxes_checked = 0, fold_misses = 0, variants = 0;
  constexpr int kSeeds = 300, kPoints = 8;
  for (std::uint32_t seed = 1; seed <= kSeeds; ++seed) {
    const ir::Module base = ir::test::random_module(seed, {.size = 30, .rule_constant_percent = 35});
    rule_operands += rule_constant_operands(base.scenes[0]);
    for (const ir::ValueId field : computed_numbers(base.scenes[0])) {
      ir::Module before = base;
      before.scenes[0].field = field;
      ir::Module after_m = before;
      run_pipeline(after_m, {});
      ++variants;
      shrunk += after_m.scenes[0].instrs.size() < before.scenes[0].instrs.size();
      const auto params = ir::default_params(before);
      const ir::Function &fb = before.scenes[0], &fa = after_m.scenes[0];
      ir::PointEvaluator<double> f(fb), g(fa);
      const auto context = [&] {
        return "seed " + std::to_string(seed) + " field %" + std::to_string(field) + "\nbefore:\n" +
               ir::print_module(before) + "after:\n" + ir::print_module(after_m);
      };
      for (int k = 0; k < kPoints; ++k) {
        const double x = u(rng), y = u(rng), z = u(rng), t = u(rng);
        const auto a = f.eval(x, y, z, t, params), b = g.eval(x, y, z, t, params);
        const bool may_refine = refinable(f);
        total += 2;
        ASSERT_TRUE(compare(a.field, b.field, may_refine, n) && compare(a.material, b.material, may_refine, n))
            << "at " << x << "," << y << "," << z << "," << t << ": field " << a.field << " -> " << b.field
            << ", material " << a.material << " -> " << b.material << "\n" << context();
      }
      // Enclosures before and after the passes hold the long double point
      // values of the original (and of the result) over random boxes.
      ir::BoxEvaluator<double> fbox(fb), gbox(fa);
      ir::PointEvaluator<long double> fl(fb), gl(fa);
      for (int k = 0; k < 2; ++k) {
        double lo[4], hi[4];
        const double w = std::pow(10.0, -3.0 * unit(rng)) * 6;
        for (int c = 0; c < 4; ++c) {
          lo[c] = -3 + unit(rng) * (6 - w);
          hi[c] = lo[c] + w;
        }
        const I bx = I::of(lo[0], hi[0]), by = I::of(lo[1], hi[1]), bz = I::of(lo[2], hi[2]),
                bt = I::of(lo[3], hi[3]);
        const I rb = fbox.eval(bx, by, bz, bt, params), ra = gbox.eval(bx, by, bz, bt, params);
        for (int s = 0; s < 4; ++s) {
          long double p[4];
          for (int c = 0; c < 4; ++c) p[c] = s < 2 ? (s == 0 ? lo[c] : hi[c]) : lo[c] + unit(rng) * (hi[c] - lo[c]);
          const long double vb = fl.eval(p[0], p[1], p[2], p[3], params).field;
          const long double va = gl.eval(p[0], p[1], p[2], p[3], params).field;
          const bool real_b = ir::test::stayed_real(fl), real_a = ir::test::stayed_real(gl);
          if (!real_b && !real_a) continue;
          ++boxes_checked;
          const double vd = f.eval(static_cast<double>(p[0]), static_cast<double>(p[1]), static_cast<double>(p[2]),
                                   static_cast<double>(p[3]), params).field;
          fold_misses += real_b && !holds(ra, vb);
          ASSERT_TRUE(!real_b || (holds(rb, vb) && holds(ra, vd, kMergeSlack)))
              << "box " << k << " point " << static_cast<double>(p[0]) << "," << static_cast<double>(p[1]) << ","
              << static_cast<double>(p[2]) << "," << static_cast<double>(p[3]) << ": value before "
              << static_cast<double>(vb) << " (double " << vd << "); enclosure before [" << rb.lo << ", " << rb.hi
              << "], after [" << ra.lo << ", " << ra.hi << "]\n" << context();
          ASSERT_TRUE(!real_a || holds(ra, va))
              << "box " << k << " point " << static_cast<double>(p[0]) << "," << static_cast<double>(p[1]) << ","
              << static_cast<double>(p[2]) << "," << static_cast<double>(p[3]) << ": value after "
              << static_cast<double>(va) << "; enclosure after [" << ra.lo << ", " << ra.hi << "]\n" << context();
        }
      }
    }
  }
  std::printf("pipeline on %d DAGs (%ld fields): %d rule-constant operands; of %ld comparisons %ld informative, "
              "%ld undefined, %ld refined; %ld box samples, %ld where the result's enclosure misses the original's "
              "long double value (folded constants)\n",
              kSeeds, variants, rule_operands, total, n.informative, n.undefined, n.refined, boxes_checked,
              fold_misses);
  EXPECT_EQ(n.informative + n.undefined + n.refined, total);
  EXPECT_GE(n.informative, total * 85 / 100);
  EXPECT_LE(n.refined, total * 2 / 100);
  EXPECT_GE(rule_operands, 2 * kSeeds);
  EXPECT_GE(variants, 15 * kSeeds);
  EXPECT_GT(shrunk, variants * 8 / 10);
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
