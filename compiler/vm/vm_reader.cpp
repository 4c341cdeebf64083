#include "compiler/vm/vm_reader.hpp"

#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "compiler/frontend/decimal.hpp"
#include "compiler/ir/builder.hpp"

namespace csg::vm {
namespace {

enum class Kind { VarX, VarY, VarZ, Const, Unary, Binary, Compare, Mod, Round, Not, And, Or };

struct Opcode {
  const char* name;
  Kind kind;
  ir::Op op;  // the IR op for Unary and Binary
};

// fidget's opcode names (every one its Context::from_text reads, and recip,
// which its printers write). compare, mod, round, not, and, or have no IR op
// of their own.
constexpr Opcode kOpcodes[] = {
    {"var-x", Kind::VarX, ir::Op::X},          {"var-y", Kind::VarY, ir::Op::Y},
    {"var-z", Kind::VarZ, ir::Op::Z},          {"const", Kind::Const, ir::Op::Const},
    {"add", Kind::Binary, ir::Op::Add},        {"sub", Kind::Binary, ir::Op::Sub},
    {"mul", Kind::Binary, ir::Op::Mul},        {"div", Kind::Binary, ir::Op::Div},
    {"min", Kind::Binary, ir::Op::Min},        {"max", Kind::Binary, ir::Op::Max},
    {"atan2", Kind::Binary, ir::Op::Atan2},    {"neg", Kind::Unary, ir::Op::Neg},
    {"square", Kind::Unary, ir::Op::Sqr},      {"sqrt", Kind::Unary, ir::Op::Sqrt},
    {"abs", Kind::Unary, ir::Op::Abs},         {"exp", Kind::Unary, ir::Op::Exp},
    {"ln", Kind::Unary, ir::Op::Log},          {"sin", Kind::Unary, ir::Op::Sin},
    {"cos", Kind::Unary, ir::Op::Cos},         {"compare", Kind::Compare, ir::Op::Sign},
    {"mod", Kind::Mod, ir::Op::Mod},           {"floor", Kind::Unary, ir::Op::Floor},
    {"ceil", Kind::Unary, ir::Op::Ceil},       {"round", Kind::Round, ir::Op::Trunc},
    {"tan", Kind::Unary, ir::Op::Tan},         {"asin", Kind::Unary, ir::Op::Asin},
    {"acos", Kind::Unary, ir::Op::Acos},       {"atan", Kind::Unary, ir::Op::Atan},
    {"recip", Kind::Unary, ir::Op::Recip},     {"not", Kind::Not, ir::Op::Select},
    {"and", Kind::And, ir::Op::Select},        {"or", Kind::Or, ir::Op::Select},
};

int operand_count(Kind k) {
  switch (k) {
    case Kind::VarX:
    case Kind::VarY:
    case Kind::VarZ: return 0;
    case Kind::Const:
    case Kind::Unary:
    case Kind::Round:
    case Kind::Not: return 1;
    case Kind::Binary:
    case Kind::Compare:
    case Kind::Mod:
    case Kind::And:
    case Kind::Or: return 2;
  }
  return 0;
}

const Opcode* find_opcode(std::string_view name) {
  for (const Opcode& o : kOpcodes)
    if (name == o.name) return &o;
  return nullptr;
}

// [+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?
bool is_plain_decimal(std::string_view s) {
  std::size_t i = 0;
  auto digits = [&] {
    const std::size_t b = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    return i - b;
  };
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (i < s.size() && s[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == s.size();
}

struct Token {
  std::string_view text;
  std::uint32_t begin;
};

class Reader {
 public:
  Reader(const fe::SourceManager& sources, fe::FileId file, fe::DiagEngine& diags)
      : file_(file), text_(sources.file(file).text()), diags_(diags), b_(fn_) {}

  std::optional<ir::Module> run() {
    std::uint32_t pos = 0;
    while (pos < text_.size() && !diags_.limit_reached()) {
      std::size_t nl = text_.find('\n', pos);
      if (nl == std::string_view::npos) nl = text_.size();
      line(pos, static_cast<std::uint32_t>(nl));
      pos = static_cast<std::uint32_t>(nl + 1);
    }
    if (!diags_.has_errors() && !last_) {
      diags_.error(fe::DiagKind::EmptyFile, span(0, 0), "the .vm file has no instructions");
    }
    if (diags_.has_errors()) return std::nullopt;
    fn_.name = "main";
    fn_.bounds_declared = true;  // docs/vm.md: [-1, 1]^3
    for (int a = 0; a < 3; ++a) {
      fn_.bounds_lo[a] = -1;
      fn_.bounds_hi[a] = 1;
    }
    fn_.field = *last_;
    fn_.surface = *last_;
    fn_.material = b_.constant(0);
    ir::Module m;
    ir::MaterialInfo default_material;
    default_material.name = "default";
    m.materials.push_back(default_material);
    m.scenes.push_back(std::move(fn_));
    return m;
  }

 private:
  fe::Span span(std::uint32_t b, std::uint32_t e) const { return fe::Span{file_, b, e}; }
  fe::Span span(const Token& t) const {
    return span(t.begin, t.begin + static_cast<std::uint32_t>(t.text.size()));
  }

  // Splits [b, e) at blanks; false (reported) on a byte no token may hold.
  bool split(std::uint32_t b, std::uint32_t e, std::vector<Token>& out) {
    std::uint32_t i = b;
    while (i < e) {
      const unsigned char c = static_cast<unsigned char>(text_[i]);
      if (c == ' ' || c == '\t' || c == '\r') {
        ++i;
        continue;
      }
      const std::uint32_t start = i;
      while (i < e) {
        const unsigned char d = static_cast<unsigned char>(text_[i]);
        if (d == ' ' || d == '\t' || d == '\r') break;
        if (d < 0x21 || d > 0x7e) {
          diags_.error(fe::DiagKind::InvalidCharacter, span(i, i + 1),
                       fmt::format("byte 0x{:02x} in a .vm line (names and numbers are printable ASCII)", d));
          return false;
        }
        ++i;
      }
      out.push_back({text_.substr(start, i - start), start});
    }
    return true;
  }

  void line(std::uint32_t b, std::uint32_t e) {
    std::uint32_t first = b;
    while (first < e && (text_[first] == ' ' || text_[first] == '\t' || text_[first] == '\r')) ++first;
    if (first == e || text_[first] == '#') return;  // blank or comment
    tokens_.clear();
    if (!split(first, e, tokens_)) return;
    const Token& name = tokens_[0];
    std::optional<ir::ValueId> value;
    bool ok = true;
    if (tokens_.size() < 2) {
      diags_.error(fe::DiagKind::ExpectedToken, span(name),
                   fmt::format("expected an opcode after '{}'", shorten(name.text)));
      ok = false;
    } else {
      value = instruction(tokens_[1], ok);
    }
    define(name, ok ? value : std::nullopt);
  }

  std::optional<ir::ValueId> instruction(const Token& opcode, bool& ok) {
    const Opcode* o = find_opcode(opcode.text);
    if (o == nullptr) {
      diags_.error(fe::DiagKind::UnknownOpcode, span(opcode),
                   fmt::format("unknown opcode '{}'", shorten(opcode.text)));
      ok = false;
      return std::nullopt;
    }
    const std::size_t given = tokens_.size() - 2;
    const int want = operand_count(o->kind);
    if (given != static_cast<std::size_t>(want)) {
      const Token& at = given > static_cast<std::size_t>(want) ? tokens_[2 + static_cast<std::size_t>(want)] : opcode;
      diags_.error(fe::DiagKind::ArityMismatch, span(at),
                   fmt::format("'{}' takes {} operand{}, found {}", o->name, want, want == 1 ? "" : "s", given));
      ok = false;
      return std::nullopt;
    }
    if (o->kind == Kind::Const) return constant(tokens_[2], ok);
    ir::ValueId args[2] = {0, 0};
    bool poisoned = false;  // an operand whose own line had an error: no second report
    for (int k = 0; k < want; ++k) {
      const Token& t = tokens_[2 + static_cast<std::size_t>(k)];
      auto it = names_.find(t.text);
      if (it == names_.end()) {
        diags_.error(fe::DiagKind::UnknownName, span(t),
                     fmt::format("'{}' is not defined on an earlier line", shorten(t.text)));
        ok = false;
      } else if (!it->second.value) {
        poisoned = true;
      } else {
        args[k] = *it->second.value;
      }
    }
    if (!ok || poisoned) {
      ok = ok && !poisoned;
      return std::nullopt;
    }
    switch (o->kind) {
      case Kind::VarX:
      case Kind::VarY:
      case Kind::VarZ: return b_.coord(o->op);
      case Kind::Const: return std::nullopt;  // handled above
      case Kind::Unary: return b_.op(o->op, args[0]);
      case Kind::Binary: return b_.op(o->op, args[0], args[1]);
      // -1, 0 or 1 as a < b, a = b, a > b: the sign of a - b, which rounding
      // never changes, and NaN when either is NaN (docs/vm.md).
      case Kind::Compare: return b_.op(ir::Op::Sign, b_.op(ir::Op::Sub, args[0], args[1]));
      // The Euclidean remainder, in [0, |b|) whatever b's sign: the IR's mod
      // (floored, b's sign) by |b|.
      case Kind::Mod: return b_.op(ir::Op::Mod, args[0], b_.op(ir::Op::Abs, args[1]));
      case Kind::Round: return round_half_away(args[0]);
      // fidget's logic on floats: 0 is false, anything else (NaN too) true.
      // not a = 1 if a = 0 else 0; and a b = a if a = 0 else b; or a b = a if
      // a != 0 else b.
      case Kind::Not: return b_.op(ir::Op::Select, is_zero(args[0]), b_.constant(1.0), b_.constant(0.0));
      case Kind::And: return b_.op(ir::Op::Select, is_zero(args[0]), args[0], args[1]);
      case Kind::Or: return b_.op(ir::Op::Select, b_.op(ir::Op::Ne, args[0], b_.constant(0.0)), args[0], args[1]);
    }
    return std::nullopt;
  }

  ir::ValueId is_zero(ir::ValueId a) { return b_.op(ir::Op::Eq, a, b_.constant(0.0)); }

  // Rust's f64::round, halves away from zero: trunc(a) + trunc(2 (a -
  // trunc(a))). The fraction and its double are exact in floating point, so
  // no rounding moves a value across a half (floor(a + 0.5) would, at
  // 0.49999999999999994 and past 2^52).
  ir::ValueId round_half_away(ir::ValueId a) {
    const ir::ValueId whole = b_.op(ir::Op::Trunc, a);
    const ir::ValueId frac = b_.op(ir::Op::Sub, a, whole);
    return b_.op(ir::Op::Add, whole, b_.op(ir::Op::Trunc, b_.op(ir::Op::Add, frac, frac)));
  }

  std::optional<ir::ValueId> constant(const Token& t, bool& ok) {
    if (!is_plain_decimal(t.text)) {
      diags_.error(fe::DiagKind::MalformedNumber, span(t),
                   fmt::format("malformed number '{}' (expected a decimal such as -1.5e-3)", shorten(t.text)));
      ok = false;
      return std::nullopt;
    }
    const fe::DecimalBounds bounds = fe::decimal_bounds(t.text);
    if (!std::isfinite(bounds.lo) || !std::isfinite(bounds.hi)) {
      diags_.error(fe::DiagKind::NumberOutOfRange, span(t),
                   fmt::format("number '{}' is too large for a double", shorten(t.text)));
      ok = false;
      return std::nullopt;
    }
    const std::string text(t.text);
    const double v = std::strtod(text.c_str(), nullptr);  // nearest (underflow included)
    return bounds.lo == bounds.hi ? b_.constant(v) : b_.constant(v, bounds.lo, bounds.hi);
  }

  void define(const Token& name, std::optional<ir::ValueId> value) {
    auto [it, fresh] = names_.try_emplace(name.text, Definition{name, value});
    if (!fresh) {
      auto& d = diags_.error(fe::DiagKind::Redefinition, span(name),
                             fmt::format("'{}' is already defined", shorten(name.text)));
      d.notes.push_back({span(it->second.name), "first defined here"});
      return;
    }
    last_ = value;
  }

  static std::string shorten(std::string_view s) {
    constexpr std::size_t kMax = 24;
    return s.size() <= kMax ? std::string(s) : std::string(s.substr(0, kMax)) + "...";
  }

  fe::FileId file_;
  std::string_view text_;
  fe::DiagEngine& diags_;
  ir::Function fn_;
  ir::Builder b_;
  std::vector<Token> tokens_;
  struct Definition {
    Token name;
    std::optional<ir::ValueId> value;  // nullopt: its line had an error (its users stay quiet)
  };
  std::unordered_map<std::string_view, Definition> names_;
  std::optional<ir::ValueId> last_;
};

}  // namespace

std::optional<ir::Module> read_vm(const fe::SourceManager& sources, fe::FileId file, fe::DiagEngine& diags) {
  return Reader(sources, file, diags).run();
}

}  // namespace csg::vm
