#include <gtest/gtest.h>

#include <sstream>

#include "test_util.hpp"

namespace csg::fe {
namespace {

using test::Parsed;

TEST(DiagFormat, KindNames) {
  EXPECT_STREQ(diag_kind_name(DiagKind::InvalidCharacter), "invalid-character");
  EXPECT_STREQ(diag_kind_name(DiagKind::NestingTooDeep), "nesting-too-deep");
  EXPECT_STREQ(diag_kind_name(DiagKind::IrInvalid), "ir-invalid");
}

TEST(DiagFormat, MissingSemicolonGolden) {
  Parsed p("scene a = x\nscene b = y;\n", "m.csg");
  EXPECT_EQ(p.errors(),
            "m.csg:2:1: error: expected ';' after scene declaration, found 'scene' [expected-token]\n"
            "scene b = y;\n"
            "^~~~~\n");
}

TEST(DiagFormat, TildesCoverTheSpan) {
  Parsed p("let v = 1e999;", "n.csg");
  EXPECT_EQ(p.errors(),
            "n.csg:1:9: error: number '1e999' is too large for a double [number-out-of-range]\n"
            "let v = 1e999;\n"
            "        ^~~~~\n");
}

TEST(DiagFormat, TabsAlignTheCaret) {
  Parsed p("\tlet\ta =\t1 @ 2;", "tab.csg");
  EXPECT_EQ(p.errors(),
            "tab.csg:1:12: error: unexpected character '@' [invalid-character]\n"
            "\tlet\ta =\t1 @ 2;\n"
            "\t   \t   \t  ^\n");
}

TEST(DiagFormat, EofPointsPastTheLastCharacter) {
  Parsed p("scene a = 1 +\n\n", "eof.csg");
  EXPECT_EQ(p.errors(),
            "eof.csg:1:14: error: expected an expression, found end of file [expected-expression]\n"
            "scene a = 1 +\n"
            "             ^\n");
}

TEST(DiagFormat, NotesFollowTheError) {
  Parsed p("scene a = f(1, 2;", "note.csg");
  EXPECT_EQ(p.errors(),
            "note.csg:1:17: error: expected ',' or ')' after call argument, found ';' [expected-token]\n"
            "scene a = f(1, 2;\n"
            "                ^\n"
            "note.csg:1:12: note: to match this '('\n"
            "scene a = f(1, 2;\n"
            "           ^\n");
}

TEST(DiagFormat, SpanClippedToItsFirstLine) {
  SourceManager sources;
  DiagEngine diags(sources);
  FileId f = sources.add("x.csg", "ab\ncd\n");
  diags.error(DiagKind::TypeMismatch, Span{f, 1, 5}, "spans lines");
  std::ostringstream out;
  diags.print(out);
  EXPECT_EQ(out.str(), "x.csg:1:2: error: spans lines [type-mismatch]\nab\n ^\n");
}

TEST(DiagFormat, CrlfLines) {
  Parsed p("scene a = 1;\r\nscene b = @;\r\n", "crlf.csg");
  EXPECT_EQ(p.errors(),
            "crlf.csg:2:11: error: unexpected character '@' [invalid-character]\n"
            "scene b = @;\n"
            "          ^\n");
}

TEST(DiagEngine, StopsAfterTheLimit) {
  SourceManager sources;
  DiagEngine diags(sources, 3);
  FileId f = sources.add("x.csg", "abc");
  for (int i = 0; i < 10; ++i) diags.error(DiagKind::UnknownName, Span{f, 0, 1}, "e").notes.push_back({});
  EXPECT_EQ(diags.error_count(), 4u);
  EXPECT_TRUE(diags.limit_reached());
  EXPECT_EQ(diags.diagnostics().back().kind, DiagKind::TooManyErrors);
}

TEST(DiagEngine, TooManyParseErrorsStopTheParser) {
  std::string text;
  for (int i = 0; i < 1000; ++i) text += "scene = ;\n";
  Parsed p(text);
  EXPECT_TRUE(p.diags.limit_reached());
  EXPECT_EQ(p.diags.error_count(), 51u);
}

}  // namespace
}  // namespace csg::fe
