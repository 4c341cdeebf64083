#include "compiler/frontend/ast_dump.hpp"

#include <charconv>
#include <ostream>
#include <sstream>

#include "compiler/support/internal_error.hpp"

namespace csg::fe {
namespace {

class Dumper {
 public:
  Dumper(std::ostream& out, const SourceManager& sources) : out_(out), sources_(sources) {}

  void module(const Module& m) {
    out_ << "(module \"" << sources_.file(m.file).name() << '"';
    for (const Item& it : m.items) {
      std::visit([&](const auto& item) { this->item(item, 1); }, it);
    }
    out_ << ")\n";
  }

  // Every node starts on a new line at its indentation; its ')' ends the line of its last child.
  void expr(const Expr& e, int ind) {
    switch (e.kind) {
      case ExprKind::Number: {
        const auto& n = static_cast<const NumberExpr&>(e);
        open(ind, "number " + number(n.value), e.span);
        break;
      }
      case ExprKind::Bool:
        open(ind, static_cast<const BoolExpr&>(e).value ? "bool true" : "bool false", e.span);
        break;
      case ExprKind::Name:
        open(ind, "name " + static_cast<const NameExpr&>(e).name, e.span);
        break;
      case ExprKind::Unary: {
        const auto& u = static_cast<const UnaryExpr&>(e);
        open(ind, std::string("unary ") + unary_op_spelling(u.op), e.span);
        expr(*u.operand, ind + 1);
        break;
      }
      case ExprKind::Binary: {
        const auto& b = static_cast<const BinaryExpr&>(e);
        open(ind, std::string("binary ") + binary_op_spelling(b.op), e.span);
        expr(*b.lhs, ind + 1);
        expr(*b.rhs, ind + 1);
        break;
      }
      case ExprKind::Call: {
        const auto& c = static_cast<const CallExpr&>(e);
        open(ind, "call", e.span);
        expr(*c.callee, ind + 1);
        for (const Arg& a : c.args) {
          if (a.name) {
            open(ind + 1, "arg " + *a.name, a.name_span);
            expr(*a.value, ind + 2);
            out_ << ')';
          } else {
            expr(*a.value, ind + 1);
          }
        }
        break;
      }
      case ExprKind::Member: {
        const auto& m = static_cast<const MemberExpr&>(e);
        open(ind, "member " + m.field, e.span);
        expr(*m.object, ind + 1);
        break;
      }
      case ExprKind::If: {
        const auto& i = static_cast<const IfExpr&>(e);
        open(ind, "if", e.span);
        expr(*i.cond, ind + 1);
        expr(*i.then_expr, ind + 1);
        expr(*i.else_expr, ind + 1);
        break;
      }
      case ExprKind::Block: {
        const auto& b = static_cast<const BlockExpr&>(e);
        open(ind, "block", e.span);
        for (const LetDecl& d : b.lets) item(d, ind + 1);
        expr(*b.result, ind + 1);
        break;
      }
      case ExprKind::ShapeLit: {
        const auto& s = static_cast<const ShapeLitExpr&>(e);
        open(ind, "shape", e.span);
        expr(*s.body, ind + 1);
        break;
      }
      case ExprKind::ArrayLit: {
        open(ind, "array", e.span);
        for (const ExprPtr& el : static_cast<const ArrayLitExpr&>(e).elements) expr(*el, ind + 1);
        break;
      }
      case ExprKind::Index: {
        const auto& i = static_cast<const IndexExpr&>(e);
        open(ind, "index", e.span);
        expr(*i.object, ind + 1);
        expr(*i.index, ind + 1);
        break;
      }
      case ExprKind::Comprehension: {
        const auto& c = static_cast<const ComprehensionExpr&>(e);
        open(ind, "for", e.span);
        expr(*c.element, ind + 1);
        for (const ForClause& f : c.clauses) {
          open(ind + 1, (f.array ? "in-array " : "in-range ") + f.name, f.span);
          if (f.array) {
            expr(*f.array, ind + 2);
          } else {
            expr(*f.lo, ind + 2);
            expr(*f.hi, ind + 2);
          }
          out_ << ')';
        }
        break;
      }
    }
    out_ << ')';
  }

 private:
  void item(const ImportItem& it, int ind) {
    open(ind, it.path.empty() ? "import " + it.module : "import \"" + it.path + '"', it.span);
    out_ << ')';
  }
  void item(const ParamItem& it, int ind) {
    open(ind, "param " + it.name, it.span);
    expr(*it.default_value, ind + 1);
    expr(*it.lo, ind + 1);
    expr(*it.hi, ind + 1);
    out_ << ')';
  }
  void item(const LetDecl& d, int ind) {
    std::string head = "let " + d.name;
    if (d.annotated) head += std::string(" : ") + type_name(*d.annotated);
    open(ind, head, d.span);
    expr(*d.value, ind + 1);
    out_ << ')';
  }
  void item(const FnItem& it, int ind) {
    std::string head = "fn " + it.name;
    if (it.return_type) head += std::string(" -> ") + type_name(*it.return_type);
    open(ind, head, it.span);
    for (const FnParam& p : it.params) {
      open(ind + 1, "param " + p.name + " : " + type_name(p.type), join(p.name_span, p.type_span));
      if (p.default_value) expr(*p.default_value, ind + 2);
      out_ << ')';
    }
    expr(*it.body, ind + 1);
    out_ << ')';
  }
  void item(const SceneItem& it, int ind) {
    open(ind, "scene " + it.name, it.span);
    if (it.bounds_lo && it.bounds_hi) {
      open(ind + 1, "bounds", join(it.bounds_lo->span, it.bounds_hi->span));
      expr(*it.bounds_lo, ind + 2);
      expr(*it.bounds_hi, ind + 2);
      out_ << ')';
    }
    expr(*it.value, ind + 1);
    out_ << ')';
  }

  static Span join(Span a, Span b) { return Span{a.file, a.begin, b.end > a.end ? b.end : a.end}; }

  void open(int ind, const std::string& head, Span span) {
    out_ << '\n' << std::string(static_cast<std::size_t>(ind) * 2, ' ') << '(' << head << " @" << where(span);
  }

  std::string where(Span s) const {
    CSG_CHECK(s.file < sources_.size(), "span with an unknown file");
    const SourceFile& f = sources_.file(s.file);
    LineCol b = f.line_col(s.begin);
    LineCol e = f.line_col(s.end);
    return std::to_string(b.line) + ':' + std::to_string(b.col) + '-' + std::to_string(e.line) + ':' +
           std::to_string(e.col);
  }

  // Shortest text that reads back as the same double.
  static std::string number(double v) {
    char buf[64];
    auto res = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, res.ptr);
  }

  std::ostream& out_;
  const SourceManager& sources_;
};

}  // namespace

void dump_ast(std::ostream& out, const Module& module, const SourceManager& sources) {
  Dumper(out, sources).module(module);
}

std::string dump_ast(const Module& module, const SourceManager& sources) {
  std::ostringstream out;
  dump_ast(out, module, sources);
  return out.str();
}

std::string dump_expr(const Expr& expr, const SourceManager& sources, int indent) {
  std::ostringstream out;
  Dumper(out, sources).expr(expr, indent);
  std::string s = out.str();
  if (!s.empty() && s.front() == '\n') s.erase(0, 1);
  return s;
}

}  // namespace csg::fe
