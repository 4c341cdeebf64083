#pragma once
// Tokens of the csg language (docs/language.md, "Lexical structure").
#include <cstdint>
#include <string>
#include <string_view>

#include "compiler/frontend/source.hpp"

namespace csg::fe {

enum class TokenKind : unsigned char {
  Eof,
  Error,  // bytes the lexer already reported; the parser stays quiet about them
  Ident, Number, String,
  // keywords
  KwImport, KwParam, KwLet, KwFn, KwScene, KwShape, KwIn, KwIf, KwThen, KwElse,
  KwAnd, KwOr, KwXor, KwNot, KwTrue, KwFalse, KwBounds, KwFor,
  // punctuation
  LParen, RParen, LBrace, RBrace, LBracket, RBracket, Comma, Semi, Colon, Dot, Arrow,
  Assign, Plus, Minus, Star, Slash, Caret, Lt, Le, Gt, Ge, EqEq, Ne, Pipe, Amp, Backslash,
  DotDot,  // `..` of a range
};

struct Token {
  TokenKind kind = TokenKind::Eof;
  Span span;
  std::string_view text;  // the source bytes; for String, the contents without quotes
  double number = 0.0;    // for Number: the nearest double
  double number_lo = 0.0, number_hi = 0.0;  // for Number: the doubles around the real value
};

// The fixed spelling of a keyword or punctuation ("scene", "->"); a
// description for the others ("identifier", "end of file").
const char* token_kind_spelling(TokenKind kind);
// How a token is named in "found ..." messages: 'scene', identifier 'foo', end of file.
std::string describe_token(const Token& tok);

}  // namespace csg::fe
