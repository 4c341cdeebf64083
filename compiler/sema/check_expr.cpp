// Names, scopes and the non-call expressions.
#include <algorithm>

#include "compiler/sema/checker.hpp"
#include "compiler/sema/hyperfun_names.hpp"
#include "compiler/sema/suggest.hpp"

namespace csg::sema {
namespace {

using fe::Type;

bool is_ordering(fe::BinaryOp op) {
  return op == fe::BinaryOp::Lt || op == fe::BinaryOp::Le || op == fe::BinaryOp::Gt || op == fe::BinaryOp::Ge;
}

// `not` flips a comparison G < 0 / G > 0 (or a `not` of one), nothing else.
bool is_flippable(const fe::Expr& e) {
  if (e.kind == fe::ExprKind::Binary) return is_ordering(static_cast<const fe::BinaryExpr&>(e).op);
  if (e.kind == fe::ExprKind::Unary) {
    const auto& u = static_cast<const fe::UnaryExpr&>(e);
    return u.op == fe::UnaryOp::Not && is_flippable(*u.operand);
  }
  return false;
}

int component_index(char c) {
  switch (c) {
    case 'x': return 0;
    case 'y': return 1;
    case 'z': return 2;
    case 'w': return 3;
    default: return -1;  // a char, not a language enum
  }
}

int vector_size(Type t) { return t == Type::Vec2 ? 2 : t == Type::Vec3 ? 3 : t == Type::Vec4 ? 4 : 0; }

std::string quoted_op(fe::BinaryOp op) { return std::string("'") + fe::binary_op_spelling(op) + "'"; }

}  // namespace

// ---- scopes ----

void Checker::declare_local(Local local) {
  const fe::Span span = local.span;
  const std::string name = local.name;
  if (const Local* other = locals_.declare(std::move(local)))
    diags_.error(fe::DiagKind::Redefinition, span, "redefinition of '" + name + "'")
        .notes.push_back({other->span, "first defined here"});
}

const Local* Checker::find_local(const std::string& name) const { return locals_.find(name); }

std::vector<std::string> Checker::visible_names() const {
  std::vector<std::string> names = top_.visible_names(module_);
  for (std::string& local : locals_.names()) names.push_back(std::move(local));
  for (const BuiltinInfo& b : all_builtins()) names.emplace_back(b.name);
  for (const char* point : {"x", "y", "z", "t", "p"}) names.emplace_back(point);
  return names;
}

const NameBinding* Checker::resolve(const fe::NameExpr& e) {
  NameBinding b;
  if (const Local* local = find_local(e.name)) {
    b = local->binding;
  } else if (auto point = find_point_name(e.name)) {
    b.kind = NameBinding::Kind::Point;
    b.point = *point;
  } else if (const BuiltinInfo* builtin = find_builtin(e.name)) {
    b.kind = NameBinding::Kind::Builtin;
    b.builtin = builtin->id;
  } else {
    ProgramScopes::Lookup found = top_.find(module_, e.name);
    if (found.candidates.size() > 1) {
      fe::Diagnostic& d = diags_.error(fe::DiagKind::AmbiguousName, e.span,
                                       "'" + e.name + "' is defined by several imported modules");
      for (const TopLevelRef& c : found.candidates) d.notes.push_back({item_name_span(top_.item(c)), "defined here"});
      return nullptr;
    }
    if (!found.found) {
      diags_.error(fe::DiagKind::UnknownName, e.span, "unknown name '" + e.name + "'" + unknown_name_hint(e.name));
      return nullptr;
    }
    b.top = *found.found;
    const fe::Item& item = top_.item(b.top);
    if (std::holds_alternative<fe::ParamItem>(item)) b.kind = NameBinding::Kind::TopParam;
    else if (std::holds_alternative<fe::LetDecl>(item)) b.kind = NameBinding::Kind::TopLet;
    else b.kind = NameBinding::Kind::TopFn;
  }
  return &(bindings_[&e] = b);
}

std::string Checker::unknown_name_hint(const std::string& name) const {
  auto import_of = [](const std::string& defined) {
    std::vector<std::string> modules = fe::stdlib_modules_defining(defined);
    return modules.empty() ? std::string() : "'import " + modules.front() + ";'";
  };
  if (std::string csgc = csgc_name_for_hyperfun(name); !csgc.empty()) {
    const std::string import = import_of(csgc);
    return " (HyperFun's " + name + " is '" + csgc + "' here" + (import.empty() ? "" : ", with " + import) +
           "; its fields are minus HyperFun's, f < 0 inside)";
  }
  if (std::string import = import_of(name); !import.empty())
    return " (the stdlib defines it: add " + import + ")";
  return did_you_mean(name, visible_names());
}

Type Checker::binding_value_type(const NameBinding& b, const fe::NameExpr& e) {
  switch (b.kind) {
    case NameBinding::Kind::Point: return b.point == PointName::P ? Type::Vec3 : Type::Num;
    case NameBinding::Kind::TopParam: return Type::Num;
    case NameBinding::Kind::TopLet: return item_type(b.top, e.span);
    case NameBinding::Kind::BlockLet:
    case NameBinding::Kind::FnParam: {
      const Local* local = find_local(e.name);
      return local ? local->type : Type::Error;
    }
    case NameBinding::Kind::TopFn:
    case NameBinding::Kind::Builtin:
      diags_.error(fe::DiagKind::TypeMismatch, e.span,
                   "'" + e.name + "' is a function, not a value; call it: " + e.name + "(...)");
      return Type::Error;
  }
  return Type::Error;
}

// ---- expressions ----

Type Checker::check(fe::Expr& e) {
  Type t = Type::Error;
  switch (e.kind) {
    case fe::ExprKind::Number: t = Type::Num; break;
    case fe::ExprKind::Bool: t = Type::Bool; break;
    case fe::ExprKind::Name: t = check_name(static_cast<fe::NameExpr&>(e)); break;
    case fe::ExprKind::Unary: t = check_unary(static_cast<fe::UnaryExpr&>(e)); break;
    case fe::ExprKind::Binary: t = check_binary(static_cast<fe::BinaryExpr&>(e)); break;
    case fe::ExprKind::Call: t = check_call(static_cast<fe::CallExpr&>(e)); break;
    case fe::ExprKind::Member: t = check_member(static_cast<fe::MemberExpr&>(e)); break;
    case fe::ExprKind::If: t = check_if(static_cast<fe::IfExpr&>(e)); break;
    case fe::ExprKind::Block: t = check_block(static_cast<fe::BlockExpr&>(e)); break;
    case fe::ExprKind::ShapeLit: t = check_shape_lit(static_cast<fe::ShapeLitExpr&>(e)); break;
    case fe::ExprKind::ArrayLit: t = check_array_lit(static_cast<fe::ArrayLitExpr&>(e)); break;
    case fe::ExprKind::Index: t = check_index(static_cast<fe::IndexExpr&>(e)); break;
    case fe::ExprKind::Comprehension: t = check_comprehension(static_cast<fe::ComprehensionExpr&>(e)); break;
  }
  e.type = t;
  return t;
}

Type Checker::check_name(fe::NameExpr& e) {
  const NameBinding* b = resolve(e);
  return b ? binding_value_type(*b, e) : Type::Error;
}

Type Checker::check_unary(fe::UnaryExpr& e) {
  Type t = check(*e.operand);
  if (t == Type::Error) return Type::Error;
  switch (e.op) {
    case fe::UnaryOp::Neg:
      if (t == Type::Shape) return Type::Shape;  // complement
      return expect_numeric(*e.operand, "'-'");
    case fe::UnaryOp::Not:
      if (!expect(*e.operand, Type::Bool, "'not'")) return Type::Error;
      if (!is_flippable(*e.operand)) {
        diags_.error(fe::DiagKind::InvalidCondition, e.span,
                     "'not' only applies to a comparison such as 'G < 0' or 'G > 0' (it flips it)");
        return Type::Error;
      }
      return Type::Bool;
  }
  return Type::Error;
}

Type Checker::check_binary(fe::BinaryExpr& e) {
  Type l = check(*e.lhs);
  Type r = check(*e.rhs);
  const std::string op = quoted_op(e.op);
  if (l == Type::Error || r == Type::Error) return Type::Error;
  switch (e.op) {
    case fe::BinaryOp::Add:
    case fe::BinaryOp::Sub:
    case fe::BinaryOp::Mul:
    case fe::BinaryOp::Div: return broadcast(*e.lhs, *e.rhs, op);
    case fe::BinaryOp::Pow: {
      bool ok = expect(*e.lhs, Type::Num, op);
      ok = expect(*e.rhs, Type::Num, op) && ok;
      return ok ? Type::Num : Type::Error;
    }
    case fe::BinaryOp::Lt:
    case fe::BinaryOp::Le:
    case fe::BinaryOp::Gt:
    case fe::BinaryOp::Ge:
    case fe::BinaryOp::Eq:
    case fe::BinaryOp::Ne: {
      bool ok = expect(*e.lhs, Type::Num, op);
      ok = expect(*e.rhs, Type::Num, op) && ok;
      return ok ? Type::Bool : Type::Error;
    }
    case fe::BinaryOp::In: {
      bool ok = expect(*e.lhs, Type::Num, op);
      ok = expect(*e.rhs, Type::Num, op) && ok;
      if (!ok) return Type::Error;
      ConstResult level = consteval_.eval(*e.lhs);
      if (level.state == Constness::Dynamic) {
        diags_.error(fe::DiagKind::InvalidCondition, e.lhs->span,
                     "the level c of 'c in F' must be a constant, but " + level.why);
        return Type::Error;
      }
      return Type::Bool;
    }
    case fe::BinaryOp::And:
    case fe::BinaryOp::Or: {
      bool ok = expect(*e.lhs, Type::Bool, op);
      ok = expect(*e.rhs, Type::Bool, op) && ok;
      return ok ? Type::Bool : Type::Error;
    }
    case fe::BinaryOp::Xor: {
      // a xor b = (a or b) and not (a and b): 'not' reaches both operands.
      bool ok = expect(*e.lhs, Type::Bool, op);
      ok = expect(*e.rhs, Type::Bool, op) && ok;
      if (!ok) return Type::Error;
      for (const fe::Expr* side : {e.lhs.get(), e.rhs.get()}) {
        if (is_flippable(*side)) continue;
        diags_.error(fe::DiagKind::InvalidCondition, side->span,
                     "'xor' only applies to comparisons such as 'G < 0' or 'G > 0' (it negates them)");
        ok = false;
      }
      return ok ? Type::Bool : Type::Error;
    }
    case fe::BinaryOp::Union:
    case fe::BinaryOp::Intersect:
    case fe::BinaryOp::Difference: {
      bool ok = expect(*e.lhs, Type::Shape, op);
      ok = expect(*e.rhs, Type::Shape, op) && ok;
      return ok ? Type::Shape : Type::Error;
    }
  }
  return Type::Error;
}

Type Checker::check_member(fe::MemberExpr& e) {
  Type t = check(*e.object);
  if (t == Type::Error) return Type::Error;
  const int n = vector_size(t);
  if (n == 0) {
    diags_.error(fe::DiagKind::UnknownField, e.field_span,
                 std::string("a ") + fe::type_name(t) + " has no components ('." + e.field + "' needs a vector)");
    return Type::Error;
  }
  bool ok = !e.field.empty() && e.field.size() <= 4;
  for (char c : e.field) ok = ok && component_index(c) >= 0 && component_index(c) < n;
  if (!ok) {
    diags_.error(fe::DiagKind::UnknownField, e.field_span,
                 std::string(fe::type_name(t)) + " has no component '" + e.field + "' (components: " +
                     std::string("xyzw").substr(0, static_cast<std::size_t>(n)) + ")");
    return Type::Error;
  }
  switch (e.field.size()) {
    case 1: return Type::Num;
    case 2: return Type::Vec2;
    case 3: return Type::Vec3;
    default: return Type::Vec4;  // a size, not a language enum
  }
}

Type Checker::check_if(fe::IfExpr& e) {
  check(*e.cond);
  if (e.cond->type != Type::Bool && e.cond->type != Type::Error)
    diags_.error(fe::DiagKind::TypeMismatch, e.cond->span,
                 std::string("type mismatch for the condition of 'if': expected bool, found ") + fe::type_name(e.cond->type));
  check(*e.then_expr);
  check(*e.else_expr);
  return unify(*e.then_expr, *e.else_expr, "the branches of 'if'");
}

void Checker::check_block_let(fe::LetDecl& let) {
  check_defined_name(let.name, let.name_span);
  Type t = let.value ? check(*let.value) : Type::Error;
  if (let.annotated) {
    if (let.value) expect(*let.value, *let.annotated, "the value of '" + let.name + "'");
    t = *let.annotated;
  }
  NameBinding b;
  b.kind = NameBinding::Kind::BlockLet;
  b.let = &let;
  declare_local({let.name, let.name_span, t, b});
}

Type Checker::check_block(fe::BlockExpr& e) {
  push_scope();
  for (fe::LetDecl& let : e.lets) check_block_let(let);
  Type t = e.result ? check(*e.result) : Type::Error;
  pop_scope();
  return t;
}

Type Checker::check_shape_lit(fe::ShapeLitExpr& e) {
  Type t = e.body ? check(*e.body) : Type::Error;
  if (t == Type::Bool) {
    diags_.error(fe::DiagKind::InvalidCondition, e.body->span,
                 "the body of a shape must be a field (num or shape), not a condition");
  } else if (t != Type::Error && t != Type::Num && t != Type::Shape) {
    diags_.error(fe::DiagKind::TypeMismatch, e.body->span,
                 std::string("type mismatch for the body of a shape: expected num or shape, found ") + fe::type_name(t));
  }
  return Type::Shape;
}

}  // namespace csg::sema
