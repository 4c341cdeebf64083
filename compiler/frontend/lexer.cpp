#include "compiler/frontend/lexer.hpp"

#include "compiler/frontend/decimal.hpp"

#include <cmath>
#include <charconv>
#include <cstdlib>
#include <fmt/format.h>
#include <string>

namespace csg::fe {

const char* token_kind_spelling(TokenKind kind) {
  switch (kind) {
    case TokenKind::Eof: return "end of file";
    case TokenKind::Error: return "invalid token";
    case TokenKind::Ident: return "identifier";
    case TokenKind::Number: return "number";
    case TokenKind::String: return "string";
    case TokenKind::KwImport: return "import";
    case TokenKind::KwParam: return "param";
    case TokenKind::KwLet: return "let";
    case TokenKind::KwFn: return "fn";
    case TokenKind::KwScene: return "scene";
    case TokenKind::KwShape: return "shape";
    case TokenKind::KwIn: return "in";
    case TokenKind::KwIf: return "if";
    case TokenKind::KwThen: return "then";
    case TokenKind::KwElse: return "else";
    case TokenKind::KwAnd: return "and";
    case TokenKind::KwOr: return "or";
    case TokenKind::KwXor: return "xor";
    case TokenKind::KwNot: return "not";
    case TokenKind::KwTrue: return "true";
    case TokenKind::KwFalse: return "false";
    case TokenKind::KwBounds: return "bounds";
    case TokenKind::KwFor: return "for";
    case TokenKind::LParen: return "(";
    case TokenKind::RParen: return ")";
    case TokenKind::LBrace: return "{";
    case TokenKind::RBrace: return "}";
    case TokenKind::LBracket: return "[";
    case TokenKind::RBracket: return "]";
    case TokenKind::Comma: return ",";
    case TokenKind::Semi: return ";";
    case TokenKind::Colon: return ":";
    case TokenKind::Dot: return ".";
    case TokenKind::Arrow: return "->";
    case TokenKind::Assign: return "=";
    case TokenKind::Plus: return "+";
    case TokenKind::Minus: return "-";
    case TokenKind::Star: return "*";
    case TokenKind::Slash: return "/";
    case TokenKind::Caret: return "^";
    case TokenKind::Lt: return "<";
    case TokenKind::Le: return "<=";
    case TokenKind::Gt: return ">";
    case TokenKind::Ge: return ">=";
    case TokenKind::EqEq: return "==";
    case TokenKind::Ne: return "!=";
    case TokenKind::Pipe: return "|";
    case TokenKind::Amp: return "&";
    case TokenKind::Backslash: return "\\";
    case TokenKind::DotDot: return "..";
  }
  return "?";
}

std::string describe_token(const Token& tok) {
  constexpr std::size_t kMaxShown = 32;
  std::string shown(tok.text.substr(0, kMaxShown));
  if (tok.text.size() > kMaxShown) shown += "...";
  if (tok.kind == TokenKind::Ident) return "identifier '" + shown + "'";
  if (tok.kind == TokenKind::Number) return "number '" + shown + "'";
  if (tok.kind == TokenKind::String) return "string \"" + shown + "\"";
  if (tok.kind == TokenKind::Eof || tok.kind == TokenKind::Error) return token_kind_spelling(tok.kind);
  return std::string("'") + token_kind_spelling(tok.kind) + "'";
}

namespace {

bool is_digit(unsigned char c) { return c >= '0' && c <= '9'; }
bool is_ident_start(unsigned char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_ident_char(unsigned char c) { return is_ident_start(c) || is_digit(c); }
bool is_space(unsigned char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// Length of the valid UTF-8 sequence at p (rejecting overlongs, surrogates,
// > U+10FFFF), or 0 when the bytes there are not valid UTF-8.
std::size_t utf8_length(std::string_view s, std::size_t i, char32_t* cp) {
  auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  unsigned char c = b(0);
  std::size_t len = 0;
  char32_t v = 0;
  if (c >= 0xC2 && c <= 0xDF) { len = 2; v = c & 0x1Fu; }
  else if (c >= 0xE0 && c <= 0xEF) { len = 3; v = c & 0x0Fu; }
  else if (c >= 0xF0 && c <= 0xF4) { len = 4; v = c & 0x07u; }
  else return 0;
  if (i + len > s.size()) return 0;
  for (std::size_t k = 1; k < len; ++k) {
    if ((b(k) & 0xC0u) != 0x80u) return 0;
    v = (v << 6) | (b(k) & 0x3Fu);
  }
  if ((len == 3 && v < 0x800) || (len == 4 && (v < 0x10000 || v > 0x10FFFF)) || (v >= 0xD800 && v <= 0xDFFF)) return 0;
  *cp = v;
  return len;
}

}  // namespace

class Lexer::Impl {
 public:
  Impl(const SourceManager& sources, FileId file, DiagEngine& diags)
      : file_(file), text_(sources.file(file).text()), diags_(diags) {}

  Token next() {
    while (tokens_.empty() && pos_ < text_.size() && !diags_.limit_reached()) step();
    if (!tokens_.empty()) {
      Token t = tokens_.back();
      tokens_.clear();
      return t;
    }
    std::size_t end = text_.size();
    while (end > 0 && is_space(at(end - 1))) --end;
    return Token{TokenKind::Eof, span(end, end), {}, 0.0};
  }

 private:
  unsigned char at(std::size_t i) const { return i < text_.size() ? static_cast<unsigned char>(text_[i]) : 0; }
  Span span(std::size_t b, std::size_t e) const {
    return Span{file_, static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(e)};
  }
  void push(TokenKind k, std::size_t b, std::size_t e) {
    tokens_.push_back(Token{k, span(b, e), text_.substr(b, e - b), 0.0});
  }

  void step() {
    unsigned char c = at(pos_);
    if (is_space(c)) { ++pos_; return; }
    if (c == '/' && at(pos_ + 1) == '/') return line_comment();
    if (c == '/' && at(pos_ + 1) == '*') return block_comment();
    if (is_digit(c) || (c == '.' && is_digit(at(pos_ + 1)))) return number();
    if (is_ident_start(c)) return ident();
    if (c == '"') return string();
    if (punct()) return;
    bad_run();
  }

  // Checks the bytes of a comment: any valid UTF-8 is fine, NUL and invalid UTF-8 are not.
  void check_comment_bytes(std::size_t b, std::size_t e) {
    std::size_t i = b;
    while (i < e) {
      unsigned char c = at(i);
      char32_t cp = 0;
      if (c == 0) {
        std::size_t j = i;
        while (j < e && at(j) == 0) ++j;
        diags_.error(DiagKind::InvalidCharacter, span(i, j), "NUL byte in source");
        i = j;
      } else if (c < 0x80) {
        ++i;
      } else if (std::size_t len = utf8_length(text_, i, &cp); len > 0) {
        i += len;
      } else {
        std::size_t j = i + 1;
        while (j < e && at(j) >= 0x80 && utf8_length(text_, j, &cp) == 0) ++j;
        diags_.error(DiagKind::InvalidUtf8, span(i, j), fmt::format("invalid UTF-8 byte 0x{:02X} in comment", c));
        i = j;
      }
    }
  }

  void line_comment() {
    std::size_t b = pos_;
    std::size_t nl = text_.find('\n', pos_);
    pos_ = nl == std::string_view::npos ? text_.size() : nl;
    check_comment_bytes(b + 2, pos_);
  }

  void block_comment() {
    std::size_t b = pos_;
    std::size_t close = text_.find("*/", pos_ + 2);
    if (close == std::string_view::npos) {
      diags_.error(DiagKind::UnterminatedComment, span(b, b + 2), "unterminated block comment: missing '*/'");
      check_comment_bytes(b + 2, text_.size());
      pos_ = text_.size();
      return;
    }
    check_comment_bytes(b + 2, close);
    pos_ = close + 2;
  }

  void number() {
    std::size_t b = pos_;
    std::size_t i = pos_;
    while (is_digit(at(i))) ++i;
    if (at(i) == '.' && is_digit(at(i + 1))) {
      ++i;
      while (is_digit(at(i))) ++i;
    }
    const char* problem = nullptr;
    if (at(i) == 'e' || at(i) == 'E') {
      std::size_t j = i + 1;
      if (at(j) == '+' || at(j) == '-') ++j;
      if (is_digit(at(j))) {
        i = j;
        while (is_digit(at(i))) ++i;
      } else {
        i = j;
        problem = "exponent has no digits";
      }
    }
    // `1.2.3`, `12abc`, `1e5x`: glued-on junk makes the whole thing one bad number.
    if (is_ident_char(at(i)) || (at(i) == '.' && is_digit(at(i + 1)))) {
      while (is_ident_char(at(i)) || (at(i) == '.' && is_digit(at(i + 1)))) ++i;
      if (problem == nullptr) problem = "unexpected characters in number";
    }
    pos_ = i;
    push(TokenKind::Number, b, i);
    std::string_view lit = text_.substr(b, i - b);
    if (problem != nullptr) {
      diags_.error(DiagKind::MalformedNumber, span(b, i), fmt::format("malformed number '{}': {}", shorten(lit), problem));
      return;
    }
    double v = 0.0;
    auto res = std::from_chars(lit.data(), lit.data() + lit.size(), v, std::chars_format::general);
    if (res.ec == std::errc::result_out_of_range) {
      if (decimal_magnitude(lit) > 0) {
        diags_.error(DiagKind::NumberOutOfRange, span(b, i),
                     fmt::format("number '{}' is too large for a double", shorten(lit)));
        return;
      }
      v = 0.0;  // underflow: the nearest double is zero
    } else if (res.ec != std::errc() || res.ptr != lit.data() + lit.size()) {
      diags_.error(DiagKind::MalformedNumber, span(b, i), fmt::format("malformed number '{}'", shorten(lit)));
      return;
    }
    const DecimalBounds bounds = decimal_bounds(lit);
    if (!std::isfinite(bounds.hi)) {  // between the largest double and the overflow threshold
      diags_.error(DiagKind::NumberOutOfRange, span(b, i),
                   fmt::format("number '{}' is too large for a double", shorten(lit)));
      return;
    }
    tokens_.back().number = v;
    tokens_.back().number_lo = bounds.lo;
    tokens_.back().number_hi = bounds.hi;
  }

  static std::string shorten(std::string_view s) {
    constexpr std::size_t kMax = 24;
    if (s.size() <= kMax) return std::string(s);
    return std::string(s.substr(0, kMax)) + "...";
  }

  // Roughly log10 of a literal from_chars found out of range: > 0 means overflow.
  static long long decimal_magnitude(std::string_view lit) {
    std::size_t i = 0;
    long long mag = 0;
    bool seen_nonzero = false;
    for (; i < lit.size() && is_digit(static_cast<unsigned char>(lit[i])); ++i) {
      if (lit[i] != '0') seen_nonzero = true;
      if (seen_nonzero && mag < 1'000'000) ++mag;
    }
    if (i < lit.size() && lit[i] == '.') {
      for (++i; i < lit.size() && is_digit(static_cast<unsigned char>(lit[i])); ++i) {
        if (seen_nonzero) continue;
        if (lit[i] != '0') seen_nonzero = true;
        else if (mag > -1'000'000) --mag;
      }
    }
    if (i < lit.size() && (lit[i] == 'e' || lit[i] == 'E')) {
      ++i;
      bool neg = false;
      if (i < lit.size() && (lit[i] == '+' || lit[i] == '-')) neg = lit[i++] == '-';
      long long e = 0;
      for (; i < lit.size(); ++i) {
        if (e < 1'000'000'000) e = e * 10 + (lit[i] - '0');
      }
      mag += neg ? -e : e;
    }
    return mag;
  }

  void ident() {
    std::size_t b = pos_;
    while (is_ident_char(at(pos_))) ++pos_;
    std::string_view w = text_.substr(b, pos_ - b);
    push(keyword(w), b, pos_);
  }

  static TokenKind keyword(std::string_view w) {
    struct Kw { std::string_view text; TokenKind kind; };
    static constexpr Kw kKeywords[] = {
        {"import", TokenKind::KwImport}, {"param", TokenKind::KwParam}, {"let", TokenKind::KwLet},
        {"fn", TokenKind::KwFn},         {"scene", TokenKind::KwScene}, {"shape", TokenKind::KwShape},
        {"in", TokenKind::KwIn},         {"if", TokenKind::KwIf},       {"then", TokenKind::KwThen},
        {"else", TokenKind::KwElse},     {"and", TokenKind::KwAnd},     {"or", TokenKind::KwOr},
        {"not", TokenKind::KwNot},       {"true", TokenKind::KwTrue},   {"false", TokenKind::KwFalse},
        {"bounds", TokenKind::KwBounds}, {"for", TokenKind::KwFor},     {"xor", TokenKind::KwXor},
    };
    for (const Kw& k : kKeywords) {
      if (k.text == w) return k.kind;
    }
    return TokenKind::Ident;
  }

  void string() {
    std::size_t b = pos_;
    std::size_t i = pos_ + 1;
    while (i < text_.size() && at(i) != '"' && at(i) != '\n') {
      i = classify(i, true) == Bad::None ? i + 1 : report_bad(i, true);
    }
    if (at(i) != '"' || i >= text_.size()) {
      std::size_t e = i;
      if (e > b && text_[e - 1] == '\r') --e;
      diags_.error(DiagKind::UnterminatedString, span(b, e), "unterminated string: missing closing '\"'");
      pos_ = i;
      push(TokenKind::Error, b, e);  // already reported: the parser stays quiet about it
      return;
    }
    pos_ = i + 1;
    tokens_.push_back(Token{TokenKind::String, span(b, pos_), text_.substr(b + 1, i - b - 1), 0.0});
  }

  bool punct() {
    unsigned char c = at(pos_);
    unsigned char n = at(pos_ + 1);
    auto one = [&](TokenKind k) { push(k, pos_, pos_ + 1); ++pos_; return true; };
    auto two = [&](TokenKind k) { push(k, pos_, pos_ + 2); pos_ += 2; return true; };
    switch (c) {
      case '(': return one(TokenKind::LParen);
      case ')': return one(TokenKind::RParen);
      case '{': return one(TokenKind::LBrace);
      case '}': return one(TokenKind::RBrace);
      case '[': return one(TokenKind::LBracket);
      case ']': return one(TokenKind::RBracket);
      case ',': return one(TokenKind::Comma);
      case ';': return one(TokenKind::Semi);
      case ':': return one(TokenKind::Colon);
      case '.': return n == '.' ? two(TokenKind::DotDot) : one(TokenKind::Dot);
      case '+': return one(TokenKind::Plus);
      case '*': return one(TokenKind::Star);
      case '/': return one(TokenKind::Slash);
      case '^': return one(TokenKind::Caret);
      case '|': return one(TokenKind::Pipe);
      case '&': return one(TokenKind::Amp);
      case '\\': return one(TokenKind::Backslash);
      case '-': return n == '>' ? two(TokenKind::Arrow) : one(TokenKind::Minus);
      case '=': return n == '=' ? two(TokenKind::EqEq) : one(TokenKind::Assign);
      case '<': return n == '=' ? two(TokenKind::Le) : one(TokenKind::Lt);
      case '>': return n == '=' ? two(TokenKind::Ge) : one(TokenKind::Gt);
      case '!': return n == '=' ? two(TokenKind::Ne) : false;
      default: return false;
    }
  }

  enum class Bad { None, Char, Utf8 };

  // What is wrong with the byte at i; outside strings, ASCII with no meaning ('@') is bad too.
  Bad classify(std::size_t i, bool in_string) const {
    unsigned char c = at(i);
    char32_t cp = 0;
    if (c >= 0x80) return utf8_length(text_, i, &cp) > 0 ? Bad::Char : Bad::Utf8;
    if (c == 0 || (c < 0x20 && !is_space(c)) || c == 0x7F) return Bad::Char;
    if (!in_string && is_meaningless_ascii(c)) return Bad::Char;
    return Bad::None;
  }

  // Past the character at i: a whole valid UTF-8 sequence, else one byte.
  std::size_t char_end(std::size_t i) const {
    char32_t cp = 0;
    std::size_t len = at(i) >= 0x80 ? utf8_length(text_, i, &cp) : 1;
    return i + (len > 0 ? len : 1);
  }

  // Reports the bad character at b and the run of same-kind ones after it as
  // one error (garbage gives one error, not hundreds); returns the run's end.
  std::size_t report_bad(std::size_t b, bool in_string) {
    Bad kind = classify(b, in_string);
    if (kind == Bad::None) kind = Bad::Char;  // defensive: callers only pass bad bytes
    std::size_t end = char_end(b);
    while (end < text_.size() && classify(end, in_string) == kind && !(in_string && at(end) == '"')) end = char_end(end);
    unsigned char c = at(b);
    char32_t cp = 0;
    std::string msg;
    if (kind == Bad::Utf8) {
      msg = fmt::format("invalid UTF-8 byte 0x{:02X}", c);
    } else if (c == 0) {
      msg = "NUL byte in source";
    } else if (c >= 0x80) {
      utf8_length(text_, b, &cp);
      msg = fmt::format("non-ASCII character U+{:04X} is only allowed in comments", static_cast<std::uint32_t>(cp));
    } else if (c < 0x20 || c == 0x7F) {
      msg = fmt::format("invalid control character 0x{:02X}", c);
    } else if (c == '!') {
      msg = "unexpected character '!' (use 'not' for negation, '!=' for inequality)";
    } else {
      msg = fmt::format("unexpected character '{}'", static_cast<char>(c));
    }
    diags_.error(kind == Bad::Utf8 ? DiagKind::InvalidUtf8 : DiagKind::InvalidCharacter, span(b, end), std::move(msg));
    return end;
  }

  static bool is_meaningless_ascii(unsigned char c) {
    return c == '@' || c == '#' || c == '$' || c == '%' || c == '?' || c == '~' || c == '`' || c == '\'' || c == '!';
  }

  void bad_run() {
    std::size_t b = pos_;
    pos_ = report_bad(b, false);
    push(TokenKind::Error, b, pos_);
  }

  FileId file_;
  std::string_view text_;
  DiagEngine& diags_;
  std::size_t pos_ = 0;
  std::vector<Token> tokens_;  // what the last step() produced (at most one)
};

Lexer::Lexer(const SourceManager& sources, FileId file, DiagEngine& diags)
    : impl_(std::make_unique<Impl>(sources, file, diags)) {}
Lexer::~Lexer() = default;
Token Lexer::next() { return impl_->next(); }

std::vector<Token> lex(const SourceManager& sources, FileId file, DiagEngine& diags) {
  Lexer lexer(sources, file, diags);
  std::vector<Token> out;
  do {
    out.push_back(lexer.next());
  } while (out.back().kind != TokenKind::Eof);
  return out;
}

}  // namespace csg::fe
