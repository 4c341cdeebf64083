#include "compiler/ir/parser.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "compiler/ir/verifier.hpp"

namespace csg::ir {

std::string format_parse_error(const ParseError& e) {
  return std::to_string(e.line) + ":" + std::to_string(e.col) + ": " + e.message;
}

namespace {

enum class Tok { Ident, Value, Number, String, Punct, Newline, End, Bad };

struct Token {
  Tok kind;
  std::string text;  // Value: the digits; String: the decoded text; Bad: the message
  int line, col;
};

bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::vector<Token> lex(std::string_view s) {
  std::vector<Token> out;
  std::size_t i = 0;
  int line = 1;
  std::size_t line_start = 0;
  auto col = [&](std::size_t at) { return static_cast<int>(at - line_start) + 1; };
  while (i < s.size()) {
    const char c = s[i];
    const std::size_t start = i;
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
    } else if (c == '#') {
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (c == '\n') {
      out.push_back({Tok::Newline, "", line, col(i)});
      ++i;
      ++line;
      line_start = i;
    } else if (c == '%') {
      ++i;
      while (i < s.size() && is_digit(s[i])) ++i;
      if (i == start + 1)
        out.push_back({Tok::Bad, "expected a value number after '%'", line, col(start)});
      else
        out.push_back({Tok::Value, std::string(s.substr(start + 1, i - start - 1)), line, col(start)});
    } else if (is_alpha(c)) {
      while (i < s.size() && (is_alpha(s[i]) || is_digit(s[i]))) ++i;
      out.push_back({Tok::Ident, std::string(s.substr(start, i - start)), line, col(start)});
    } else if (is_digit(c) || c == '.' || c == '+' || c == '-') {
      ++i;
      std::string_view rest = s.substr(start);
      if (rest[0] == '+' || rest[0] == '-') rest.remove_prefix(1);
      const bool hex = rest.size() >= 2 && rest[0] == '0' && (rest[1] == 'x' || rest[1] == 'X');
      while (i < s.size()) {
        const char d = s[i];
        const char prev = s[i - 1];
        const bool exp_sign = (d == '+' || d == '-') &&
                              (hex ? (prev == 'p' || prev == 'P') : (prev == 'e' || prev == 'E'));
        if (is_alpha(d) || is_digit(d) || d == '.' || exp_sign) ++i;
        else break;
      }
      out.push_back({Tok::Number, std::string(s.substr(start, i - start)), line, col(start)});
    } else if (c == '"') {
      ++i;
      std::string text;
      bool closed = false;
      while (i < s.size() && s[i] != '\n') {
        if (s[i] == '"') { closed = true; ++i; break; }
        if (s[i] == '\\' && i + 1 < s.size()) {
          const char e = s[i + 1];
          text += e == 'n' ? '\n' : e;
          i += 2;
        } else {
          text += s[i++];
        }
      }
      if (closed) out.push_back({Tok::String, text, line, col(start)});
      else out.push_back({Tok::Bad, "unterminated string", line, col(start)});
    } else if (c == '(' || c == ')' || c == ',' || c == '=' || c == '[' || c == ']' || c == '{' ||
               c == '}') {
      out.push_back({Tok::Punct, std::string(1, c), line, col(start)});
      ++i;
    } else {
      out.push_back({Tok::Bad, "unexpected character", line, col(start)});
      ++i;
    }
  }
  out.push_back({Tok::Newline, "", line, col(i)});
  out.push_back({Tok::End, "", line, col(i)});
  return out;
}

struct Fail {};  // unwinds one statement; the error is already recorded

struct Loc { int line, col; };

class Parser {
 public:
  explicit Parser(std::vector<Token> toks) : t_(std::move(toks)) {}

  ParseResult run(const ParseOptions& opt) {
    header();
    while (peek().kind != Tok::End && errors_.size() < kMaxErrors) {
      try {
        statement();
      } catch (const Fail&) {
        skip_line();
      }
    }
    ParseResult r;
    if (errors_.empty() && opt.verify) verify();
    r.errors = std::move(errors_);
    if (r.errors.empty()) r.module = std::move(m_);
    return r;
  }

 private:
  static constexpr std::size_t kMaxErrors = 50;

  const Token& peek() const { return t_[p_]; }
  const Token& next() {
    const Token& k = t_[p_];
    if (k.kind != Tok::End) ++p_;
    return k;
  }
  bool is_punct(char c) const { return peek().kind == Tok::Punct && peek().text[0] == c; }
  bool is_word(const char* w) const { return peek().kind == Tok::Ident && peek().text == w; }

  void error_at(int line, int col, std::string msg) {
    if (errors_.size() < kMaxErrors) errors_.push_back({line, col, std::move(msg)});
  }
  [[noreturn]] void fail(const Token& at, std::string msg) {
    if (at.kind == Tok::Bad) msg = at.text;
    error_at(at.line, at.col, std::move(msg));
    throw Fail{};
  }
  static std::string describe(const Token& k) {
    switch (k.kind) {
      case Tok::Ident: return "'" + k.text + "'";
      case Tok::Value: return "'%" + k.text + "'";
      case Tok::Number: return "'" + k.text + "'";
      case Tok::String: return "a string";
      case Tok::Punct: return "'" + k.text + "'";
      case Tok::Newline: return "end of line";
      case Tok::End: return "end of input";
      case Tok::Bad: return "'" + k.text + "'";
    }
    return "?";
  }

  void skip_line() {
    while (peek().kind != Tok::Newline && peek().kind != Tok::End) next();
    if (peek().kind == Tok::Newline) next();
  }
  void expect_punct(char c) {
    if (!is_punct(c)) fail(peek(), std::string("expected '") + c + "', got " + describe(peek()));
    next();
  }
  void expect_word(const char* w) {
    if (!is_word(w)) fail(peek(), std::string("expected '") + w + "', got " + describe(peek()));
    next();
  }
  void expect_eol() {
    if (peek().kind != Tok::Newline)
      fail(peek(), "expected end of line, got " + describe(peek()));
    next();
  }
  std::string ident(const char* what) {
    if (peek().kind != Tok::Ident) fail(peek(), std::string("expected ") + what + ", got " + describe(peek()));
    return next().text;
  }

  double number() {
    const Token& k = peek();
    if (k.kind != Tok::Number && !(k.kind == Tok::Ident && (k.text == "inf" || k.text == "nan")))
      fail(k, "expected a number, got " + describe(k));
    next();
    std::string_view s = k.text;
    bool neg = false;
    if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
      neg = s[0] == '-';
      s.remove_prefix(1);
    }
    double v = 0;
    if (s == "inf") {
      v = std::numeric_limits<double>::infinity();
    } else if (s == "nan") {
      v = std::numeric_limits<double>::quiet_NaN();
    } else {
      auto fmt = std::chars_format::general;
      if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
        fmt = std::chars_format::hex;
        s.remove_prefix(2);
      }
      if (s.empty() || !(is_digit(s[0]) || s[0] == '.' || (fmt == std::chars_format::hex && is_alpha(s[0]))))
        fail(k, "bad number '" + k.text + "'");
      auto r = std::from_chars(s.data(), s.data() + s.size(), v, fmt);
      if (r.ec == std::errc::result_out_of_range) fail(k, "number out of range '" + k.text + "'");
      if (r.ec != std::errc() || r.ptr != s.data() + s.size()) fail(k, "bad number '" + k.text + "'");
    }
    return neg ? -v : v;
  }

  std::int64_t integer(const char* what) {
    const Token& k = peek();
    if (k.kind != Tok::Number) fail(k, std::string("expected ") + what + ", got " + describe(k));
    next();
    std::string_view s = k.text;
    if (!s.empty() && s[0] == '+') s.remove_prefix(1);
    std::int64_t v = 0;
    auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec == std::errc::result_out_of_range) fail(k, "integer out of range '" + k.text + "'");
    if (r.ec != std::errc() || r.ptr != s.data() + s.size() || s.empty())
      fail(k, std::string("expected ") + what + ", got " + describe(k));
    return v;
  }

  void header() {
    while (peek().kind == Tok::Newline) next();
    try {
      expect_word("csgir");
      const Token& at = peek();
      const std::int64_t v = integer("a version number");
      if (v != 1) fail(at, "unsupported csgir version " + std::to_string(v) + " (expected 1)");
      expect_eol();
    } catch (const Fail&) {
      skip_line();
    }
  }

  void statement() {
    const Token& k = peek();
    if (k.kind == Tok::Newline) { next(); return; }
    if (is_word("param")) return param();
    if (is_word("material")) return material();
    if (is_word("scene")) return scene(false);
    if (is_word("shape")) return scene(true);
    fail(k, "expected 'param', 'material', 'scene' or 'shape', got " + describe(k));
  }

  void param() {
    next();
    ParamInfo p;
    p.name = ident("a param name");
    for (const ParamInfo& q : m_.params)
      if (q.name == p.name) fail(t_[p_ - 1], "duplicate param '" + p.name + "'");
    expect_punct('=');
    p.default_value = number();
    expect_word("in");
    expect_punct('[');
    p.lo = number();
    expect_punct(',');
    p.hi = number();
    expect_punct(']');
    expect_eol();
    m_.params.push_back(std::move(p));
  }

  void material() {
    next();
    const Token& at = peek();
    const std::int64_t id = integer("a material id");
    if (id < 0 || static_cast<std::uint64_t>(id) != m_.materials.size())
      fail(at, "material ids must be 0, 1, 2, ... in order: expected " +
                   std::to_string(m_.materials.size()));
    MaterialInfo mat;
    if (peek().kind != Tok::String) fail(peek(), "expected a material name string, got " + describe(peek()));
    mat.name = next().text;
    expect_word("color");
    expect_punct('(');
    for (int i = 0; i < 3; ++i) {
      if (i) expect_punct(',');
      mat.color[i] = number();
    }
    expect_punct(')');
    expect_word("specular");
    mat.specular = number();
    expect_word("shininess");
    mat.shininess = number();
    expect_word("reflect");
    mat.reflect = number();
    expect_word("transparency");
    mat.transparency = number();
    expect_eol();
    m_.materials.push_back(std::move(mat));
  }

  void skip_block() {
    while (peek().kind != Tok::End && !is_punct('}')) next();
    if (is_punct('}')) next();
  }

  // A scene, or (shape) a shape that instances place: `shape "NAME" {`.
  void scene(bool shape) {
    const Token& kw = next();
    Function fn;
    std::vector<Loc> locs;
    in_shape_ = shape;
    try {
      const Token& name_tok = peek();
      if (shape) {
        if (peek().kind != Tok::String) fail(peek(), "expected a shape name string, got " + describe(peek()));
        fn.name = next().text;
        if (shape_names_.count(fn.name)) fail(name_tok, "duplicate shape '" + fn.name + "'");
      } else {
        fn.name = ident("a scene name");
        if (scene_names_.count(fn.name)) fail(name_tok, "duplicate scene '" + fn.name + "'");
      }
      if (!shape && is_word("bounds")) {
        next();
        fn.bounds_declared = true;
        expect_punct('(');
        for (int i = 0; i < 6; ++i) {
          if (i) expect_punct(',');
          (i < 3 ? fn.bounds_lo[i] : fn.bounds_hi[i - 3]) = number();
        }
        expect_punct(')');
      }
      expect_punct('{');
      expect_eol();
    } catch (const Fail&) {
      skip_block();
      return;
    }
    (shape ? shape_names_ : scene_names_).insert(fn.name);
    Body body;
    while (true) {
      const Token& k = peek();
      if (k.kind == Tok::End) {
        error_at(kw.line, kw.col, "scene '" + fn.name + "' has no closing '}'");
        return;
      }
      if (is_punct('}')) {
        next();
        break;
      }
      try {
        body_line(fn, body, locs);
      } catch (const Fail&) {
        body.defining.reset();
        skip_line();
      }
    }
    expect_eol_or_end();
    for (const Use& u : body.pending)
      error_at(u.line, u.col,
               (body.names.count(u.name) ? "use of %" + u.text + " before its definition"
                                         : "undefined value %" + u.text));
    if (!body.field) error_at(kw.line, kw.col, "scene '" + fn.name + "' has no 'field' line");
    if (!body.material) error_at(kw.line, kw.col, "scene '" + fn.name + "' has no 'material' line");
    if (!body.surface) fn.surface = fn.field;  // optional: the field unless it says otherwise
    (shape ? m_.shapes : m_.scenes).push_back(std::move(fn));
    (shape ? shape_locs_ : scene_locs_).push_back({kw.line, kw.col});
    (shape ? shape_instr_locs_ : instr_locs_).push_back(std::move(locs));
  }

  // `instance SHAPE at(x, y, z) rotate(r0, ..., r8) scale S material M`.
  void instance_line(Function& fn) {
    const Token& kw = next();
    if (in_shape_) fail(kw, "an 'instance' line belongs in a scene, not a shape");
    render::Placement pl;
    const Token& at = peek();
    const std::int64_t shape = integer("a shape index");
    if (shape < 0 || shape > 0xffffffffLL) fail(at, "a shape index must be 0 or more");
    pl.shape = static_cast<std::uint32_t>(shape);
    const auto numbers = [&](const char* word, double* out, int n) {
      expect_word(word);
      expect_punct('(');
      for (int i = 0; i < n; ++i) {
        if (i) expect_punct(',');
        out[i] = number();
      }
      expect_punct(')');
    };
    numbers("at", pl.translation, 3);
    numbers("rotate", pl.rotation, 9);
    expect_word("scale");
    pl.scale = number();
    expect_word("material");
    const Token& mat = peek();
    pl.material = integer("a material id or -1");
    if (pl.material < -1) fail(mat, "an instance's material is an id or -1 (the shape's own)");
    expect_eol();
    fn.instances.push_back(pl);
  }

  void expect_eol_or_end() {
    if (peek().kind == Tok::Newline) { next(); return; }
    if (peek().kind == Tok::End) return;
    error_at(peek().line, peek().col, "expected end of line after '}', got " + describe(peek()));
    skip_line();
  }

  struct Use { std::uint64_t name; std::string text; int line, col; };
  struct Body {
    std::map<std::uint64_t, ValueId> names;
    std::vector<Use> pending;
    bool field = false, material = false, surface = false;
    std::optional<std::uint64_t> defining;  // the value of the line being read
  };

  std::uint64_t value_name(const Token& k) {
    std::uint64_t v = 0;
    auto r = std::from_chars(k.text.data(), k.text.data() + k.text.size(), v);
    if (r.ec != std::errc()) fail(k, "value number out of range");
    return v;
  }

  ValueId use(Body& b, const Token& k) {
    const std::uint64_t n = value_name(k);
    if (b.defining == n) fail(k, "use of %" + k.text + " in its own definition");
    auto it = b.names.find(n);
    if (it != b.names.end()) return it->second;
    b.pending.push_back({n, k.text, k.line, k.col});
    return 0;
  }

  void body_line(Function& fn, Body& b, std::vector<Loc>& locs) {
    const Token& k = peek();
    if (k.kind == Tok::Newline) { next(); return; }
    if (is_word("field") || is_word("material") || is_word("surface")) {
      const bool is_field = k.text == "field", is_material = k.text == "material";
      next();
      bool& seen = is_field ? b.field : is_material ? b.material : b.surface;
      if (seen) fail(k, "duplicate '" + k.text + "' line");
      if (peek().kind != Tok::Value) fail(peek(), "expected a value, got " + describe(peek()));
      const ValueId v = use(b, next());
      expect_eol();
      seen = true;
      (is_field ? fn.field : is_material ? fn.material : fn.surface) = v;
      return;
    }
    if (is_word("instance")) return instance_line(fn);
    if (is_word("colour")) {
      next();
      if (fn.colour) fail(k, "duplicate 'colour' line");
      std::array<ValueId, 4> c{};
      for (std::size_t i = 0; i < c.size(); ++i) {
        if (i > 0) expect_punct(',');
        if (peek().kind != Tok::Value) fail(peek(), "expected a value, got " + describe(peek()));
        c[i] = use(b, next());
      }
      expect_eol();
      fn.colour = c;
      return;
    }
    if (k.kind != Tok::Value)
      fail(k, "expected '%N = op ...', 'field', 'material', 'surface', 'colour' or '}', got " + describe(k));
    next();
    const std::uint64_t name = value_name(k);
    if (b.names.count(name)) fail(k, "value %" + k.text + " is defined twice");
    // Defined from here on even if the rest of the line fails, so that
    // one bad line does not make every later use an error too.
    b.names[name] = static_cast<ValueId>(fn.instrs.size());
    b.defining = name;
    expect_punct('=');
    const Token& op_tok = peek();
    const std::string op_name = ident("an op name");
    const auto op = op_from_name(op_name);
    if (!op) fail(op_tok, "unknown op '" + op_name + "'");
    Instr in{*op};
    operands(b, in, op_tok);
    expect_eol();
    b.defining.reset();
    fn.instrs.push_back(in);
    locs.push_back({k.line, k.col});
  }

  // Operands are a comma-separated list of %values and numbers; what each op
  // wants is checked after reading the whole list so counts are reported whole.
  void operands(Body& b, Instr& in, const Token& op_tok) {
    std::vector<std::size_t> items;  // token indices
    if (peek().kind != Tok::Newline) {
      while (true) {
        const Token& k = peek();
        const bool word_num = k.kind == Tok::Ident && (k.text == "inf" || k.text == "nan");
        if (k.kind != Tok::Value && k.kind != Tok::Number && !word_num)
          fail(k, "expected an operand, got " + describe(k));
        items.push_back(p_);
        next();
        if (!is_punct(',')) break;
        next();
      }
    }
    const OpInfo& info = op_info(in.op);
    const bool has_int = in.op == Op::Param || in.op == Op::BConst || in.op == Op::Pown;
    const bool has_num = in.op == Op::Const;
    const std::size_t want = static_cast<std::size_t>(info.arity) + (has_int || has_num ? 1u : 0u);
    if (items.size() != want)
      fail(op_tok, std::string("'") + info.name + "' takes " + std::to_string(want) +
                       (want == 1 ? " operand" : " operands") + ", got " + std::to_string(items.size()));
    const std::size_t save = p_;
    for (std::size_t i = 0; i < items.size(); ++i) {
      p_ = items[i];
      const Token& k = peek();
      const bool imm_slot = (has_int || has_num) && i + 1 == items.size();
      if (!imm_slot) {
        if (k.kind != Tok::Value) fail(k, "expected a %value, got " + describe(k));
        in.args[i] = use(b, k);
      } else if (has_num) {
        in.imm = number();
      } else {
        in.iimm = integer(in.op == Op::Pown ? "an integer exponent" : "an integer");
      }
    }
    p_ = save;
    // An inexact constant: `const 0.7 [0.69999999999999996, 0.70000000000000007]`.
    if (has_num && is_punct('[')) {
      next();
      in.lo = number();
      expect_punct(',');
      in.hi = number();
      expect_punct(']');
      if (!(in.lo < in.hi)) fail(op_tok, "a constant's enclosure [lo, hi] needs lo < hi");
    }
  }

  void verify() {
    for (const Problem& pr : verify_module(m_)) {
      Loc at{1, 1};
      for (std::size_t s = 0; s < m_.scenes.size(); ++s) {
        if (pr.scene.empty() || m_.scenes[s].name != pr.scene) continue;
        at = scene_locs_[s];
        if (pr.instr && *pr.instr < instr_locs_[s].size()) at = instr_locs_[s][*pr.instr];
        break;
      }
      for (std::size_t s = 0; s < m_.shapes.size() && !pr.scene.empty(); ++s) {
        if (m_.shapes[s].name != pr.scene) continue;
        at = shape_locs_[s];
        if (pr.instr && *pr.instr < shape_instr_locs_[s].size()) at = shape_instr_locs_[s][*pr.instr];
        break;
      }
      error_at(at.line, at.col, pr.message);
    }
  }

  std::vector<Token> t_;
  std::size_t p_ = 0;
  Module m_;
  std::vector<ParseError> errors_;
  std::set<std::string> scene_names_;
  std::vector<Loc> scene_locs_;
  std::set<std::string> shape_names_;
  std::vector<Loc> shape_locs_;
  std::vector<std::vector<Loc>> shape_instr_locs_;
  bool in_shape_ = false;
  std::vector<std::vector<Loc>> instr_locs_;
};

}  // namespace

ParseResult parse_module(std::string_view text, const ParseOptions& options) {
  return Parser(lex(text)).run(options);
}

}  // namespace csg::ir
