#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "compiler/frontend/lexer.hpp"
#include "test_util.hpp"

namespace csg::fe {
namespace {

struct Lexed {
  explicit Lexed(std::string text) : file(sources.add("l.csg", std::move(text))) {
    tokens = lex(sources, file, diags);
  }
  // "kind:text" per token, Eof excluded.
  std::string stream() const {
    std::string out;
    for (const Token& t : tokens) {
      if (t.kind == TokenKind::Eof) break;
      if (!out.empty()) out += ' ';
      out += std::string(t.text);
    }
    return out;
  }
  std::vector<TokenKind> kinds() const {
    std::vector<TokenKind> k;
    for (const Token& t : tokens) k.push_back(t.kind);
    return k;
  }
  DiagKind first_error() const { return diags.diagnostics().at(0).kind; }
  LineCol first_error_at() const { return sources.file(file).line_col(diags.diagnostics().at(0).span.begin); }

  SourceManager sources;
  DiagEngine diags{sources};
  FileId file;
  std::vector<Token> tokens;
};

using K = TokenKind;

TEST(Lexer, KeywordsAndIdentifiers) {
  Lexed l("import param let fn scene shape in if then else and or not true false bounds num _a1 x");
  EXPECT_FALSE(l.diags.has_errors());
  std::vector<K> want = {K::KwImport, K::KwParam, K::KwLet,  K::KwFn,   K::KwScene, K::KwShape,
                         K::KwIn,     K::KwIf,    K::KwThen, K::KwElse, K::KwAnd,   K::KwOr,
                         K::KwNot,    K::KwTrue,  K::KwFalse, K::KwBounds, K::Ident, K::Ident,
                         K::Ident,    K::Eof};
  EXPECT_EQ(l.kinds(), want);
}

TEST(Lexer, Punctuation) {
  Lexed l("( ) { } [ ] , ; : . -> = + - * / ^ < <= > >= == != | & \\");
  EXPECT_FALSE(l.diags.has_errors());
  std::vector<K> want = {K::LParen, K::RParen, K::LBrace, K::RBrace, K::LBracket, K::RBracket, K::Comma,
                         K::Semi,   K::Colon,  K::Dot,    K::Arrow,  K::Assign,   K::Plus,     K::Minus,
                         K::Star,   K::Slash,  K::Caret,  K::Lt,     K::Le,       K::Gt,       K::Ge,
                         K::EqEq,   K::Ne,     K::Pipe,   K::Amp,    K::Backslash, K::Eof};
  EXPECT_EQ(l.kinds(), want);
}

TEST(Lexer, NoSpacesNeeded) {
  Lexed l("a<=-b->c==d!=e");
  EXPECT_EQ(l.stream(), "a <= - b -> c == d != e");
}

TEST(Lexer, CommentsAreSkipped) {
  Lexed l("a // line é ünïcode\n/* block\n * é */ b /**/ c");
  EXPECT_FALSE(l.diags.has_errors()) << l.diags.diagnostics().at(0).message;
  EXPECT_EQ(l.stream(), "a b c");
}

TEST(Lexer, Numbers) {
  Lexed l("12 1.5 .5 1e-3 2.5E+4 0 007");
  ASSERT_FALSE(l.diags.has_errors());
  std::vector<double> want = {12, 1.5, .5, 1e-3, 2.5e4, 0, 7};
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(l.tokens[i].kind, K::Number);
    EXPECT_EQ(l.tokens[i].number, want[i]);
  }
}

TEST(Lexer, MemberAfterNumberIsNotAFraction) {
  Lexed l("1.x");
  EXPECT_FALSE(l.diags.has_errors());
  EXPECT_EQ(l.stream(), "1 . x");
}

TEST(Lexer, MalformedNumbers) {
  for (const char* bad : {"1e", "1e+", "1.2.3", "12abc", "1e5x"}) {
    Lexed l(bad);
    ASSERT_TRUE(l.diags.has_errors()) << bad;
    EXPECT_EQ(l.first_error(), DiagKind::MalformedNumber) << bad;
    EXPECT_EQ(l.diags.error_count(), 1u) << bad;
  }
}

TEST(Lexer, NumberOutOfRange) {
  for (std::string bad : {std::string("1e999"), std::string(5000, '9'), std::string("1") + std::string(400, '0'),
                          std::string("0.") + std::string(10, '0') + "1e99999999999999999999"}) {
    Lexed l(bad);
    ASSERT_TRUE(l.diags.has_errors()) << bad.substr(0, 20);
    EXPECT_EQ(l.first_error(), DiagKind::NumberOutOfRange);
  }
}

TEST(Lexer, UnderflowIsZero) {
  Lexed l("1e-999 0." + std::string(5000, '0') + "1");
  EXPECT_FALSE(l.diags.has_errors());
  EXPECT_EQ(l.tokens[0].number, 0.0);
}

TEST(Lexer, InvalidUtf8HasExactLocation) {
  Lexed l("a\n  b \xff\xfe c");
  ASSERT_EQ(l.diags.error_count(), 1u);
  EXPECT_EQ(l.first_error(), DiagKind::InvalidUtf8);
  EXPECT_EQ(l.first_error_at().line, 2u);
  EXPECT_EQ(l.first_error_at().col, 5u);
  EXPECT_EQ(l.diags.diagnostics()[0].span.end - l.diags.diagnostics()[0].span.begin, 2u);
  EXPECT_EQ(l.stream(), "a b \xff\xfe c");  // one Error token, lexing goes on
}

TEST(Lexer, InvalidUtf8InComment) {
  Lexed l("// ok \xc3\xa9 bad \xc3\n/* \xed\xa0\x80 */");  // truncated sequence, then a surrogate
  ASSERT_EQ(l.diags.error_count(), 2u);
  EXPECT_EQ(l.first_error(), DiagKind::InvalidUtf8);
  EXPECT_EQ(l.diags.diagnostics()[1].kind, DiagKind::InvalidUtf8);
}

TEST(Lexer, NonAsciiOutsideComments) {
  Lexed l("let \xc3\xa9t\xc3\xa9 = 1;");
  ASSERT_GE(l.diags.error_count(), 1u);
  EXPECT_EQ(l.first_error(), DiagKind::InvalidCharacter);
  EXPECT_EQ(l.diags.diagnostics()[0].message, "non-ASCII character U+00E9 is only allowed in comments");
  EXPECT_EQ(l.first_error_at().col, 5u);
}

TEST(Lexer, NulBytes) {
  Lexed l(std::string("a \0\0 b", 6));
  ASSERT_EQ(l.diags.error_count(), 1u);
  EXPECT_EQ(l.first_error(), DiagKind::InvalidCharacter);
  EXPECT_EQ(l.first_error_at().col, 3u);
}

TEST(Lexer, StrayCharactersCoalesce) {
  Lexed l("a @#$ b ! c");
  ASSERT_EQ(l.diags.error_count(), 2u);
  EXPECT_EQ(l.diags.diagnostics()[0].message, "unexpected character '@'");
  EXPECT_EQ(l.diags.diagnostics()[0].span.end - l.diags.diagnostics()[0].span.begin, 3u);
}

TEST(Lexer, UnterminatedComment) {
  Lexed l("a /* never closed");
  ASSERT_EQ(l.diags.error_count(), 1u);
  EXPECT_EQ(l.first_error(), DiagKind::UnterminatedComment);
  EXPECT_EQ(l.first_error_at().col, 3u);
}

TEST(Lexer, Strings) {
  Lexed l("\"dir/a.csg\" \"open");
  EXPECT_EQ(l.tokens[0].kind, K::String);
  EXPECT_EQ(l.tokens[0].text, "dir/a.csg");
  EXPECT_EQ(l.tokens[1].kind, K::Error);
  ASSERT_EQ(l.diags.error_count(), 1u);
  EXPECT_EQ(l.first_error(), DiagKind::UnterminatedString);
}

TEST(Lexer, EofIsPastTheLastNonSpaceByte) {
  Lexed l("a b  \n\n  ");
  const Token& eof = l.tokens.back();
  EXPECT_EQ(eof.kind, K::Eof);
  EXPECT_EQ(eof.span.begin, 3u);
}

TEST(Lexer, EmptyInput) {
  Lexed l("");
  EXPECT_FALSE(l.diags.has_errors());
  ASSERT_EQ(l.tokens.size(), 1u);
  EXPECT_EQ(l.tokens[0].kind, K::Eof);
}

TEST(Lexer, GarbageStopsAtErrorLimit) {
  std::string garbage;
  for (int i = 0; i < 100000; ++i) garbage += "a @ ";
  Lexed l(garbage);
  EXPECT_TRUE(l.diags.limit_reached());
  EXPECT_EQ(l.diags.diagnostics().back().kind, DiagKind::TooManyErrors);
}

}  // namespace
}  // namespace csg::fe
