// Implicit conversions and the type rules shared by operators and built-ins.
#include <string>

#include "compiler/sema/checker.hpp"

namespace csg::sema {
namespace {

using fe::Type;

int components(Type t) {
  switch (t) {
    case Type::Num:
    case Type::Shape: return 1;  // a shape used as a number is its field value
    case Type::Vec2: return 2;
    case Type::Vec3: return 3;
    case Type::Vec4: return 4;
    case Type::Error:
    case Type::Bool:
    case Type::Material:
    case Type::NumArray:
    case Type::Vec2Array:
    case Type::Vec3Array:
    case Type::Vec4Array:
    case Type::ShapeArray: return 0;
  }
  return 0;
}

std::string in_context(const std::string& context) { return context.empty() ? "" : " for " + context; }

}  // namespace

bool Checker::compatible(Type found, Type expected) {
  if (found == Type::Error || expected == Type::Error || found == expected) return true;
  return (found == Type::Num && expected == Type::Shape) || (found == Type::Shape && expected == Type::Num);
}

bool Checker::expect(const fe::Expr& e, Type expected, const std::string& context, fe::DiagKind kind) {
  if (compatible(e.type, expected)) return true;
  if (e.type == Type::Bool && kind == fe::DiagKind::TypeMismatch) {
    diags_.error(fe::DiagKind::InvalidCondition, e.span,
                 std::string("a condition cannot be used as a ") + fe::type_name(expected) + in_context(context));
    return false;
  }
  diags_.error(kind, e.span,
               std::string("type mismatch") + in_context(context) + ": expected " + fe::type_name(expected) +
                   ", found " + fe::type_name(e.type));
  return false;
}

Type Checker::expect_numeric(const fe::Expr& e, const std::string& context) {
  if (e.type == Type::Error) return Type::Error;
  if (components(e.type) > 0) return e.type == Type::Shape ? Type::Num : e.type;
  if (e.type == Type::Bool) {
    diags_.error(fe::DiagKind::InvalidCondition, e.span,
                 "a condition cannot be used as a number" + in_context(context));
  } else {
    diags_.error(fe::DiagKind::TypeMismatch, e.span,
                 "type mismatch" + in_context(context) + ": expected num or a vector, found " + fe::type_name(e.type));
  }
  return Type::Error;
}

Type Checker::broadcast(const fe::Expr& lhs, const fe::Expr& rhs, const std::string& context) {
  Type a = expect_numeric(lhs, context);
  Type b = expect_numeric(rhs, context);
  if (a == Type::Error || b == Type::Error) return Type::Error;
  int na = components(a), nb = components(b);
  if (na == nb || nb == 1) return a;
  if (na == 1) return b;
  diags_.error(fe::DiagKind::TypeMismatch, rhs.span,
               "type mismatch" + in_context(context) + ": expected " + fe::type_name(a) + " (or num), found " +
                   fe::type_name(b));
  return Type::Error;
}

Type Checker::unify(const fe::Expr& first, const fe::Expr& second, const std::string& context) {
  Type a = first.type, b = second.type;
  for (const fe::Expr* e : {&first, &second}) {
    if (fe::is_array(e->type)) {
      diags_.error(fe::DiagKind::TypeMismatch, e->span,
                   "type mismatch" + in_context(context) + ": an array cannot be chosen at run time (found " +
                       fe::type_name(e->type) + "; choose its elements instead)");
      return Type::Error;
    }
  }
  if (a == Type::Error) return b;
  if (b == Type::Error || a == b) return a;
  if (compatible(a, b)) return Type::Shape;  // num and shape: the num becomes a shape
  diags_.error(fe::DiagKind::TypeMismatch, second.span,
               "type mismatch" + in_context(context) + ": expected " + fe::type_name(a) + " (like the first), found " +
                   fe::type_name(b));
  return Type::Error;
}

}  // namespace csg::sema
