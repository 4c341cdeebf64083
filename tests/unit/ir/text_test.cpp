// Printer and parser: round trips, error positions, garbage input.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "compiler/ir/parser.hpp"
#include "compiler/ir/printer.hpp"
#include "tests/unit/ir/ir_test_util.hpp"

namespace csg::ir {
namespace {

using test::parse_ok;
using test::same_module;

const char* kSphere = R"(csgir 1
param radius = 1.2 in [0.5, 2]
material 0 "default" color(0.8, 0.8, 0.8) specular 0.5 shininess 32 reflect 0 transparency 0
material 1 "gold \"24k\"" color(1, 0.8, 0.2) specular 0.6 shininess 32 reflect 0 transparency 0

scene main bounds(-2, -2, -2, 2, 2, 2) {
  %0 = x
  %1 = y
  %2 = z
  %3 = sqr %0
  %4 = sqr %1
  %5 = add %3, %4
  %6 = sqr %2
  %7 = add %5, %6
  %8 = sqrt %7
  %9 = param 0  # radius
  %10 = sub %8, %9
  %11 = const 1
  field %10
  material %11
}
)";

TEST(Text, PrintsWhatItParses) {
  const Module m = parse_ok(kSphere);
  ASSERT_EQ(m.scenes.size(), 1u);
  EXPECT_EQ(m.materials[1].name, "gold \"24k\"");
  EXPECT_EQ(print_module(m), kSphere);
}

// A scene of placed instances: its instance lines and the shapes they
// place (docs/ir.md), printed as parsed, every number bit for bit.
const char* kPlaced = R"(csgir 1
material 0 "default" color(0.8, 0.8, 0.8) specular 0.5 shininess 32 reflect 0 transparency 0

scene main {
  %0 = y
  field %0
  material %0
  instance 0 at(1, -2.5, 0.1) rotate(0, -1, 0, 1, 0, 0, 0, 0, 1) scale 0.75 material -1
  instance 0 at(0, 0, 0) rotate(1, 0, 0, 0, 1, 0, 0, 0, 1) scale 1 material 0
}

shape "main.shape0" {
  %0 = x
  field %0
  material %0
}
)";

TEST(Text, InstancesAndShapesRoundTrip) {
  const Module placed = parse_ok(kPlaced);
  EXPECT_EQ(print_module(placed), kPlaced);
  const Module& m = placed;
  ASSERT_EQ(m.shapes.size(), 1u);
  ASSERT_EQ(m.scenes.size(), 1u);
  EXPECT_EQ(m.shapes[0].name, "main.shape0");
  ASSERT_EQ(m.scenes[0].instances.size(), 2u);
  const render::Placement& pl = m.scenes[0].instances[0];
  EXPECT_EQ(pl.shape, 0u);
  EXPECT_EQ(pl.translation[1], -2.5);
  EXPECT_EQ(pl.rotation[1], -1);
  EXPECT_EQ(pl.scale, 0.75);
  EXPECT_EQ(pl.material, -1);
  EXPECT_EQ(m.scenes[0].instances[1].material, 0);
}

TEST(Text, BadInstancesAreLocatedErrors) {
  const std::string head = "csgir 1\nmaterial 0 \"default\" color(0.8, 0.8, 0.8) specular 0.5 shininess 32 "
                           "reflect 0 transparency 0\nscene main {\n  %0 = x\n  field %0\n  material %0\n";
  const std::string shape = "shape \"s\" {\n  %0 = x\n  field %0\n  material %0\n}\n";
  const struct {
    std::string text;
    int line;
  } cases[] = {
      {head + "  instance 1 at(0, 0, 0) rotate(1, 0, 0, 0, 1, 0, 0, 0, 1) scale 1 material -1\n}\n" + shape, 3},
      {head + "  instance 0 at(0, 0, 0) rotate(1, 0, 0, 0, 1, 0, 0, 0, 1) scale 0 material -1\n}\n" + shape, 3},
      {head + "  instance 0 at(0, 0) rotate(1, 0, 0, 0, 1, 0, 0, 0, 1) scale 1 material -1\n}\n" + shape, 7},
      {head + "  instance 0 at(0, 0, 0) rotate(1, 0, 0, 0, 1, 0, 0, 0, 1) scale 1 material -2\n}\n" + shape, 7},
      {head + "}\nshape \"s\" {\n  %0 = x\n  field %0\n  material %0\n  instance 0 at(0, 0, 0) rotate(1, 0, 0, "
              "0, 1, 0, 0, 0, 1) scale 1 material -1\n}\n", 12},
  };
  for (const auto& c : cases) {
    const ParseResult r = parse_module(c.text);
    ASSERT_FALSE(r.errors.empty()) << c.text;
    EXPECT_EQ(r.errors[0].line, c.line) << r.errors[0].message << "\n" << c.text;
  }
}

TEST(Text, NumbersRoundTripExactly) {
  for (double v : {0.1, -0.0, 0.0, 1e-310, 1.7976931348623157e308, -3.0, 1.0 / 3.0, 5e-324,
                   std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
    Module m;
    m.materials.resize(1);
    Function fn;
    fn.name = "s";
    Builder b(fn);
    fn.field = b.constant(v);
    fn.material = b.constant(0);
    m.scenes.push_back(fn);
    const std::string text = print_module(m);
    const Module back = parse_ok(text);
    EXPECT_TRUE(same_module(m, back)) << text;
  }
}

TEST(Text, AcceptsHexFloatsCommentsAndAnyValueNames) {
  const ParseResult r = parse_module(R"(# leading comment
csgir 1
material 0 "d" color(0, 0, 0) specular 0 shininess 0 reflect 0 transparency 0
scene s {   # no bounds: the default box
  %10 = const 0x1.8p+0
  %3 = pown %10, -3
  %0 = const 0
  field %3
  material %0
}
)");
  ASSERT_TRUE(r.module);
  const Function& fn = r.module->scenes[0];
  EXPECT_EQ(fn.instrs[0].imm, 1.5);
  EXPECT_EQ(fn.instrs[1].iimm, -3);
  EXPECT_EQ(fn.field, 1u);
  EXPECT_EQ(fn.bounds_lo[0], -2.0);
}

TEST(Text, InexactConstantRoundTrips) {
  const std::string text = R"(csgir 1
material 0 "d" color(0, 0, 0) specular 0 shininess 0 reflect 0 transparency 0

scene s bounds(-2, -2, -2, 2, 2, 2) {
  %0 = const 0.7 [0.6999999999999998, 0.7000000000000001]
  %1 = const 0
  field %0
  material %1
}
)";
  const ParseResult r = parse_module(text);
  ASSERT_TRUE(r.module) << format_parse_error(r.errors[0]);
  const Instr& c = r.module->scenes[0].instrs[0];
  EXPECT_TRUE(c.inexact());
  EXPECT_EQ(c.lo, 0.6999999999999998);
  EXPECT_EQ(c.hi, 0.7000000000000001);
  EXPECT_EQ(print_module(*r.module), text);
  EXPECT_FALSE(parse_module("csgir 1\nmaterial 0 \"d\" color(0, 0, 0) specular 0 shininess 0 reflect 0 transparency 0\n"
                            "scene s {\n  %0 = const 1 [2, 3]\n  field %0\n  material %0\n}\n").module);
}

TEST(Text, RandomModulesRoundTrip) {
  for (std::uint32_t seed = 1; seed <= 300; ++seed) {
    const Module m = test::random_module(seed, {.size = 10 + static_cast<int>(seed % 40)});
    const std::string text = print_module(m);
    ParseResult r = parse_module(text);
    ASSERT_TRUE(r.module) << "seed " << seed << ": " << format_parse_error(r.errors[0]) << "\n" << text;
    EXPECT_TRUE(same_module(m, *r.module)) << "seed " << seed;
    EXPECT_EQ(print_module(*r.module), text) << "seed " << seed;
  }
}

// The property tests over random modules (interpreter, VM, passes) see every
// op of Ops.def: a new op is drawn without editing the generator.
TEST(Text, RandomModulesDrawEveryOp) {
  const auto drawn = [](const test::DagOptions& opt) {
    std::set<Op> seen;
    for (std::uint32_t seed = 1; seed <= 300; ++seed) {
      const Module m = test::random_module(seed, opt);  // a named module: a range over a temporary's member dangles
      for (const Instr& i : m.scenes[0].instrs) seen.insert(i.op);
    }
    return seen;
  };
  const std::set<Op> all = drawn({.size = 30}), smooth = drawn({.size = 16, .booleans = false, .smooth_only = true});
  for (int k = 0; k < kOpCount; ++k) {
    const Op op = static_cast<Op>(k);
    EXPECT_TRUE(all.count(op)) << op_info(op).name << " is never drawn";
    const bool leaf = op_info(op).arity == 0;
    if (test::op_domain(op) == test::OpDomain::Smooth) {
      EXPECT_TRUE(smooth.count(op)) << op_info(op).name << " is never drawn in smooth-only modules";
    } else if (!leaf) {
      EXPECT_FALSE(smooth.count(op)) << op_info(op).name << " is drawn in smooth-only modules";
    }
  }
}

struct BadCase {
  const char* body;  // the scene body lines, or a whole module when it starts with "csgir"/"!"
  int line, col;
  const char* message;  // substring
};

std::string wrap(const char* body) {
  if (body[0] == '!') return body + 1;
  return std::string("csgir 1\nmaterial 0 \"d\" color(0, 0, 0) specular 0 shininess 0 reflect 0 "
                     "transparency 0\nscene s {\n") + body + "}\n";
}

TEST(Text, ErrorsHaveLineAndColumn) {
  const BadCase cases[] = {
      {"  %0 = frob\n  field %0\n  material %0\n", 4, 8, "unknown op 'frob'"},
      {"  %0 = x\n  %1 = add %0\n  field %1\n  material %0\n", 5, 8, "'add' takes 2 operands, got 1"},
      {"  %0 = x\n  %1 = neg %0, %0\n  field %1\n  material %0\n", 5, 8, "'neg' takes 1 operand, got 2"},
      {"  %0 = x\n  field %5\n  material %0\n", 5, 9, "undefined value %5"},
      {"  %0 = neg %1\n  %1 = x\n  field %1\n  material %1\n", 4, 12, "use of %1 before its definition"},
      {"  %0 = x\n  %0 = y\n  field %0\n  material %0\n", 5, 3, "defined twice"},
      {"  %0 = const 1.2.3\n  field %0\n  material %0\n", 4, 14, "bad number '1.2.3'"},
      {"  %0 = const 1e999\n  field %0\n  material %0\n", 4, 14, "number out of range"},
      {"  %0 = pown %0x\n", 4, 8, "'pown' takes 2 operands, got 1"},
      {"  %0 = x\n  %1 = neg %0 %0\n", 5, 15, "expected end of line"},
      {"  %0 = x\n  %1 = neg %1\n  field %1\n  material %0\n", 5, 12, "use of %1 in its own definition"},
      {"  %0 = x\n  %1 = pown %0, 1.5\n  field %1\n  material %0\n", 5, 17, "integer exponent"},
      {"  %0 = x\n  %1 = lt %0, %0\n  %2 = neg %1\n  field %2\n  material %0\n", 6, 3, "must be a number"},
      {"  %0 = x\n  material %0\n", 3, 1, "no 'field' line"},
      {"  %0 = x\n  %1 = param 3\n  field %1\n  material %0\n", 5, 3, "param index 3 out of range"},
      {"  %0 = const 5\n  field %0\n  material %0\n", 4, 3, "material id 5"},
      {"!csgir 2\n", 1, 7, "unsupported csgir version 2"},
      {"!scene s {\n}\n", 1, 1, "expected 'csgir'"},
      {"!csgir 1\nscene a {\n  %0 = x\n  field %0\n  material %0\n}\nscene a {\n}\n", 7, 7, "duplicate scene 'a'"},
      {"!csgir 1\nscene a {\n  %0 = x\n", 2, 1, "no closing '}'"},
      {"!csgir 1\nparam p = 1 in [0 2]\n", 2, 19, "expected ','"},
      {"!csgir 1\nmaterial 1 \"x\" color(0, 0, 0) specular 0 shininess 0 reflect 0 transparency 0\n", 2, 10, "expected 0"},
      {"!csgir 1\nmaterial 0 \"x color(0, 0, 0)\n", 2, 12, "unterminated string"},
      {"!csgir 1\nbogus\n", 2, 1, "expected 'param', 'material', 'scene' or 'shape'"},
      {"!csgir 1\nscene s bounds(1, -2, -2, 0, 2, 2) {\n  %0 = x\n  field %0\n  material %0\n}\n", 2, 1,
       "bounds: lo must be < hi on axis x"},
  };
  for (const BadCase& c : cases) {
    const std::string text = wrap(c.body);
    const ParseResult r = parse_module(text);
    ASSERT_FALSE(r.module) << text;
    ASSERT_FALSE(r.errors.empty());
    bool found = false;
    for (const ParseError& e : r.errors)
      found |= e.line == c.line && e.col == c.col && e.message.find(c.message) != std::string::npos;
    std::string all;
    for (const ParseError& e : r.errors) all += format_parse_error(e) + "\n";
    EXPECT_TRUE(found) << "want " << c.line << ":" << c.col << ": " << c.message << "\ngot:\n" << all
                       << "for:\n" << text;
  }
}

TEST(Text, ReportsSeveralErrorsAndRecovers) {
  // A failed line still defines its value, so later uses do not cascade.
  const ParseResult r = parse_module(wrap("  %0 = frob\n  %1 = x\n  %2 = add %1\n  field %2\n  material %0\n"));
  ASSERT_EQ(r.errors.size(), 2u);
  EXPECT_EQ(r.errors[0].line, 4);
  EXPECT_EQ(r.errors[1].line, 6);
}

TEST(Text, NeverCrashesOnGarbage) {
  std::mt19937 rng(42);
  const std::string valid = kSphere;
  for (int i = 0; i < 400; ++i) {
    std::string s;
    if (i % 4 == 0) {
      const std::size_t n = rng() % 200;
      for (std::size_t k = 0; k < n; ++k) s += static_cast<char>(rng() % 256);
    } else if (i % 4 == 1) {
      s = valid.substr(0, rng() % valid.size());
    } else {
      s = valid;
      for (int k = 0; k < 1 + i % 5; ++k) s[rng() % s.size()] = "%,=(){}[]\"#\n 0x-a"[rng() % 17];
    }
    ParseResult r = parse_module(s);
    EXPECT_EQ(r.module.has_value(), r.errors.empty());
    if (r.module) {
      // Whatever parsed must print and parse back the same.
      ParseResult back = parse_module(print_module(*r.module));
      EXPECT_TRUE(back.module && same_module(*back.module, *r.module));
    }
  }
}

}  // namespace
}  // namespace csg::ir
