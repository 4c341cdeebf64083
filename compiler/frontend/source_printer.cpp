#include "compiler/frontend/source_printer.hpp"

#include <charconv>

namespace csg::fe {
namespace {

// Binding strength, loosest first, as parser.cpp's levels: an operand whose
// precedence is below what its position accepts is put in parentheses.
enum Prec : int {
  kIf, kOr, kAnd, kNot, kCompare, kUnion, kIntersect, kDifference, kAdd, kMul, kNeg, kPow, kPostfix, kPrimary,
};

Prec binary_prec(BinaryOp op) {
  switch (op) {
    case BinaryOp::Or: case BinaryOp::Xor: return kOr;
    case BinaryOp::And: return kAnd;
    case BinaryOp::Lt: case BinaryOp::Le: case BinaryOp::Gt: case BinaryOp::Ge:
    case BinaryOp::Eq: case BinaryOp::Ne: case BinaryOp::In:
      return kCompare;
    case BinaryOp::Union: return kUnion;
    case BinaryOp::Intersect: return kIntersect;
    case BinaryOp::Difference: return kDifference;
    case BinaryOp::Add: case BinaryOp::Sub: return kAdd;
    case BinaryOp::Mul: case BinaryOp::Div: return kMul;
    case BinaryOp::Pow: return kPow;
  }
  return kPrimary;
}

Prec prec(const Expr& e) {
  switch (e.kind) {
    case ExprKind::If: return kIf;
    case ExprKind::Unary: return static_cast<const UnaryExpr&>(e).op == UnaryOp::Not ? kNot : kNeg;
    case ExprKind::Binary: return binary_prec(static_cast<const BinaryExpr&>(e).op);
    case ExprKind::Call: case ExprKind::Member: case ExprKind::Index: return kPostfix;
    case ExprKind::Number: case ExprKind::Bool: case ExprKind::Name: case ExprKind::Block:
    case ExprKind::ShapeLit: case ExprKind::ArrayLit: case ExprKind::Comprehension:
      return kPrimary;
  }
  return kPrimary;
}

class Printer {
 public:
  std::string out;

  // `no_in`: inside a param's default value, where `in` ends the value
  // unless it is in parentheses, a call or a block.
  void expr(const Expr& e, int min_prec, bool no_in) {
    const bool is_in = e.kind == ExprKind::Binary && static_cast<const BinaryExpr&>(e).op == BinaryOp::In;
    if (prec(e) < min_prec || (no_in && is_in)) {
      out += '(';
      bare(e, false);
      out += ')';
    } else {
      bare(e, no_in);
    }
  }

  void module(const Module& m) {
    for (const Item& it : m.items) {
      std::visit([&](const auto& item) { this->item(item); }, it);
      out += '\n';
    }
  }

 private:
  void bare(const Expr& e, bool no_in) {
    switch (e.kind) {
      case ExprKind::Number: number(static_cast<const NumberExpr&>(e).value); break;
      case ExprKind::Bool: out += static_cast<const BoolExpr&>(e).value ? "true" : "false"; break;
      case ExprKind::Name: out += static_cast<const NameExpr&>(e).name; break;
      case ExprKind::Unary: {
        const auto& u = static_cast<const UnaryExpr&>(e);
        const bool neg = u.op == UnaryOp::Neg;
        out += neg ? "-" : "not ";
        expr(*u.operand, neg ? kNeg : kNot, no_in);
        break;
      }
      case ExprKind::Binary: {
        const auto& b = static_cast<const BinaryExpr&>(e);
        const int p = binary_prec(b.op);
        // Left-associative levels take their own level on the left; comparisons
        // do not chain; `^` is right-associative through unary minus.
        const int lhs = p == kCompare ? kUnion : p == kPow ? kPostfix : p;
        const int rhs = p == kCompare ? kUnion : p == kPow ? kNeg : p + 1;
        expr(*b.lhs, lhs, no_in);
        out += b.op == BinaryOp::Pow ? "^" : std::string(" ") + binary_op_spelling(b.op) + " ";
        expr(*b.rhs, rhs, no_in);
        break;
      }
      case ExprKind::Call: {
        const auto& c = static_cast<const CallExpr&>(e);
        expr(*c.callee, kPostfix, no_in);
        out += '(';
        for (std::size_t i = 0; i < c.args.size(); ++i) {
          if (i > 0) out += ", ";
          if (c.args[i].name) out += *c.args[i].name + ": ";
          expr(*c.args[i].value, kIf, false);
        }
        out += ')';
        break;
      }
      case ExprKind::Member: {
        const auto& m = static_cast<const MemberExpr&>(e);
        expr(*m.object, kPostfix, no_in);
        out += '.' + m.field;
        break;
      }
      case ExprKind::If: {
        const auto& i = static_cast<const IfExpr&>(e);
        out += "if ";
        expr(*i.cond, kIf, no_in);
        out += " then ";
        expr(*i.then_expr, kIf, no_in);
        out += " else ";
        expr(*i.else_expr, kIf, no_in);
        break;
      }
      case ExprKind::Block: {
        const auto& b = static_cast<const BlockExpr&>(e);
        out += "{ ";
        for (const LetDecl& d : b.lets) {
          item(d);
          out += ' ';
        }
        expr(*b.result, kIf, false);
        out += " }";
        break;
      }
      case ExprKind::ShapeLit:
        out += "shape ";
        bare(*static_cast<const ShapeLitExpr&>(e).body, false);
        break;
      case ExprKind::ArrayLit: {
        const auto& a = static_cast<const ArrayLitExpr&>(e);
        out += '[';
        for (std::size_t i = 0; i < a.elements.size(); ++i) {
          if (i > 0) out += ", ";
          expr(*a.elements[i], kIf, false);
        }
        out += ']';
        break;
      }
      case ExprKind::Index: {
        const auto& i = static_cast<const IndexExpr&>(e);
        expr(*i.object, kPostfix, no_in);
        out += '[';
        expr(*i.index, kIf, false);
        out += ']';
        break;
      }
      case ExprKind::Comprehension: {
        // Always the bracketed form: `sum(e for ...)` reads back as `sum([e for ...])`, the same tree.
        const auto& c = static_cast<const ComprehensionExpr&>(e);
        out += '[';
        expr(*c.element, kIf, false);
        for (const ForClause& f : c.clauses) {
          out += " for " + f.name + " in ";
          // The range parts are csg_exprs where `in` ends them: comparisons go in parentheses.
          expr(f.array ? *f.array : *f.lo, kUnion, true);
          if (!f.array) {
            out += "..";
            expr(*f.hi, kUnion, true);
          }
        }
        out += ']';
        break;
      }
    }
  }

  void item(const ImportItem& it) { out += "import " + (it.path.empty() ? it.module : '"' + it.path + '"') + ';'; }
  void item(const ParamItem& it) {
    out += "param " + it.name + " = ";
    expr(*it.default_value, kIf, true);
    out += " in [";
    expr(*it.lo, kIf, false);
    out += ", ";
    expr(*it.hi, kIf, false);
    out += "];";
  }
  void item(const LetDecl& d) {
    out += "let " + d.name;
    if (d.annotated) out += std::string(": ") + type_name(*d.annotated);
    out += " = ";
    expr(*d.value, kIf, false);
    out += ';';
  }
  void item(const FnItem& it) {
    out += "fn " + it.name + '(';
    for (std::size_t i = 0; i < it.params.size(); ++i) {
      const FnParam& p = it.params[i];
      if (i > 0) out += ", ";
      out += p.name + ": " + type_name(p.type);
      if (p.default_value) {
        out += " = ";
        expr(*p.default_value, kIf, false);
      }
    }
    out += ')';
    if (it.return_type) out += std::string(" -> ") + type_name(*it.return_type);
    out += " = ";
    expr(*it.body, kIf, false);
    out += ';';
  }
  void item(const SceneItem& it) {
    out += "scene " + it.name;
    if (it.bounds_lo && it.bounds_hi) {
      out += " bounds(";
      expr(*it.bounds_lo, kIf, false);
      out += ", ";
      expr(*it.bounds_hi, kIf, false);
      out += ')';
    }
    out += " = ";
    expr(*it.value, kIf, false);
    out += ';';
  }

  // Shortest text that reads back as the same double (literals are never negative).
  void number(double v) {
    char buf[64];
    auto res = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, res.ptr);
  }
};

}  // namespace

std::string print_source(const Module& module) {
  Printer p;
  p.module(module);
  return p.out;
}

std::string print_source(const Expr& expr) {
  Printer p;
  p.expr(expr, kIf, false);
  return p.out;
}

}  // namespace csg::fe
