// Arrays: literals, indexing, `for` comprehensions and the folds over them.
// Lengths and index values are only known once calls are inlined, so what
// depends on them (range, integer index, unroll limit) is lowering's check;
// here: types, and bounds or indexes that can never be constant.
#include "compiler/sema/checker.hpp"

namespace csg::sema {
namespace {

using fe::Type;

bool is_vector(Type t) { return t == Type::Vec2 || t == Type::Vec3 || t == Type::Vec4; }

}  // namespace

// What an array may hold: num, vecN, shape (a bool, material or array may not).
Type Checker::array_element(const fe::Expr& e, const std::string& context) {
  if (e.type == Type::Error) return Type::Error;
  const Type a = fe::array_of(e.type);
  if (a != Type::Error) return e.type;
  if (e.type == Type::Bool) {
    diags_.error(fe::DiagKind::InvalidCondition, e.span, "a condition cannot be an element of " + context);
  } else {
    diags_.error(fe::DiagKind::TypeMismatch, e.span,
                 std::string("type mismatch for ") + context + ": an array holds num, vec2, vec3, vec4 or shape, found " +
                     fe::type_name(e.type));
  }
  return Type::Error;
}

Type Checker::check_array_lit(fe::ArrayLitExpr& e) {
  Type element = Type::Error;
  bool ok = true;
  for (fe::ExprPtr& el : e.elements) {
    check(*el);
    Type t = array_element(*el, "an array");
    if (t == Type::Error) {
      ok = false;
      continue;
    }
    if (element == Type::Error) {
      element = t;
    } else if (element != t) {
      // num and shape unify to shape (each num element becomes a closure).
      if (compatible(element, t)) {
        element = Type::Shape;
      } else {
        diags_.error(fe::DiagKind::TypeMismatch, el->span,
                     std::string("type mismatch for an array element: expected ") + fe::type_name(element) +
                         " (like the first), found " + fe::type_name(t));
        ok = false;
      }
    }
  }
  return ok ? fe::array_of(element) : Type::Error;
}

Type Checker::check_index(fe::IndexExpr& e) {
  Type t = check(*e.object);
  check(*e.index);
  if (t == Type::Error || e.index->type == Type::Error) return Type::Error;
  if (!fe::is_array(t)) {
    std::string hint;
    if (e.object->kind == fe::ExprKind::Name) {
      const std::string& n = static_cast<const fe::NameExpr&>(*e.object).name;
      if (n == "x" || n == "p") hint = " (HyperFun's x[1], x[2], x[3] are x, y, z here; p is the point as a vec3)";
    }
    if (hint.empty() && is_vector(t)) hint = " (a vector's components are v.x, v.y, v.z, v.w)";
    diags_.error(fe::DiagKind::TypeMismatch, e.object->span,
                 std::string("only an array can be indexed, found ") + fe::type_name(t) + hint);
    return Type::Error;
  }
  if (!expect(*e.index, Type::Num, "an array index")) return Type::Error;
  ConstResult r = consteval_.eval(*e.index);
  if (r.state == Constness::Dynamic) {
    diags_.error(fe::DiagKind::NotConstant, e.index->span,
                 "an array index must be a compile-time constant (a number or a loop variable), but " + r.why);
    return Type::Error;
  }
  return fe::element_type(t);
}

Type Checker::check_comprehension(fe::ComprehensionExpr& e) {
  push_scope();
  bool ok = true;
  for (fe::ForClause& c : e.clauses) {
    Type var = Type::Num;
    if (c.array) {
      Type a = check(*c.array);
      if (a != Type::Error && !fe::is_array(a)) {
        diags_.error(fe::DiagKind::TypeMismatch, c.array->span,
                     std::string("'for ") + c.name + " in ...' needs a range 'lo..hi' or an array, found " + fe::type_name(a));
        a = Type::Error;
      }
      var = fe::element_type(a);
      ok = ok && a != Type::Error;
    } else {
      for (fe::Expr* bound : {c.lo.get(), c.hi.get()}) {
        check(*bound);
        if (!expect(*bound, Type::Num, "a bound of a 'for' range")) {
          ok = false;
          continue;
        }
        ConstResult r = consteval_.eval(*bound);
        if (r.state == Constness::Dynamic) {
          diags_.error(fe::DiagKind::NotConstant, bound->span,
                       "the bounds of a 'for' range must be compile-time constants (it is unrolled), but " + r.why);
          ok = false;
        }
      }
    }
    check_defined_name(c.name, c.name_span);
    NameBinding b;
    b.kind = NameBinding::Kind::FnParam;  // known after unrolling, like a parameter after inlining
    declare_local({c.name, c.name_span, var, b});
  }
  check(*e.element);
  Type element = array_element(*e.element, "a 'for' array");
  pop_scope();
  return ok ? fe::array_of(element) : Type::Error;
}

// len(a), sum(a), and union/intersection/min/max of one array.
Type Checker::check_array_builtin(fe::CallExpr& e, Builtin id) {
  const std::string name = std::string("'") + builtin_info(id).name + "'";
  check_args_only(e);
  if (e.args.size() != 1 || e.args[0].name) {
    diags_.error(fe::DiagKind::ArityMismatch, e.span, name + " takes one array");
    return Type::Error;
  }
  const fe::Expr& a = *e.args[0].value;
  if (a.type == Type::Error) return Type::Error;
  if (!fe::is_array(a.type)) {
    const bool fold = id != Builtin::Len && id != Builtin::Sum;
    diags_.error(fe::DiagKind::TypeMismatch, a.span,
                 "type mismatch for " + name + ": expected an array, found " + fe::type_name(a.type) +
                     (fold ? " (" + name + " takes two values, or one array to fold)" : std::string()));
    return Type::Error;
  }
  const Type element = fe::element_type(a.type);
  if (id == Builtin::Len) return Type::Num;
  if (id == Builtin::Sum) return element == Type::Shape ? Type::Num : element;  // shapes add as fields
  if ((id == Builtin::Union || id == Builtin::Intersection) && element != Type::Shape && element != Type::Num) {
    diags_.error(fe::DiagKind::TypeMismatch, a.span,
                 "type mismatch for " + name + ": expected shape[] or num[], found " + fe::type_name(a.type));
    return Type::Error;
  }
  return element;  // union/intersection/min/max: a shape (CSG) or a num/vector (min/max)
}

}  // namespace csg::sema
