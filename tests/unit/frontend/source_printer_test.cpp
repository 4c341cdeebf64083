// print_source: exact text where precedence decides the parentheses, and the
// round trip (tests/fuzz/round_trip.hpp) over tricky inputs, every example
// and every stdlib module.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "compiler/frontend/loader.hpp"
#include "compiler/frontend/source_printer.hpp"
#include "tests/fuzz/round_trip.hpp"
#include "tests/support/example_files.hpp"
#include "tests/unit/frontend/test_util.hpp"

namespace csg::fe::test {
namespace {

std::string printed(const std::string& text) {
  Parsed p(text);
  if (p.diags.has_errors()) return "ERROR: " + p.errors();
  return print_source(p.module);
}

std::string round_trip(const std::string& text) {
  Parsed p(text);
  if (p.diags.has_errors()) return "ERROR: " + p.errors();
  return fuzz::round_trip_problem(p.module, p.sources, false);
}

TEST(SourcePrinter, ParenthesesOnlyWherePrecedenceNeedsThem) {
  EXPECT_EQ(printed("scene s = ((a - b)) - (c - d);"), "scene s = a - b - (c - d);\n");
  EXPECT_EQ(printed("scene s = (a * b) + c / (d * e);"), "scene s = a * b + c / (d * e);\n");
  EXPECT_EQ(printed("scene s = -(a^b) + (-a)^b + a^(b^c) + a^-b;"), "scene s = -a^b + (-a)^b + a^b^c + a^-b;\n");
  EXPECT_EQ(printed("scene s = (a | b) & c \\ (d | e);"), "scene s = (a | b) & c \\ (d | e);\n");
  EXPECT_EQ(printed("scene s = not (a < b) and (a < b) < c or x;"), "scene s = not a < b and (a < b) < c or x;\n");
  EXPECT_EQ(printed("scene s = 1 + (if c then a else b);"), "scene s = 1 + (if c then a else b);\n");
  EXPECT_EQ(printed("scene s = (-x).y + (a + b)(p) + f(1)(2).xy;"), "scene s = (-x).y + (a + b)(p) + f(1)(2).xy;\n");
}

TEST(SourcePrinter, ArraysAndComprehensions) {
  // A fold's comprehension argument prints in its bracketed form, the same tree.
  EXPECT_EQ(printed("scene s = sum(a[i] for i in 0..len(a));"), "scene s = sum([a[i] for i in 0..len(a)]);\n");
  EXPECT_EQ(printed("scene s = [1, x][0 + 1] + [x for c in (a < b)..2];"),
            "scene s = [1, x][0 + 1] + [x for c in (a < b)..2];\n");
}

TEST(SourcePrinter, ItemsAndLiterals) {
  EXPECT_EQ(printed("import a.b; import \"f.csg\";\nparam r = 0.5 in [0, 1e300];\n"
                    "let k: num = 2.5e-7;\nfn f(a: vec3, b: num = 1) -> shape { let c = a; c.x - b }\n"
                    "scene s bounds(vec3(-1), vec3(1, 1, 1)) = shape { true } | g(r: 1, false);"),
            "import a.b;\nimport \"f.csg\";\nparam r = 0.5 in [0, 1e+300];\nlet k: num = 2.5e-07;\n"
            "fn f(a: vec3, b: num = 1) -> shape = { let c = a; c.x - b };\n"
            "scene s bounds(vec3(-1), vec3(1, 1, 1)) = shape { true } | g(r: 1, false);\n");
}

TEST(SourcePrinter, InsideAParamDefaultInIsParenthesized) {
  EXPECT_EQ(printed("param p = (a in b) and not (c in d) in [0, f(x in y)];"),
            "param p = (a in b) and not (c in d) in [0, f(x in y)];\n");
  EXPECT_EQ(printed("param p = { a in b } in [0, 1];"), "param p = { a in b } in [0, 1];\n");
  EXPECT_EQ(printed("scene s = a in b and c;"), "scene s = a in b and c;\n");
}

TEST(SourcePrinter, RoundTrips) {
  for (const char* text : {
           "scene s = - - -x + --y;",
           "scene s = if if a then b else c then if d then e else f else g;",
           "scene s = { let a = { let b = 1; b }; a(x: 1, y: 2)(3) };",
           "param p = if (a in b) then 1 else 2 in [0, 1];",
           "fn f() = 0; fn g(a: bool) -> bool = a;",
           "scene s = 0.1 + 1e-320 + 123456789012345678901234567890 + .5;",
           "scene s = 1.x + 2 .y;",
           "fn f(a: num[], b: shape[]) -> vec3[] = [vec3(a[0]), vec3(len(b))];",
           "scene s = sum(x * i for i in 0..n - 1 for c in [x < 1, 2][0]) + a[1][2] + [1, 2,][i];",
           "scene s = union(if c then a else b for i in (a in b)..(x < 1));",
       }) {
    EXPECT_EQ(round_trip(text), "") << text;
  }
}

TEST(SourcePrinter, DeepNestingStaysWithinTheLimit) {
  // 150 levels of right-nested subtraction keep their 150 parentheses, no more.
  std::string text = "scene s = a";
  for (int i = 0; i < 150; ++i) text += " - (a";
  text += std::string(150, ')') + ";";
  EXPECT_EQ(round_trip(text), "");
}

TEST(SourcePrinter, EveryExampleAndStdlibModuleRoundTrips) {
  int files = 0;
  for (const std::string& file : csg::test::example_files()) {
    EXPECT_EQ(round_trip(csg::test::read_source(file)), "") << file;
    ++files;
  }
  for (const auto& e : std::filesystem::directory_iterator(CSG_STDLIB_DIR)) {
    std::ifstream in(e.path());
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(round_trip(text.str()), "") << e.path();
    ++files;
  }
  EXPECT_GE(files, 30);
}

TEST(SourcePrinter, ExpressionsRoundTrip) {
  for (const char* text : {"x*x + y*y - 1", "if a in b then 1 else 2", "shape { x }(1, 2, 3)"}) {
    SourceManager sources;
    DiagEngine diags(sources);
    const FileId file = sources.add("<expr>", text);
    const Module m = parse_expression_module(sources, file, diags);
    ASSERT_FALSE(diags.has_errors()) << text;
    EXPECT_EQ(fuzz::round_trip_problem(m, sources, true), "") << text;
  }
}

}  // namespace
}  // namespace csg::fe::test
