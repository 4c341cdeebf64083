#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "compiler/frontend/diag.hpp"
#include "compiler/ir/interpreter.hpp"
#include "compiler/ir/verifier.hpp"
#include "compiler/vm/vm_reader.hpp"

namespace csg::vm {
namespace {

struct Read {
  fe::SourceManager sources;
  fe::DiagEngine diags{sources};
  std::optional<ir::Module> module;
  explicit Read(const std::string& text, const std::string& name = "m.vm") {
    module = read_vm(sources, sources.add(name, text), diags);
  }
  std::string errors() const {
    std::ostringstream os;
    diags.print(os);
    return os.str();
  }
  double at(double x, double y = 0, double z = 0) const {
    ir::PointEvaluator<double> ev(module->scenes.at(0));
    return ev.eval(x, y, z, 0, {}).field;
  }
  ia::Interval<double> over(ia::Interval<double> x, ia::Interval<double> y) const {
    ir::BoxEvaluator<double> ev(module->scenes.at(0));
    return ev.eval(x, y, ia::Interval<double>::point(0), 0.0, {});
  }
};

TEST(VmReader, OneSceneMainOverTheUnitCube) {
  Read r("# a sphere\n_x var-x\n_y var-y\n_z var-z\nx2 square _x\ny2 square _y\nz2 square _z\n"
         "s add x2 y2\ns2 add s z2\none const 1\nout sub s2 one\n");
  ASSERT_TRUE(r.module) << r.errors();
  ASSERT_EQ(r.module->scenes.size(), 1u);
  const ir::Function& f = r.module->scenes[0];
  EXPECT_EQ(f.name, "main");
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(f.bounds_lo[a], -1);
    EXPECT_EQ(f.bounds_hi[a], 1);
  }
  ASSERT_EQ(r.module->materials.size(), 1u);
  EXPECT_TRUE(ir::verify_function(*r.module, f).empty());
  EXPECT_EQ(r.at(0.5, 0.5, 0.5), 0.75 - 1);
  EXPECT_EQ(r.at(0, 0, 0), -1);
}

TEST(VmReader, EveryOpcodeMapsToItsMeaning) {
  struct Case {
    const char* line;  // "r OPCODE a b" over a = x, b = y
    double x, y, want;
  };
  const Case cases[] = {
      {"r add a b", 1.5, 2, 3.5},      {"r sub a b", 1.5, 2, -0.5},      {"r mul a b", 1.5, 2, 3},
      {"r div a b", 3, 2, 1.5},        {"r min a b", 3, 2, 2},           {"r max a b", 3, 2, 3},
      {"r neg a", 3, 0, -3},           {"r square a", -3, 0, 9},         {"r sqrt a", 9, 0, 3},
      {"r abs a", -2.5, 0, 2.5},       {"r exp a", 0, 0, 1},             {"r ln a", 1, 0, 0},
      {"r sin a", 0, 0, 0},            {"r cos a", 0, 0, 1},             {"r atan2 a b", 1, 0, std::atan2(1.0, 0.0)},
      {"r atan2 a b", 0, -1, std::atan2(0.0, -1.0)},
  };
  for (const Case& c : cases) {
    Read r(std::string("a var-x\nb var-y\n") + c.line + "\n");
    ASSERT_TRUE(r.module) << c.line << ": " << r.errors();
    EXPECT_DOUBLE_EQ(r.at(c.x, c.y), c.want) << c.line;
  }
}

// The opcodes fidget's from_text reads beyond the first set, each one .vm
// against its formula (fidget's eval, f64) at points, and every box around
// the point encloses the point's value.
TEST(VmReader, TrigRoundingAndRecipOpcodesAgreeWithTheirFormulas) {
  struct Case {
    const char* op;
    double (*f)(double);
    std::vector<double> xs;
  };
  const Case cases[] = {
      {"floor", [](double a) { return std::floor(a); }, {-2.5, -1, -0.25, 0, 0.75, 3}},
      {"ceil", [](double a) { return std::ceil(a); }, {-2.5, -1, -0.25, 0, 0.75, 3}},
      {"round", [](double a) { return std::round(a); },
       {-2.5, -1.5, -0.5, -0.49999999999999994, 0, 0.49999999999999994, 0.5, 1.5, 2.4, 4503599627370497.0}},
      {"tan", [](double a) { return std::tan(a); }, {-1.2, -0.3, 0, 0.7, 1.5}},
      {"asin", [](double a) { return std::asin(a); }, {-1, -0.5, 0, 0.3, 1}},
      {"acos", [](double a) { return std::acos(a); }, {-1, -0.5, 0, 0.3, 1}},
      {"atan", [](double a) { return std::atan(a); }, {-50, -1, 0, 0.3, 1e6}},
      {"recip", [](double a) { return 1 / a; }, {-4, -0.5, 0.25, 3}},
  };
  using I = ia::Interval<double>;
  for (const Case& c : cases) {
    Read r(std::string("a var-x\nr ") + c.op + " a\n");
    ASSERT_TRUE(r.module) << c.op << ": " << r.errors();
    for (double x : c.xs) {
      EXPECT_DOUBLE_EQ(r.at(x), c.f(x)) << c.op << " " << x;
      const I box = r.over(I{std::nextafter(x, -1e300), std::nextafter(x, 1e300)}, I::point(0));
      EXPECT_TRUE(box.contains(c.f(x))) << c.op << " over a box around " << x;
    }
  }
  // round is Rust's: halves away from zero, and exact past 2^52 (floor(a + 0.5) is not).
  Read r("a var-x\nr round a\n");
  EXPECT_EQ(r.at(2.5), 3);
  EXPECT_EQ(r.at(-2.5), -3);
  EXPECT_EQ(r.at(0.49999999999999994), 0);
  EXPECT_EQ(r.at(4503599627370497.0), 4503599627370497.0);
  // asin, acos: outside [-1, 1] no surface at a point, nothing over a box.
  Read as("a var-x\nr asin a\n");
  EXPECT_TRUE(std::isnan(as.at(1.5)));
  EXPECT_TRUE(as.over(I{1.5, 2}, I::point(0)).is_empty());
}

// fidget's logic on floats (Context::eval): 0 is false, any other value true;
// not a = (a == 0), and a b = a if a == 0 else b, or a b = a if a != 0 else b.
TEST(VmReader, NotAndOrFollowFidgetsFloatLogic) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Read n("a var-x\nr not a\n");
  ASSERT_TRUE(n.module) << n.errors();
  EXPECT_EQ(n.at(0), 1);
  EXPECT_EQ(n.at(-0.0), 1);
  EXPECT_EQ(n.at(2.5), 0);
  EXPECT_EQ(n.at(-1e-300), 0);
  EXPECT_EQ(n.at(nan), 0);  // NaN == 0 is false in fidget too
  Read a("a var-x\nb var-y\nr and a b\n");
  ASSERT_TRUE(a.module) << a.errors();
  EXPECT_EQ(a.at(0, 7), 0);
  EXPECT_EQ(a.at(1, 7), 7);
  EXPECT_EQ(a.at(-2, 0.5), 0.5);
  EXPECT_EQ(a.at(nan, 3), 3);
  Read o("a var-x\nb var-y\nr or a b\n");
  ASSERT_TRUE(o.module) << o.errors();
  EXPECT_EQ(o.at(0, 7), 7);
  EXPECT_EQ(o.at(1, 7), 1);
  EXPECT_EQ(o.at(-2, 0.5), -2);
  EXPECT_TRUE(std::isnan(o.at(nan, 3)));
  // Over boxes: decided where the operand's box excludes 0, the hull where it holds 0.
  using I = ia::Interval<double>;
  const I both = a.over(I{1, 2}, I{5, 6});
  EXPECT_EQ(both.lo, 5);
  EXPECT_EQ(both.hi, 6);
  const I either = o.over(I{-1, 1}, I{5, 6});  // a or, where a = 0, b
  EXPECT_LE(either.lo, -1);
  EXPECT_GE(either.hi, 6);
  const I neg = n.over(I{-1, 1}, I::point(0));
  EXPECT_EQ(neg.lo, 0);
  EXPECT_EQ(neg.hi, 1);
}

// fidget: compare a b is -1, 0, 1 (a < b, a = b, a > b), NaN if either is NaN.
TEST(VmReader, CompareIsMinusOneZeroOneOrNaN) {
  Read r("a var-x\nb var-y\nr compare a b\n");
  ASSERT_TRUE(r.module) << r.errors();
  EXPECT_EQ(r.at(1, 2), -1);
  EXPECT_EQ(r.at(2, 2), 0);
  EXPECT_EQ(r.at(3, 2), 1);
  EXPECT_EQ(r.at(1e-300, 0), 1);       // a difference that stays tiny keeps its sign
  EXPECT_EQ(r.at(-1e308, 1e308), -1);  // and one that overflows
  EXPECT_EQ(r.at(std::numeric_limits<double>::infinity(), 0), 1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(r.at(nan, 0)));
  EXPECT_TRUE(std::isnan(r.at(0, nan)));
  // Over boxes: the hull of the signs, exactly where the order is decided.
  using I = ia::Interval<double>;
  EXPECT_EQ(r.over(I{1, 2}, I{3, 4}).lo, -1);
  EXPECT_EQ(r.over(I{1, 2}, I{3, 4}).hi, -1);
  EXPECT_EQ(r.over(I{1, 3}, I{2, 2}).lo, -1);
  EXPECT_EQ(r.over(I{1, 3}, I{2, 2}).hi, 1);
  EXPECT_EQ(r.over(I{2, 2}, I{2, 2}).lo, 0);
  EXPECT_EQ(r.over(I{2, 2}, I{2, 2}).hi, 0);
}

// fidget: mod is the Euclidean remainder (Rust's rem_euclid), never negative.
double rem_euclid(double a, double b) {
  const double r = std::fmod(a, b);
  return r < 0 ? r + std::fabs(b) : r;
}

TEST(VmReader, ModIsTheEuclideanRemainderForEitherSignOfB) {
  Read r("a var-x\nb var-y\nr mod a b\n");
  ASSERT_TRUE(r.module) << r.errors();
  const double pairs[][2] = {{5, 3}, {-1, 3}, {-7, 3}, {5, -3}, {-1, -3}, {-7, -3}, {0.5, 0.25}, {-0.75, -0.5}};
  for (const auto& p : pairs) EXPECT_DOUBLE_EQ(r.at(p[0], p[1]), rem_euclid(p[0], p[1])) << p[0] << " mod " << p[1];
  using I = ia::Interval<double>;
  const I box = r.over(I{-0.9, -0.1}, I{-3, -2});  // floored mod would give (b, 0]
  EXPECT_GE(box.lo, 0);
  EXPECT_LE(box.hi, 3);
  EXPECT_TRUE(box.contains(rem_euclid(-0.5, -2.5)));
}

TEST(VmReader, ConstantsDenoteRealNumbers) {
  Read r("c const 0.1\n");
  ASSERT_TRUE(r.module) << r.errors();
  const ir::Function& f = r.module->scenes[0];
  const ir::Instr& c = f.instrs[f.field];
  ASSERT_EQ(c.op, ir::Op::Const);
  EXPECT_EQ(c.imm, 0.1);
  EXPECT_TRUE(c.inexact());
  EXPECT_LT(c.lo, c.hi);
  EXPECT_EQ(std::nextafter(c.lo, 1.0), c.hi);  // the doubles just around 1/10
  Read exact("c const -2.50000e-01\n");
  ASSERT_TRUE(exact.module) << exact.errors();
  const ir::Function& g = exact.module->scenes[0];
  EXPECT_EQ(g.instrs[g.field].imm, -0.25);
  EXPECT_FALSE(g.instrs[g.field].inexact());
}

TEST(VmReader, CommentsBlankLinesTabsAndCrlf) {
  Read r("# c\r\n\r\n\t_x\tvar-x\r\n  # indented comment\n_2 const 2 \r\n_o mul _x _2\r\n");
  ASSERT_TRUE(r.module) << r.errors();
  EXPECT_EQ(r.at(1.5), 3);
}

TEST(VmReader, TheLastLineIsTheOutput) {
  Read r("a var-x\nb var-y\nunused add a b\nout neg a\n");
  ASSERT_TRUE(r.module) << r.errors();
  EXPECT_EQ(r.at(2, 7), -2);
}

struct BadCase {
  std::string text;
  const char* where;  // "line:col"
  const char* kind;
};

TEST(VmReader, ErrorsAreLocated) {
  const BadCase cases[] = {
      {"", "1:1", "empty-file"},
      {"# only a comment\n\n", "1:1", "empty-file"},
      {"a var-x\nb frobnicate a\n", "2:3", "unknown-opcode"},
      {"a var-x\nb add a\n", "2:3", "arity-mismatch"},
      {"a var-x\nb neg a a\n", "2:9", "arity-mismatch"},
      {"a var-x 1\n", "1:9", "arity-mismatch"},
      {"a const\n", "1:3", "arity-mismatch"},
      {"a var-x\nb add a c\nc var-y\n", "2:9", "unknown-name"},
      {"a var-x\na var-y\n", "2:1", "redefinition"},
      {"a const 1.2.3\n", "1:9", "malformed-number"},
      {"a const 0x10\n", "1:9", "malformed-number"},
      {"a const inf\n", "1:9", "malformed-number"},
      {"a const nan\n", "1:9", "malformed-number"},
      {"a const 1e\n", "1:9", "malformed-number"},
      {"a const .\n", "1:9", "malformed-number"},
      {"a const x\n", "1:9", "malformed-number"},
      {"a const 1e999\n", "1:9", "number-out-of-range"},
      {"a const -1e999\n", "1:9", "number-out-of-range"},
      {"a\n", "1:1", "expected-token"},
      {"a var-x\nb\xff neg a\n", "2:2", "invalid-character"},
      {"a var-x\nb neg\x01 a\n", "2:6", "invalid-character"},
      {std::string("a var-x\nb neg a\0\n", 17), "2:8", "invalid-character"},
  };
  for (const BadCase& c : cases) {
    Read r(c.text);
    EXPECT_FALSE(r.module) << c.text;
    const std::string e = r.errors();
    EXPECT_NE(e.find(std::string("m.vm:") + c.where + ": error: "), std::string::npos) << c.text << "\n" << e;
    EXPECT_NE(e.find(std::string("[") + c.kind + "]"), std::string::npos) << c.text << "\n" << e;
  }
}

TEST(VmReader, ABadLineIsReportedOnceNotAtEachUse) {
  Read r("a var-x\nb frob a\nc add b a\nd neg c\ne add d q\n");
  EXPECT_FALSE(r.module);
  EXPECT_EQ(r.diags.error_count(), 2u) << r.errors();  // frob, then q
}

TEST(VmReader, RedefinitionPointsAtTheFirstDefinition) {
  Read r("a var-x\nb var-y\na neg b\n");
  ASSERT_EQ(r.diags.error_count(), 1u);
  const fe::Diagnostic& d = r.diags.diagnostics()[0];
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_EQ(d.notes[0].span.begin, 0u);
}

TEST(VmReader, ManyErrorsStopAtTheLimit) {
  std::string text;
  for (int i = 0; i < 100000; ++i) text += "n" + std::to_string(i) + " bogus\n";
  Read r(text);
  EXPECT_FALSE(r.module);
  EXPECT_TRUE(r.diags.limit_reached());
}

}  // namespace
}  // namespace csg::vm
