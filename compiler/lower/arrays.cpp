// Arrays exist only while lowering: a literal or a `for` comprehension is a
// list of values (shape elements are closures, like shape arguments), an
// index or a range bound must be a constant integer once calls are inlined,
// and a loop is unrolled into the list. Folds reduce a list pairwise.
#include <cmath>

#include <fmt/format.h>

#include "compiler/lower/lowerer.hpp"
#include "compiler/support/internal_error.hpp"

namespace csg::lower {

using fe::Type;
using ir::Op;
using sema::Builtin;

void Lowerer::abort_with(fe::DiagKind kind, fe::Span span, const std::string& message) {
  diags_.error(kind, span, message);
  failed_ = true;
  throw Abort{};
}

std::shared_ptr<const std::vector<Value>> Lowerer::eval_array(const fe::Expr& e, const Ctx& ctx) {
  Value v = eval(e, ctx);
  CSG_CHECK(v.kind == Value::Kind::Array && v.items, "lowering: expected an array");
  return v.items;
}

Value Lowerer::eval_array_lit(const fe::ArrayLitExpr& e, const Ctx& ctx) {
  const Type element = fe::element_type(e.type);
  std::vector<Value> items;
  items.reserve(e.elements.size());
  for (const fe::ExprPtr& el : e.elements) items.push_back(eval_as(*el, ctx, element));
  return Value::array(std::move(items));
}

std::int64_t Lowerer::constant_integer(const fe::Expr& e, const Ctx& ctx, fe::DiagKind kind, const std::string& what) {
  const ValueId v = eval_num(e, ctx);
  const std::optional<double> exact = em().exact_constant(v);
  if (!exact) {
    if (auto near = em().constant(v))
      abort_with(kind, e.span, fmt::format("{} must be an integer, but it is about {} (not exactly a double)", what, *near));
    abort_with(fe::DiagKind::NotConstant, e.span,
               what + " must be a compile-time constant once calls are inlined (not the point, t or a param)");
  }
  // 2^61: hi - lo of two such bounds fits an int64.
  constexpr double kLargest = 2305843009213693952.0;
  if (!std::isfinite(*exact) || std::floor(*exact) != *exact)
    abort_with(kind, e.span, fmt::format("{} must be an integer, got {}", what, *exact));
  if (std::fabs(*exact) > kLargest)
    abort_with(kind, e.span, fmt::format("{} must be an integer of magnitude at most 2^61, got {}", what, *exact));
  return static_cast<std::int64_t>(*exact);
}

Value Lowerer::eval_index(const fe::IndexExpr& e, const Ctx& ctx) {
  auto items = eval_array(*e.object, ctx);
  const std::int64_t i = constant_integer(*e.index, ctx, fe::DiagKind::IndexOutOfRange, "an array index");
  const auto n = static_cast<std::int64_t>(items->size());
  if (i < 0 || i >= n)
    abort_with(fe::DiagKind::IndexOutOfRange, e.index->span,
               fmt::format("index {} is out of range for an array of {} element{} (indexes run from 0 to {})", i, n,
                           n == 1 ? "" : "s", n - 1));
  return (*items)[static_cast<std::size_t>(i)];
}

Value Lowerer::eval_comprehension(const fe::ComprehensionExpr& e, const Ctx& ctx) {
  std::vector<Value> out;
  unroll(e, 0, ctx, out);
  return Value::array(std::move(out));
}

void Lowerer::unroll(const fe::ComprehensionExpr& e, std::size_t clause, const Ctx& ctx, std::vector<Value>& out) {
  if (clause == e.clauses.size()) {
    out.push_back(eval_as(*e.element, ctx, fe::element_type(e.type)));
    return;
  }
  const fe::ForClause& c = e.clauses[clause];
  auto count_one = [&] {
    // Nested loops multiply: the budget is for the whole program, checked per iteration.
    if (++unrolled_ > kMaxUnrolled)
      abort_with(fe::DiagKind::UnrollLimit, c.span,
                 fmt::format("too many loop iterations: a program unrolls at most {} in all (nested loops multiply)",
                             kMaxUnrolled));
  };
  Ctx inner = ctx;
  if (c.array) {
    auto items = eval_array(*c.array, ctx);
    for (const Value& item : *items) {
      count_one();
      inner.scope.locals = ctx.scope.locals.bind(c.name, item);
      unroll(e, clause + 1, inner, out);
    }
    return;
  }
  const std::int64_t lo = constant_integer(*c.lo, ctx, fe::DiagKind::InvalidRange, "the lower bound of a 'for' range");
  const std::int64_t hi = constant_integer(*c.hi, ctx, fe::DiagKind::InvalidRange, "the upper bound of a 'for' range");
  // Checked before any iteration: `0..1e18` fails at once.
  if (hi > lo && static_cast<std::uint64_t>(hi - lo) > kMaxUnrolled - std::min(unrolled_, kMaxUnrolled))
    abort_with(fe::DiagKind::UnrollLimit, c.span,
               fmt::format("the range {}..{} has {} iterations; a program unrolls at most {} in all", lo, hi,
                           static_cast<std::uint64_t>(hi - lo), kMaxUnrolled));
  for (std::int64_t i = lo; i < hi; ++i) {
    count_one();
    inner.scope.locals = ctx.scope.locals.bind(c.name, Value::number(em().num(static_cast<double>(i))));
    unroll(e, clause + 1, inner, out);
  }
}

Value Lowerer::call_array_builtin(const fe::CallExpr& e, Builtin id, const Ctx& ctx) {
  const fe::Expr& arg = *e.args.at(0).value;
  auto items = eval_array(arg, ctx);
  if (id == Builtin::Len) return Value::number(em().num(static_cast<double>(items->size())));
  const bool shapes = fe::element_type(arg.type) == Type::Shape;
  if (id == Builtin::Sum) {
    if (items->empty()) {
      // The sum of nothing is 0 (a zero vector for vectors).
      const int n = e.type == Type::Vec2 ? 2 : e.type == Type::Vec3 ? 3 : e.type == Type::Vec4 ? 4 : 1;
      ValueId zeros[4] = {em().num(0), em().num(0), em().num(0), em().num(0)};
      return Value::vector(zeros, n);
    }
  } else if (items->empty()) {
    abort_with(fe::DiagKind::EmptyFold, arg.span,
               std::string("'") + sema::builtin_info(id).name + "' of an empty array has no value");
  }
  const bool lower_end = id == Builtin::Union || id == Builtin::Min;
  std::vector<Value> level;
  for (const Value& v : *items)
    level.push_back(shapes && id == Builtin::Sum ? Value::number(sample(v.shape, ctx.point).field) : v);
  auto combine_two = [&](const Value& a, const Value& b) {
    if (id == Builtin::Sum) return componentwise(Op::Add, a, b);
    if (shapes) return Value::of_shape(combine(lower_end ? ShapeNode::Kind::Union : ShapeNode::Kind::Intersect, a.shape, b.shape));
    return componentwise(lower_end ? Op::Min : Op::Max, a, b);
  };
  // Pairwise: the IR's dependency depth grows with log n, not n.
  while (level.size() > 1) {
    std::vector<Value> next;
    for (std::size_t i = 0; i + 1 < level.size(); i += 2) next.push_back(combine_two(level[i], level[i + 1]));
    if (level.size() % 2 == 1) next.push_back(level.back());
    level.swap(next);
  }
  return level[0];
}

}  // namespace csg::lower
