#include <gtest/gtest.h>

#include <ctime>
#include <string>

#include "test_util.hpp"

namespace csg::fe {
namespace {

using test::expr_sexpr;
using test::Parsed;

TEST(ParserPrecedence, Arithmetic) {
  EXPECT_EQ(expr_sexpr("a + b * c"), "(binary + (name a) (binary * (name b) (name c)))");
  EXPECT_EQ(expr_sexpr("a - b - c"), "(binary - (binary - (name a) (name b)) (name c))");
  EXPECT_EQ(expr_sexpr("a / b * c"), "(binary * (binary / (name a) (name b)) (name c))");
  EXPECT_EQ(expr_sexpr("(a + b) * c"), "(binary * (binary + (name a) (name b)) (name c))");
}

TEST(ParserPrecedence, PowerAndUnary) {
  EXPECT_EQ(expr_sexpr("-x^2"), "(unary - (binary ^ (name x) (number 2)))");
  EXPECT_EQ(expr_sexpr("a^b^c"), "(binary ^ (name a) (binary ^ (name b) (name c)))");
  EXPECT_EQ(expr_sexpr("2^-x"), "(binary ^ (number 2) (unary - (name x)))");
  EXPECT_EQ(expr_sexpr("-a * b"), "(binary * (unary - (name a)) (name b))");
  EXPECT_EQ(expr_sexpr("- - a"), "(unary - (unary - (name a)))");
  EXPECT_EQ(expr_sexpr("a^b.x"), "(binary ^ (name a) (member x (name b)))");
}

TEST(ParserPrecedence, CsgLevels) {
  // | is loosest, then &, then \, then + -.
  EXPECT_EQ(expr_sexpr("a | b & c \\ d + e"),
            "(binary | (name a) (binary & (name b) (binary \\ (name c) (binary + (name d) (name e)))))");
  EXPECT_EQ(expr_sexpr("a \\ b \\ c"), "(binary \\ (binary \\ (name a) (name b)) (name c))");
  EXPECT_EQ(expr_sexpr("a & b | c"), "(binary | (binary & (name a) (name b)) (name c))");
}

TEST(ParserPrecedence, ComparisonsAndLogic) {
  EXPECT_EQ(expr_sexpr("a | b < 0"), "(binary < (binary | (name a) (name b)) (number 0))");
  EXPECT_EQ(expr_sexpr("a < 0 and b > 0 or c"),
            "(binary or (binary and (binary < (name a) (number 0)) (binary > (name b) (number 0))) (name c))");
  EXPECT_EQ(expr_sexpr("not a < b"), "(unary not (binary < (name a) (name b)))");
  EXPECT_EQ(expr_sexpr("not not a"), "(unary not (unary not (name a)))");
  EXPECT_EQ(expr_sexpr("a and not b"), "(binary and (name a) (unary not (name b)))");
  EXPECT_EQ(expr_sexpr("0 in f | g"), "(binary in (number 0) (binary | (name f) (name g)))");
  for (const char* op : {"<", "<=", ">", ">=", "==", "!=", "in"}) {
    EXPECT_EQ(expr_sexpr(std::string("a ") + op + " b"), std::string("(binary ") + op + " (name a) (name b))");
  }
}

TEST(ParserPrecedence, IfIsLoosest) {
  EXPECT_EQ(expr_sexpr("if a < b then x + 1 else y or z"),
            "(if (binary < (name a) (name b)) (binary + (name x) (number 1)) (binary or (name y) (name z)))");
  EXPECT_EQ(expr_sexpr("1 + (if c then a else b)"),
            "(binary + (number 1) (if (name c) (name a) (name b)))");
}

TEST(ParserPrecedence, Postfix) {
  EXPECT_EQ(expr_sexpr("f(1, r: 2,)"), "(call (name f) (number 1) (arg r (number 2)))");
  EXPECT_EQ(expr_sexpr("s(p)(q).xy"), "(member xy (call (call (name s) (name p)) (name q)))");
  EXPECT_EQ(expr_sexpr("f()"), "(call (name f))");
  EXPECT_EQ(expr_sexpr("true | false"), "(binary | (bool true) (bool false))");
}

TEST(ParserPrecedence, BlocksAndShapes) {
  EXPECT_EQ(expr_sexpr("{ let a = 1; let b: num = a; a + b }"),
            "(block (let a (number 1)) (let b : num (name a)) (binary + (name a) (name b)))");
  EXPECT_EQ(expr_sexpr("shape { x - 1 }"), "(shape (block (binary - (name x) (number 1))))");
  EXPECT_EQ(expr_sexpr("{ 1 }"), "(block (number 1))");
}

TEST(Parser, FullDump) {
  Parsed p(
      "import primitives;\n"
      "import a.b;\n"
      "import \"dir/f.csg\";\n"
      "param r = 1.5 in [0.5, 2];\n"
      "let g: material = m;\n"
      "fn f(s: shape, k: num = 0.1,) -> shape = s - k;\n"
      "fn h() { 1 }\n"
      "scene main bounds(a, b) = f(x);\n");
  ASSERT_FALSE(p.diags.has_errors()) << p.errors();
  EXPECT_EQ(p.dump(),
            "(module \"t.csg\"\n"
            "  (import primitives @1:1-1:19)\n"
            "  (import a.b @2:1-2:12)\n"
            "  (import \"dir/f.csg\" @3:1-3:20)\n"
            "  (param r @4:1-4:27\n"
            "    (number 1.5 @4:11-4:14)\n"
            "    (number 0.5 @4:19-4:22)\n"
            "    (number 2 @4:24-4:25))\n"
            "  (let g : material @5:1-5:21\n"
            "    (name m @5:19-5:20))\n"
            "  (fn f -> shape @6:1-6:48\n"
            "    (param s : shape @6:6-6:14)\n"
            "    (param k : num @6:16-6:22\n"
            "      (number 0.1 @6:25-6:28))\n"
            "    (binary - @6:42-6:47\n"
            "      (name s @6:42-6:43)\n"
            "      (name k @6:46-6:47)))\n"
            "  (fn h @7:1-7:13\n"
            "    (block @7:8-7:13\n"
            "      (number 1 @7:10-7:11)))\n"
            "  (scene main @8:1-8:32\n"
            "    (bounds @8:19-8:23\n"
            "      (name a @8:19-8:20)\n"
            "      (name b @8:22-8:23))\n"
            "    (call @8:27-8:31\n"
            "      (name f @8:27-8:28)\n"
            "      (name x @8:29-8:30))))\n");
}

TEST(Parser, ParamDefaultMayNotUseInButParensMay) {
  Parsed p("param a = (0 in f) in [0, 1];");
  EXPECT_FALSE(p.diags.has_errors()) << p.errors();
}

TEST(Parser, EmptyAndCommentOnlyFiles) {
  for (const char* text : {"", "  \n\t\n", "// nothing\n/* at all */"}) {
    Parsed p(text);
    EXPECT_FALSE(p.diags.has_errors());
    EXPECT_TRUE(p.module.items.empty());
  }
}

TEST(ParserErrors, RecoveryReportsThreeSeparateErrors) {
  Parsed p(
      "scene a = 1 +;\n"
      "let b = (2;\n"
      "fn f(x num) = x;\n"
      "scene ok = 1;\n");
  ASSERT_EQ(p.diags.error_count(), 3u) << p.errors();
  auto k = p.kinds();
  EXPECT_EQ(k[0], DiagKind::ExpectedExpression);
  EXPECT_EQ(k[1], DiagKind::ExpectedToken);
  EXPECT_EQ(k[2], DiagKind::ExpectedToken);
  // The good item after the errors is still parsed.
  ASSERT_FALSE(p.module.items.empty());
  EXPECT_EQ(std::get<SceneItem>(p.module.items.back()).name, "ok");
}

TEST(ParserErrors, RecoveryInsideBlocks) {
  Parsed p("fn f() { let a = ; let b = 1 +; let c = 2; c }\nscene s = f();\n");
  EXPECT_EQ(p.diags.error_count(), 2u) << p.errors();
  EXPECT_EQ(p.module.items.size(), 2u);
}

TEST(ParserErrors, MissingSemicolon) {
  Parsed p("scene a = x\nscene b = y;\n");
  ASSERT_EQ(p.diags.error_count(), 1u);
  EXPECT_EQ(p.diags.diagnostics()[0].message, "expected ';' after scene declaration, found 'scene'");
  EXPECT_EQ(p.module.items.size(), 1u);
}

TEST(ParserErrors, ChainedComparison) {
  Parsed p("scene a = 1 < x < 2;");
  ASSERT_EQ(p.diags.error_count(), 1u);
  EXPECT_EQ(p.kinds()[0], DiagKind::ChainedComparison);
}

TEST(ParserErrors, BadTypes) {
  Parsed p("fn f(a: int) = a;\nlet b: = 1;\n");
  ASSERT_EQ(p.diags.error_count(), 2u);
  EXPECT_EQ(p.kinds()[0], DiagKind::ExpectedType);
  EXPECT_EQ(p.kinds()[1], DiagKind::ExpectedType);
}

TEST(ParserErrors, StrayTopLevelTokens) {
  Parsed p("x + 1; } ) scene a = 1;");
  EXPECT_EQ(p.diags.error_count(), 2u) << p.errors();
  EXPECT_EQ(p.kinds()[0], DiagKind::ExpectedItem);
  EXPECT_EQ(p.module.items.size(), 1u);
}

TEST(ParserErrors, LexerErrorsDoNotCascade) {
  Parsed p("scene a = x @ y;\nscene b = 1;");
  ASSERT_EQ(p.diags.error_count(), 1u) << p.errors();
  EXPECT_EQ(p.kinds()[0], DiagKind::InvalidCharacter);
}

TEST(ParserErrors, ParamNeedsRange) {
  Parsed p("param r = 1;");
  ASSERT_EQ(p.diags.error_count(), 1u);
  EXPECT_EQ(p.diags.diagnostics()[0].message,
            "expected 'in' after the parameter's default value (a param needs a range: 'in [lo, hi]'), "
            "found ';'");
}

TEST(ParserErrors, TruncatedInputs) {
  for (const char* text : {"scene", "scene a", "scene a =", "fn f(", "fn f(a: num", "import", "param p = 1 in [",
                           "let a = {", "scene a = f(1,", "scene a = shape", "scene a = if x then"}) {
    Parsed p(text);
    EXPECT_EQ(p.diags.error_count(), 1u) << text << "\n" << p.errors();
  }
}

// Every test below must finish quickly and without a stack overflow (also under ASan).
class DepthLimits : public ::testing::Test {
 protected:
  static void expect_one_error(const std::string& text, DiagKind kind) {
    const std::clock_t t0 = std::clock();  // CPU time: a loaded machine must not fail it
    Parsed p(text);
    const double secs = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
    ASSERT_EQ(p.diags.error_count(), 1u) << p.errors().substr(0, 500);
    EXPECT_EQ(p.kinds()[0], kind);
    EXPECT_LT(secs, 1.0);
  }
};

TEST_F(DepthLimits, DeepParens) {
  expect_one_error("scene a = " + std::string(10000, '(') + "x" + std::string(10000, ')') + ";",
                   DiagKind::NestingTooDeep);
}

TEST_F(DepthLimits, DeepUnaryMinus) {
  std::string s = "scene a = ";
  for (int i = 0; i < 10000; ++i) s += "- ";
  expect_one_error(s + "x;", DiagKind::NestingTooDeep);
}

TEST_F(DepthLimits, DeepNot) {
  std::string s = "scene a = ";
  for (int i = 0; i < 10000; ++i) s += "not ";
  expect_one_error(s + "x;", DiagKind::NestingTooDeep);
}

TEST_F(DepthLimits, DeepBlocks) {
  expect_one_error("scene a = " + std::string(10000, '{') + "x" + std::string(10000, '}') + ";",
                   DiagKind::NestingTooDeep);
}

TEST_F(DepthLimits, DeepIf) {
  std::string s = "scene a = ";
  for (int i = 0; i < 10000; ++i) s += "if c then ";
  s += "x";
  for (int i = 0; i < 10000; ++i) s += " else y";
  expect_one_error(s + ";", DiagKind::NestingTooDeep);
}

TEST_F(DepthLimits, DeepPower) {
  std::string s = "scene a = x";
  for (int i = 0; i < 10000; ++i) s += "^x";
  expect_one_error(s + ";", DiagKind::NestingTooDeep);
}

TEST_F(DepthLimits, LongChains) {
  std::string s = "scene a = a";
  for (int i = 0; i < 100000; ++i) s += "+a";
  expect_one_error(s + ";", DiagKind::NestingTooDeep);
  std::string m = "scene a = a";
  for (int i = 0; i < 100000; ++i) m += ".x";
  expect_one_error(m + ";", DiagKind::NestingTooDeep);
}

TEST_F(DepthLimits, JustUnderTheLimitsIsFine) {
  Parsed nest("scene a = " + std::string(kMaxNesting - 1, '(') + "x" + std::string(kMaxNesting - 1, ')') + ";");
  EXPECT_FALSE(nest.diags.has_errors()) << nest.errors().substr(0, 300);
  std::string s = "scene a = a";
  for (std::uint32_t i = 0; i + 1 < kMaxExprHeight; ++i) s += "|a";
  Parsed chain(s + ";");
  EXPECT_FALSE(chain.diags.has_errors()) << chain.errors().substr(0, 300);
}

// Sanitized and unoptimized builds are several times slower; only time optimized ones strictly.
#if defined(__SANITIZE_ADDRESS__) || !defined(NDEBUG)
constexpr double kOneMegabyteLimit = 10.0;
#else
constexpr double kOneMegabyteLimit = 1.0;
#endif

TEST(ParserPerf, OneMegabyteIsFast) {
  std::string text;
  int i = 0;
  while (text.size() < (1u << 20)) {
    text += "fn f" + std::to_string(i) + "(a: num, b: vec3 = vec3(1, 2, 3)) -> shape = shape { let q = p - b; "
            "length(q) - a * 0.5 + sin(x)^2 };\nscene s" + std::to_string(i) + " = f" + std::to_string(i) +
            "(1) | sphere(r: 2) \\ box(1e-3);\n";
    ++i;
  }
  // CPU time, not wall time: a loaded machine must not fail it.
  const std::clock_t t0 = std::clock();
  Parsed p(text);
  const double secs = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
  EXPECT_FALSE(p.diags.has_errors());
  EXPECT_EQ(p.module.items.size(), static_cast<std::size_t>(2 * i));
  EXPECT_LT(secs, kOneMegabyteLimit);
}

TEST(Parser, ExpressionModule) {
  SourceManager sources;
  DiagEngine diags(sources);
  FileId f = sources.add("<expr>", "sphere(1) | x");
  Module m = parse_expression_module(sources, f, diags);
  ASSERT_FALSE(diags.has_errors());
  ASSERT_EQ(m.items.size(), 1u);
  const auto& s = std::get<SceneItem>(m.items[0]);
  EXPECT_EQ(s.name, "main");
  EXPECT_EQ(s.value->kind, ExprKind::Binary);

  FileId g = sources.add("<expr>", "1 +");
  parse_expression_module(sources, g, diags);
  EXPECT_EQ(diags.error_count(), 1u);
  FileId h = sources.add("<expr>", "1 2");
  parse_expression_module(sources, h, diags);
  EXPECT_EQ(diags.error_count(), 2u);
}

}  // namespace
}  // namespace csg::fe
