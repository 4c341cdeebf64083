#include "compiler/frontend/parser.hpp"

#include <algorithm>
#include <fmt/format.h>

#include "compiler/frontend/lexer.hpp"

namespace csg::fe {
namespace {

// Thrown after an error has been reported; caught where the parser resynchronizes.
struct ParseAbort {};

// An expression and the height of its tree (a leaf is 1).
struct P {
  ExprPtr e;
  std::uint32_t h = 0;
};

Span join(Span a, Span b) { return Span{a.file, a.begin, std::max(a.end, b.end)}; }

bool is_item_keyword(TokenKind k) {
  return k == TokenKind::KwImport || k == TokenKind::KwParam || k == TokenKind::KwLet || k == TokenKind::KwFn ||
         k == TokenKind::KwScene;
}
bool is_opener(TokenKind k) { return k == TokenKind::LParen || k == TokenKind::LBrace || k == TokenKind::LBracket; }
bool is_closer(TokenKind k) { return k == TokenKind::RParen || k == TokenKind::RBrace || k == TokenKind::RBracket; }

class Parser {
 public:
  Parser(const SourceManager& sources, FileId file, DiagEngine& diags)
      : file_(file), diags_(diags), lexer_(sources, file, diags) {
    toks_.push_back(lexer_.next());
  }

  Module module() {
    Module m;
    m.file = file_;
    while (!at(TokenKind::Eof) && !diags_.limit_reached()) {
      std::size_t start = pos_;
      try {
        if (!is_item_keyword(tok().kind)) {
          fail(DiagKind::ExpectedItem, "expected an item (import, param, let, fn or scene)");
        }
        m.items.push_back(item());
      } catch (const ParseAbort&) {
        if (pos_ == start) advance();
        sync_top();
      }
    }
    return m;
  }

  Module expression_module() {
    Module m;
    m.file = file_;
    SceneItem s;
    s.name = "main";
    try {
      P e = expr();
      if (!at(TokenKind::Eof)) fail(DiagKind::ExpectedToken, "expected end of expression");
      s.value = std::move(e.e);
    } catch (const ParseAbort&) {
      s.value = std::make_unique<NumberExpr>(tok().span, 0.0);
    }
    s.span = s.value->span;
    s.name_span = Span{file_, s.span.begin, s.span.begin};
    m.items.emplace_back(std::move(s));
    return m;
  }

 private:
  // ---- tokens ----
  // toks_ holds what was lexed so far; toks_[pos_] always exists.
  const Token& tok() const { return toks_[pos_]; }
  const Token& peek() {
    if (pos_ + 1 == toks_.size() && toks_.back().kind != TokenKind::Eof) toks_.push_back(lexer_.next());
    return toks_[std::min(pos_ + 1, toks_.size() - 1)];
  }
  bool at(TokenKind k) const { return tok().kind == k; }
  Token advance() {
    Token t = tok();
    if (t.kind == TokenKind::Eof) return t;  // never past Eof
    if (pos_ + 1 == toks_.size()) toks_.push_back(lexer_.next());
    ++pos_;
    return t;
  }
  bool accept(TokenKind k) {
    if (!at(k)) return false;
    advance();
    return true;
  }
  Token expect(TokenKind k, const char* where) {
    if (!at(k)) fail(DiagKind::ExpectedToken, fmt::format("expected '{}' {}", token_kind_spelling(k), where));
    return advance();
  }
  Token expect_ident(const char* what) {
    if (!at(TokenKind::Ident)) fail(DiagKind::ExpectedToken, fmt::format("expected {}", what));
    return advance();
  }

  // ---- errors ----
  // One mistake, one error: nothing is reported at an Error token (the lexer
  // did) or at a token where an error was already reported.
  Diagnostic* report(DiagKind kind, Span span, std::string msg) {
    if (at(TokenKind::Error) || (reported_ && pos_ <= last_error_pos_)) return nullptr;
    reported_ = true;
    last_error_pos_ = pos_;
    return &diags_.error(kind, span, std::move(msg));
  }
  [[noreturn]] void fail_span(DiagKind kind, Span span, std::string msg) {
    report(kind, span, std::move(msg));
    throw ParseAbort{};
  }
  // "<what>, found <current token>" at the current token.
  [[noreturn]] void fail(DiagKind kind, const std::string& what) {
    fail_span(kind, tok().span, what + ", found " + describe_token(tok()));
  }

  // Skips to the next item after an error at the top level.
  void sync_top() {
    int depth = 0;
    while (!at(TokenKind::Eof)) {
      TokenKind k = tok().kind;
      if (is_item_keyword(k) && (k != TokenKind::KwLet || depth <= 0)) return;
      if (k == TokenKind::Semi && depth <= 0) {
        advance();
        return;
      }
      if (is_opener(k)) ++depth;
      if (is_closer(k)) --depth;
      advance();
    }
  }

  // Skips inside a block: to its '}' (not consumed), or past the ';' ending a
  // let when at_let; stops at item keywords too (a '}' is probably missing).
  void sync_block(bool at_let) {
    int depth = 0;
    while (!at(TokenKind::Eof)) {
      TokenKind k = tok().kind;
      if (is_item_keyword(k) && k != TokenKind::KwLet) return;
      if (depth == 0) {
        if (k == TokenKind::RBrace) return;
        if (at_let && k == TokenKind::KwLet) return;
        if (at_let && k == TokenKind::Semi) {
          advance();
          return;
        }
      }
      if (is_opener(k)) ++depth;
      if (is_closer(k) && depth > 0) --depth;
      advance();
    }
  }

  // ---- nesting limits ----
  class Nest {
   public:
    explicit Nest(Parser& p) : p_(p) {
      if (p_.depth_ >= kMaxNesting) {
        p_.fail_span(DiagKind::NestingTooDeep, p_.tok().span,
                     fmt::format("expression is nested too deeply (more than {} levels)", kMaxNesting));
      }
      ++p_.depth_;
    }
    ~Nest() { --p_.depth_; }
    Nest(const Nest&) = delete;
    Nest& operator=(const Nest&) = delete;

   private:
    Parser& p_;
  };

  P node(ExprPtr e, std::uint32_t h) {
    if (h > kMaxExprHeight) {
      fail_span(DiagKind::NestingTooDeep, e->span,
                fmt::format("expression is too deeply nested (more than {} levels; a chain of operators "
                            "counts one level per operator): split it with 'let'",
                            kMaxExprHeight));
    }
    return P{std::move(e), h};
  }

  // `in` is a comparison, except in a param's default value (`param r = 1 in [0, 2];`).
  class AllowIn {
   public:
    AllowIn(Parser& p, bool allow) : p_(p), saved_(p.allow_in_) { p_.allow_in_ = allow; }
    ~AllowIn() { p_.allow_in_ = saved_; }
    AllowIn(const AllowIn&) = delete;
    AllowIn& operator=(const AllowIn&) = delete;

   private:
    Parser& p_;
    bool saved_;
  };

  // ---- items ----
  Item item() {
    switch (tok().kind) {
      case TokenKind::KwImport: return import_item();
      case TokenKind::KwParam: return param_item();
      case TokenKind::KwLet: return let_decl("after let declaration");
      case TokenKind::KwFn: return fn_item();
      case TokenKind::KwScene: return scene_item();
      case TokenKind::Eof: case TokenKind::Error: case TokenKind::Ident: case TokenKind::Number:
      case TokenKind::String: case TokenKind::KwShape: case TokenKind::KwIn: case TokenKind::KwIf:
      case TokenKind::KwThen: case TokenKind::KwElse: case TokenKind::KwAnd: case TokenKind::KwOr:
      case TokenKind::KwXor:
      case TokenKind::KwNot: case TokenKind::KwTrue: case TokenKind::KwFalse: case TokenKind::KwBounds:
      case TokenKind::LParen: case TokenKind::RParen: case TokenKind::LBrace: case TokenKind::RBrace:
      case TokenKind::LBracket: case TokenKind::RBracket: case TokenKind::Comma: case TokenKind::Semi:
      case TokenKind::Colon: case TokenKind::Dot: case TokenKind::Arrow: case TokenKind::Assign:
      case TokenKind::Plus: case TokenKind::Minus: case TokenKind::Star: case TokenKind::Slash:
      case TokenKind::Caret: case TokenKind::Lt: case TokenKind::Le: case TokenKind::Gt: case TokenKind::Ge:
      case TokenKind::EqEq: case TokenKind::Ne: case TokenKind::Pipe: case TokenKind::Amp:
      case TokenKind::Backslash: case TokenKind::KwFor: case TokenKind::DotDot:
        break;
    }
    fail(DiagKind::ExpectedItem, "expected an item (import, param, let, fn or scene)");
  }

  ImportItem import_item() {
    ImportItem it;
    Token kw = advance();
    if (at(TokenKind::Ident)) {
      Token first = advance();
      it.module = std::string(first.text);
      it.target_span = first.span;
      while (accept(TokenKind::Dot)) {
        Token part = expect_ident("a module name after '.'");
        it.module += '.';
        it.module += part.text;
        it.target_span = join(it.target_span, part.span);
      }
    } else if (at(TokenKind::String)) {
      Token s = advance();
      it.path = std::string(s.text);
      it.target_span = s.span;
      if (it.path.empty()) fail_span(DiagKind::ExpectedToken, s.span, "expected a file path, found an empty string");
    } else {
      fail(DiagKind::ExpectedToken, "expected a module name or a \"file.csg\" string after 'import'");
    }
    Token semi = expect(TokenKind::Semi, "after import");
    it.span = join(kw.span, semi.span);
    return it;
  }

  ParamItem param_item() {
    ParamItem it;
    Token kw = advance();
    Token name = expect_ident("a parameter name after 'param'");
    it.name = std::string(name.text);
    it.name_span = name.span;
    expect(TokenKind::Assign, "after parameter name");
    {
      AllowIn no_in(*this, false);
      it.default_value = expr().e;
    }
    expect(TokenKind::KwIn, "after the parameter's default value (a param needs a range: 'in [lo, hi]')");
    expect(TokenKind::LBracket, "after 'in'");
    it.lo = expr().e;
    expect(TokenKind::Comma, "between the bounds of the parameter's range");
    it.hi = expr().e;
    expect(TokenKind::RBracket, "after the parameter's range");
    Token semi = expect(TokenKind::Semi, "after param declaration");
    it.span = join(kw.span, semi.span);
    return it;
  }

  LetDecl let_decl(const char* semi_where, std::uint32_t* height = nullptr) {
    LetDecl d;
    Token kw = advance();
    Token name = expect_ident("a name after 'let'");
    d.name = std::string(name.text);
    d.name_span = name.span;
    if (accept(TokenKind::Colon)) {
      auto [t, s] = type();
      d.annotated = t;
      d.type_span = s;
    }
    expect(TokenKind::Assign, "in let declaration");
    P v = expr();
    if (height != nullptr) *height = v.h;
    d.value = std::move(v.e);
    Token semi = expect(TokenKind::Semi, semi_where);
    d.span = join(kw.span, semi.span);
    return d;
  }

  FnItem fn_item() {
    FnItem it;
    Token kw = advance();
    Token name = expect_ident("a function name after 'fn'");
    it.name = std::string(name.text);
    it.name_span = name.span;
    expect(TokenKind::LParen, "after function name");
    while (!at(TokenKind::RParen)) {
      it.params.push_back(fn_param());
      if (!accept(TokenKind::Comma)) break;
    }
    if (!at(TokenKind::RParen)) fail(DiagKind::ExpectedToken, "expected ',' or ')' after function parameter");
    advance();
    if (accept(TokenKind::Arrow)) {
      auto [t, s] = type();
      it.return_type = t;
      it.return_type_span = s;
    }
    if (accept(TokenKind::Assign)) {
      it.body = expr().e;
      Token semi = expect(TokenKind::Semi, "after function body");
      it.span = join(kw.span, semi.span);
    } else if (at(TokenKind::LBrace)) {
      it.body = block().e;
      it.span = join(kw.span, it.body->span);
    } else {
      fail(DiagKind::ExpectedToken, "expected '=' or '{' after function signature");
    }
    return it;
  }

  FnParam fn_param() {
    FnParam p;
    Token name = expect_ident("a parameter name");
    p.name = std::string(name.text);
    p.name_span = name.span;
    expect(TokenKind::Colon, "after parameter name (parameters are written 'name: type')");
    auto [t, s] = type();
    p.type = t;
    p.type_span = s;
    if (accept(TokenKind::Assign)) p.default_value = expr().e;
    return p;
  }

  SceneItem scene_item() {
    SceneItem it;
    Token kw = advance();
    Token name = expect_ident("a scene name after 'scene'");
    it.name = std::string(name.text);
    it.name_span = name.span;
    if (accept(TokenKind::KwBounds)) {
      expect(TokenKind::LParen, "after 'bounds'");
      it.bounds_lo = expr().e;
      expect(TokenKind::Comma, "between the two corners of the scene bounds");
      it.bounds_hi = expr().e;
      expect(TokenKind::RParen, "after scene bounds");
    }
    expect(TokenKind::Assign, it.bounds_lo ? "after scene bounds" : "after scene name");
    it.value = expr().e;
    Token semi = expect(TokenKind::Semi, "after scene declaration");
    it.span = join(kw.span, semi.span);
    return it;
  }

  // type := base ('[' ']')?  -- an array of num, vecN or shape.
  std::pair<Type, Span> type() {
    auto [t, s] = base_type();
    if (!at(TokenKind::LBracket)) return {t, s};
    advance();
    Token close = expect(TokenKind::RBracket, "after '[' in an array type ('num[]')");
    Span all = join(s, close.span);
    Type a = array_of(t);
    if (a == Type::Error)
      fail_span(DiagKind::ExpectedType, all,
                fmt::format("there are no arrays of {} (only of num, vec2, vec3, vec4 and shape)", type_name(t)));
    return {a, all};
  }

  std::pair<Type, Span> base_type() {
    const Token& t = tok();
    if (t.kind == TokenKind::KwShape) return {Type::Shape, advance().span};
    if (t.kind == TokenKind::Ident) {
      struct Named { std::string_view name; Type type; };
      static constexpr Named kTypes[] = {{"num", Type::Num},   {"bool", Type::Bool}, {"vec2", Type::Vec2},
                                         {"vec3", Type::Vec3}, {"vec4", Type::Vec4}, {"material", Type::Material}};
      for (const Named& n : kTypes) {
        if (n.name == t.text) return {n.type, advance().span};
      }
    }
    fail(DiagKind::ExpectedType, "expected a type (num, bool, vec2, vec3, vec4, shape or material, or an array: num[])");
  }

  // ---- expressions ----
  P expr() {
    Nest nest(*this);
    if (!at(TokenKind::KwIf)) return chain(0);  // level 0: or
    Token kw = advance();
    P c = expr();
    if (at(TokenKind::Assign))
      fail(DiagKind::ExpectedToken, "expected 'then' after 'if' condition (equality is '==': HyperFun's 'a = 1' is 'a == 1' here)");
    expect(TokenKind::KwThen, "after 'if' condition");
    P a = expr();
    expect(TokenKind::KwElse, "after 'then' branch ('if' needs an 'else')");
    P b = expr();
    Span s = join(kw.span, b.e->span);
    std::uint32_t h = 1 + std::max({c.h, a.h, b.h});
    return node(std::make_unique<IfExpr>(s, std::move(c.e), std::move(a.e), std::move(b.e)), h);
  }

  // Left-associative levels, loosest first; `not` and comparisons sit between 1 and 2.
  static constexpr int kAndLevel = 1, kUnionLevel = 2, kMulLevel = 6;

  bool binary_op_at(int level, BinaryOp* op) const {
    TokenKind k = tok().kind;
    struct Entry { int level; TokenKind kind; BinaryOp op; };
    static constexpr Entry kOps[] = {
        {0, TokenKind::KwOr, BinaryOp::Or},        {0, TokenKind::KwXor, BinaryOp::Xor},
        {1, TokenKind::KwAnd, BinaryOp::And},
        {2, TokenKind::Pipe, BinaryOp::Union},     {3, TokenKind::Amp, BinaryOp::Intersect},
        {4, TokenKind::Backslash, BinaryOp::Difference}, {5, TokenKind::Plus, BinaryOp::Add},
        {5, TokenKind::Minus, BinaryOp::Sub},      {6, TokenKind::Star, BinaryOp::Mul},
        {6, TokenKind::Slash, BinaryOp::Div},
    };
    for (const Entry& e : kOps) {
      if (e.level == level && e.kind == k) {
        *op = e.op;
        return true;
      }
    }
    return false;
  }

  P below(int level) {
    if (level == kAndLevel) return not_expr();
    if (level == kMulLevel) return unary();
    return chain(level + 1);
  }

  // A loop per level, not a recursion per operand: `a + a + ...` is iterative.
  P chain(int level) {
    P lhs = below(level);
    BinaryOp op{};
    while (binary_op_at(level, &op)) {
      Token t = advance();
      P rhs = below(level);
      lhs = binary(op, t.span, std::move(lhs), std::move(rhs));
    }
    return lhs;
  }

  P binary(BinaryOp op, Span op_span, P lhs, P rhs) {
    Span s = join(lhs.e->span, rhs.e->span);
    std::uint32_t h = 1 + std::max(lhs.h, rhs.h);
    return node(std::make_unique<BinaryExpr>(s, op, op_span, std::move(lhs.e), std::move(rhs.e)), h);
  }

  P not_expr() {
    std::vector<Token> nots;
    while (at(TokenKind::KwNot)) nots.push_back(advance());
    P e = comparison();
    for (auto it = nots.rbegin(); it != nots.rend(); ++it) {
      Span s = join(it->span, e.e->span);
      std::uint32_t h = e.h + 1;
      e = node(std::make_unique<UnaryExpr>(s, UnaryOp::Not, std::move(e.e)), h);
    }
    return e;
  }

  bool comparison_at(BinaryOp* op) const {
    switch (tok().kind) {
      case TokenKind::Lt: *op = BinaryOp::Lt; return true;
      case TokenKind::Le: *op = BinaryOp::Le; return true;
      case TokenKind::Gt: *op = BinaryOp::Gt; return true;
      case TokenKind::Ge: *op = BinaryOp::Ge; return true;
      case TokenKind::EqEq: *op = BinaryOp::Eq; return true;
      case TokenKind::Ne: *op = BinaryOp::Ne; return true;
      case TokenKind::KwIn: *op = BinaryOp::In; return allow_in_;
      case TokenKind::Eof: case TokenKind::Error: case TokenKind::Ident: case TokenKind::Number:
      case TokenKind::String: case TokenKind::KwImport: case TokenKind::KwParam: case TokenKind::KwLet:
      case TokenKind::KwFn: case TokenKind::KwScene: case TokenKind::KwShape: case TokenKind::KwIf:
      case TokenKind::KwThen: case TokenKind::KwElse: case TokenKind::KwAnd: case TokenKind::KwOr:
      case TokenKind::KwXor:
      case TokenKind::KwNot: case TokenKind::KwTrue: case TokenKind::KwFalse: case TokenKind::KwBounds:
      case TokenKind::LParen: case TokenKind::RParen: case TokenKind::LBrace: case TokenKind::RBrace:
      case TokenKind::LBracket: case TokenKind::RBracket: case TokenKind::Comma: case TokenKind::Semi:
      case TokenKind::Colon: case TokenKind::Dot: case TokenKind::Arrow: case TokenKind::Assign:
      case TokenKind::Plus: case TokenKind::Minus: case TokenKind::Star: case TokenKind::Slash:
      case TokenKind::Caret: case TokenKind::Pipe: case TokenKind::Amp: case TokenKind::Backslash:
      case TokenKind::KwFor: case TokenKind::DotDot:
        break;
    }
    return false;
  }

  // Comparisons do not chain: `a < b < c` is reported, and parsed on as
  // `(a < b) < c` so the rest of the item is still checked.
  P comparison() {
    P lhs = chain(kUnionLevel);
    BinaryOp op{};
    bool first = true;
    while (comparison_at(&op)) {
      if (!first) {
        report(DiagKind::ChainedComparison, tok().span,
               fmt::format("comparisons do not chain: '{}' cannot follow another comparison; "
                           "combine them with 'and'",
                           token_kind_spelling(tok().kind)));
      }
      first = false;
      Token t = advance();
      P rhs = chain(kUnionLevel);
      lhs = binary(op, t.span, std::move(lhs), std::move(rhs));
    }
    return lhs;
  }

  P unary() {
    std::vector<Token> minuses;
    while (at(TokenKind::Minus)) minuses.push_back(advance());
    P e = power();
    for (auto it = minuses.rbegin(); it != minuses.rend(); ++it) {
      Span s = join(it->span, e.e->span);
      std::uint32_t h = e.h + 1;
      e = node(std::make_unique<UnaryExpr>(s, UnaryOp::Neg, std::move(e.e)), h);
    }
    return e;
  }

  // power := postfix ('^' unary)?  -- right associative through unary.
  P power() {
    P base = postfix();
    if (!at(TokenKind::Caret)) return base;
    Token t = advance();
    Nest nest(*this);
    P exponent = unary();
    return binary(BinaryOp::Pow, t.span, std::move(base), std::move(exponent));
  }

  P postfix() {
    P e = primary();
    for (;;) {
      if (at(TokenKind::LParen)) {
        e = call(std::move(e));
      } else if (at(TokenKind::LBracket)) {
        Token open = advance();
        AllowIn in(*this, true);
        P index = expr();
        if (!at(TokenKind::RBracket)) fail_with_open(open, "expected ']' after the index");
        Token close = advance();
        Span s = join(e.e->span, close.span);
        std::uint32_t h = 1 + std::max(e.h, index.h);
        e = node(std::make_unique<IndexExpr>(s, std::move(e.e), std::move(index.e)), h);
      } else if (at(TokenKind::Dot)) {
        advance();
        Token field = expect_ident("a field name after '.'");
        Span s = join(e.e->span, field.span);
        std::uint32_t h = e.h + 1;
        e = node(std::make_unique<MemberExpr>(s, std::move(e.e), std::string(field.text), field.span), h);
      } else {
        return e;
      }
    }
  }

  P call(P callee) {
    Token open = advance();
    AllowIn in(*this, true);
    std::vector<Arg> args;
    std::uint32_t h = callee.h;
    while (!at(TokenKind::RParen)) {
      Arg a;
      if (at(TokenKind::Ident) && peek().kind == TokenKind::Colon) {
        Token name = advance();
        advance();
        a.name = std::string(name.text);
        a.name_span = name.span;
      }
      P v = expr();
      if (at(TokenKind::KwFor)) {
        // `sum(e for i in 0..n)` folds the array `[e for i in 0..n]`: its only argument.
        if (!args.empty() || a.name) fail(DiagKind::ExpectedToken, "expected ',' or ')' after call argument ('for' makes the only argument of a call)");
        const Span start = v.e->span;
        v = comprehension(std::move(v), start);
        h = std::max(h, v.h);
        a.value = std::move(v.e);
        args.push_back(std::move(a));
        if (!at(TokenKind::RParen)) fail_with_open(open, "expected ')' after the 'for' clauses of a fold");
        break;
      }
      h = std::max(h, v.h);
      a.value = std::move(v.e);
      args.push_back(std::move(a));
      if (!accept(TokenKind::Comma)) break;
    }
    if (!at(TokenKind::RParen)) {
      fail_with_open(open, "expected ',' or ')' after call argument");
    }
    Token close = advance();
    Span s = join(callee.e->span, close.span);
    return node(std::make_unique<CallExpr>(s, std::move(callee.e), std::move(args)), h + 1);
  }

  // An error about a missing closer, with a note at the opener it would match.
  [[noreturn]] void fail_with_open(const Token& open, const std::string& what) {
    Diagnostic* d = report(DiagKind::ExpectedToken, tok().span, what + ", found " + describe_token(tok()));
    if (d != nullptr) d->notes.push_back(Note{open.span, fmt::format("to match this '{}'", open.text)});
    throw ParseAbort{};
  }

  P primary() {
    const Token& t = tok();
    switch (t.kind) {
      case TokenKind::Number: {
        Token n = advance();
        return P{std::make_unique<NumberExpr>(n.span, n.number, n.number_lo, n.number_hi), 1};
      }
      case TokenKind::KwTrue:
      case TokenKind::KwFalse: {
        Token b = advance();
        return P{std::make_unique<BoolExpr>(b.span, b.kind == TokenKind::KwTrue), 1};
      }
      case TokenKind::Ident: {
        Token n = advance();
        return P{std::make_unique<NameExpr>(n.span, std::string(n.text)), 1};
      }
      case TokenKind::LParen: {
        Token open = advance();
        AllowIn in(*this, true);
        P e = expr();
        if (!at(TokenKind::RParen)) fail_with_open(open, "expected ')'");
        advance();
        return e;
      }
      case TokenKind::KwShape: {
        Token kw = advance();
        if (!at(TokenKind::LBrace)) fail(DiagKind::ExpectedToken, "expected '{' after 'shape'");
        P body = block();
        Span s = join(kw.span, body.e->span);
        std::uint32_t h = body.h + 1;
        return node(std::make_unique<ShapeLitExpr>(s, std::move(body.e)), h);
      }
      case TokenKind::LBrace:
        return block();
      case TokenKind::LBracket:
        return array();
      case TokenKind::KwIf:
        fail(DiagKind::ExpectedExpression,
             "expected an expression (an 'if' expression must be put in parentheses here)");
      case TokenKind::Eof: case TokenKind::Error: case TokenKind::String: case TokenKind::KwImport:
      case TokenKind::KwParam: case TokenKind::KwLet: case TokenKind::KwFn: case TokenKind::KwScene:
      case TokenKind::KwIn: case TokenKind::KwThen: case TokenKind::KwElse: case TokenKind::KwAnd:
      case TokenKind::KwOr: case TokenKind::KwXor: case TokenKind::KwNot: case TokenKind::KwBounds:
      case TokenKind::RParen:
      case TokenKind::RBrace: case TokenKind::RBracket: case TokenKind::Comma:
      case TokenKind::Semi: case TokenKind::Colon: case TokenKind::Dot: case TokenKind::Arrow:
      case TokenKind::Assign: case TokenKind::Plus: case TokenKind::Minus: case TokenKind::Star:
      case TokenKind::Slash: case TokenKind::Caret: case TokenKind::Lt: case TokenKind::Le: case TokenKind::Gt:
      case TokenKind::Ge: case TokenKind::EqEq: case TokenKind::Ne: case TokenKind::Pipe: case TokenKind::Amp:
      case TokenKind::Backslash: case TokenKind::KwFor: case TokenKind::DotDot:
        break;
    }
    fail(DiagKind::ExpectedExpression, "expected an expression");
  }

  // array := '[' expr (',' expr)* ','? ']' | '[' expr for_clause+ ']'
  P array() {
    Token open = advance();
    Nest nest(*this);
    AllowIn in(*this, true);
    if (at(TokenKind::RBracket))
      fail(DiagKind::ExpectedExpression, "expected an array element (an array has at least one)");
    P first = expr();
    if (at(TokenKind::KwFor)) {
      P c = comprehension(std::move(first), open.span);
      if (!at(TokenKind::RBracket)) fail_with_open(open, "expected ']' after the 'for' clauses");
      Token close = advance();
      c.e->span = join(open.span, close.span);
      return c;
    }
    std::vector<ExprPtr> elements;
    std::uint32_t h = first.h;
    elements.push_back(std::move(first.e));
    while (accept(TokenKind::Comma) && !at(TokenKind::RBracket)) {
      P e = expr();
      h = std::max(h, e.h);
      elements.push_back(std::move(e.e));
    }
    if (!at(TokenKind::RBracket)) fail_with_open(open, "expected ',' or ']' after an array element");
    Token close = advance();
    return node(std::make_unique<ArrayLitExpr>(join(open.span, close.span), std::move(elements)), h + 1);
  }

  // for_clause := 'for' IDENT 'in' (csg_expr '..' csg_expr | csg_expr)
  P comprehension(P element, Span start) {
    std::vector<ForClause> clauses;
    std::uint32_t h = element.h;
    while (at(TokenKind::KwFor)) {
      ForClause c;
      Token kw = advance();
      Token name = expect_ident("a loop variable after 'for'");
      c.name = std::string(name.text);
      c.name_span = name.span;
      expect(TokenKind::KwIn, "after the loop variable ('for i in 0..n' or 'for c in array')");
      AllowIn no_in(*this, false);
      P first = chain(kUnionLevel);
      h = std::max(h, first.h);
      Span end = first.e->span;
      if (accept(TokenKind::DotDot)) {
        P hi = chain(kUnionLevel);
        h = std::max(h, hi.h);
        end = hi.e->span;
        c.lo = std::move(first.e);
        c.hi = std::move(hi.e);
      } else {
        c.array = std::move(first.e);
      }
      c.span = join(kw.span, end);
      clauses.push_back(std::move(c));
    }
    Span s = join(start, clauses.back().span);
    return node(std::make_unique<ComprehensionExpr>(s, std::move(element.e), std::move(clauses)), h + 1);
  }

  // block := '{' let* expr '}'. Errors inside are recovered from here.
  P block() {
    Token open = advance();
    AllowIn in(*this, true);
    std::vector<LetDecl> lets;
    std::uint32_t h = 0;
    while (at(TokenKind::KwLet)) {
      std::size_t start = pos_;
      try {
        std::uint32_t let_h = 0;
        LetDecl d = let_decl("after let declaration", &let_h);
        h = std::max(h, let_h);
        lets.push_back(std::move(d));
      } catch (const ParseAbort&) {
        if (at(TokenKind::Eof) || diags_.limit_reached()) throw;
        sync_block(true);
        if (pos_ == start) advance();
      }
    }
    P result;
    try {
      result = expr();
      if (!at(TokenKind::RBrace)) {
        fail_with_open(open, at(TokenKind::Semi) ? "expected '}' after the block's result (no ';' after it)"
                                                 : "expected '}' after the block's result");
      }
    } catch (const ParseAbort&) {
      if (at(TokenKind::Eof) || diags_.limit_reached()) throw;
      sync_block(false);
      if (!at(TokenKind::RBrace)) fail_with_open(open, "expected '}'");
    }
    Token close = advance();
    if (!result.e) result = P{std::make_unique<NumberExpr>(close.span, 0.0), 1};  // after an error
    h = std::max(h, result.h);
    Span s = join(open.span, close.span);
    return node(std::make_unique<BlockExpr>(s, std::move(lets), std::move(result.e)), h + 1);
  }

  FileId file_;
  DiagEngine& diags_;
  Lexer lexer_;
  std::vector<Token> toks_;
  std::size_t pos_ = 0;
  std::uint32_t depth_ = 0;
  bool allow_in_ = true;
  bool reported_ = false;
  std::size_t last_error_pos_ = 0;
};

}  // namespace

Module parse_module(const SourceManager& sources, FileId file, DiagEngine& diags) {
  return Parser(sources, file, diags).module();
}

Module parse_expression_module(const SourceManager& sources, FileId file, DiagEngine& diags) {
  return Parser(sources, file, diags).expression_module();
}

}  // namespace csg::fe
