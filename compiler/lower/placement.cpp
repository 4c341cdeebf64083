// Placed instances (docs/language.md, "Placed instances"): place(s, at:,
// rotate:, scale:, material:) is a shape, s sampled at the inverse-placed
// point; a scene that is a union of places also gets its instance list and
// each distinct placed shape as a function of its own (Module::shapes).
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "compiler/lower/lowerer.hpp"
#include "compiler/sema/binding.hpp"
#include "compiler/support/internal_error.hpp"

namespace csg::lower {

using ir::Op;

namespace {

// R = Rz(c) Ry(b) Rx(a), each counterclockwise seen from its +axis, row-major.
void rotation_matrix(const double angles[3], double r[9]) {
  const double ca = std::cos(angles[0]), sa = std::sin(angles[0]);
  const double cb = std::cos(angles[1]), sb = std::sin(angles[1]);
  const double cc = std::cos(angles[2]), sc = std::sin(angles[2]);
  const double m[9] = {cc * cb, cc * sb * sa - sc * ca, cc * sb * ca + sc * sa,
                       sc * cb, sc * sb * sa + cc * ca, sc * sb * ca - cc * sa,
                       -sb,     cb * sa,                cb * ca};
  for (int i = 0; i < 9; ++i) r[i] = m[i];
}

// The values `roots` use, copied out of `fn` into a function of their own
// (operands before users, as in fn): a sparse walk, so extracting a small
// shape from a large scene costs the shape's size.
ir::Function extract(const ir::Function& fn, ValueId field, ValueId material) {
  std::vector<ValueId> stack{field, material}, used;
  std::map<ValueId, ValueId> id;
  while (!stack.empty()) {
    const ValueId v = stack.back();
    stack.pop_back();
    if (!id.emplace(v, 0).second) continue;
    const ir::Instr& in = fn.instrs.at(v);
    for (int k = 0; k < ir::op_info(in.op).arity; ++k) stack.push_back(in.args[k]);
  }
  ir::Function out;
  for (auto& [old, renumbered] : id) {  // ascending: operands first
    ir::Instr in = fn.instrs[old];
    for (int k = 0; k < ir::op_info(in.op).arity; ++k) in.args[k] = id.at(in.args[k]);
    renumbered = static_cast<ValueId>(out.instrs.size());
    out.instrs.push_back(in);
  }
  out.field = out.surface = id.at(field);
  out.material = id.at(material);
  return out;
}

}  // namespace

std::optional<double> Lowerer::placement_number(const fe::Expr& e, ValueId v, const std::string& what) {
  const std::optional<double> c = em().constant(v);
  if (c && std::isfinite(*c)) return c;
  diags_.error(fe::DiagKind::InvalidPlacement, e.span,
               what + " must be a finite compile-time constant once calls are inlined and loops unrolled"
                      " (not the point, t, a param or a value that is not a number)");
  failed_ = true;
  return std::nullopt;
}

Value Lowerer::place_shape(const fe::CallExpr& e, const Ctx& ctx) {
  const sema::BuiltinInfo& info = sema::builtin_info(sema::Builtin::Place);
  std::vector<sema::FormalParam> formals;
  for (const sema::BuiltinParam& p : info.params) formals.push_back({p.name, !p.required, std::nullopt});
  const sema::BoundArgs bound = sema::bind_arguments(formals, e.args, info.name, e.span);
  auto arg = [&](std::size_t i) -> const fe::Expr* {
    return bound.arg_for_param.at(i) < 0 ? nullptr : e.args[static_cast<std::size_t>(bound.arg_for_param[i])].value.get();
  };
  CSG_CHECK(arg(0) != nullptr, "lowering: place without a shape");
  ShapeNode node;
  node.kind = ShapeNode::Kind::Place;
  node.a = eval_shape(*arg(0), ctx);
  node.expr = arg(0);
  render::Placement& pl = node.placement;
  // The components of a vec3 (or num) argument, each a finite constant.
  auto numbers = [&](const fe::Expr& x, double* out, const char* name) {
    const Value v = eval_numeric(x, ctx);
    for (int i = 0; i < v.n; ++i) {
      auto c = placement_number(x, v.c[static_cast<std::size_t>(i)], fmt::format("'{}' of 'place'", name));
      if (!c) return 0;
      out[i] = *c;
    }
    return v.n;
  };
  if (const fe::Expr* at = arg(1)) numbers(*at, pl.translation, "at");
  if (const fe::Expr* rot = arg(2)) {
    double angles[3] = {0, 0, 0};
    if (numbers(*rot, angles, "rotate") == 3) rotation_matrix(angles, pl.rotation);
  }
  if (const fe::Expr* sc = arg(3)) {
    double s[3] = {1, 1, 1};
    const int n = numbers(*sc, s, "scale");
    if (n == 3 && !(s[0] == s[1] && s[1] == s[2])) {
      diags_.error(fe::DiagKind::NonUniformScale, sc->span,
                   fmt::format("'scale' of 'place' must be uniform (one num), got vec3({}, {}, {}); "
                               "a non-uniform scale is scale3 of transforms.csg, a field of its own",
                               s[0], s[1], s[2]));
      failed_ = true;
    } else if (n > 0 && !(s[0] > 0)) {
      diags_.error(fe::DiagKind::InvalidPlacement, sc->span,
                   fmt::format("'scale' of 'place' must be greater than 0, got {}", s[0]));
      failed_ = true;
    } else if (n > 0) {
      pl.scale = s[0];
    }
  }
  if (const fe::Expr* m = arg(4)) {
    const Value v = eval(*m, ctx);
    CSG_CHECK(v.kind == Value::Kind::Material, "lowering: place's material is not a material");
    const std::optional<double> id = em().constant(v.c[0]);
    CSG_CHECK(id.has_value(), "lowering: a material id that is not a constant");
    pl.material = static_cast<std::int64_t>(*id);
  }
  return Value::of_shape(new_shape(node));
}

// s sampled at q' = R^T (q - at) / scale, its field times scale: the
// operations PlacedField (runtime/render/core) does, in the same order.
Sample Lowerer::sample_placed(const ShapeNode& s, Point q) {
  const render::Placement& pl = s.placement;
  const ValueId w[3] = {q.x, q.y, q.z};
  ValueId d[3];
  for (int j = 0; j < 3; ++j) d[j] = pl.translation[j] == 0 ? w[j] : em().binary(Op::Sub, w[j], em().num(pl.translation[j]));
  ValueId l[3];
  for (int i = 0; i < 3; ++i) {
    std::optional<ValueId> sum;
    for (int j = 0; j < 3; ++j) {
      const double r = pl.rotation[3 * j + i];
      if (r == 0) continue;
      const ValueId term = r == 1 ? d[j] : em().binary(Op::Mul, em().num(r), d[j]);
      sum = sum ? em().binary(Op::Add, *sum, term) : term;
    }
    CSG_CHECK(sum.has_value(), "lowering: a rotation with a zero column");
    l[i] = pl.scale == 1 ? *sum : em().binary(Op::Div, *sum, em().num(pl.scale));
  }
  const Sample inner = sample(s.a, Point{l[0], l[1], l[2]});
  const ValueId field = pl.scale == 1 ? inner.field : em().binary(Op::Mul, inner.field, em().num(pl.scale));
  if (pl.material < 0) return {field, inner.material, inner.colour};
  const auto id = static_cast<std::size_t>(pl.material);
  return {field, em().num(static_cast<double>(pl.material)),
          track_colour_ ? std::optional<Colour>(table_colour(id)) : std::nullopt};
}

namespace {

// The leaves of a union tree; false when one is not a place.
bool placed_leaves(const ShapeNode* s, std::vector<const ShapeNode*>& out) {
  if (s->kind == ShapeNode::Kind::Union) return placed_leaves(s->a, out) && placed_leaves(s->b, out);
  if (s->kind != ShapeNode::Kind::Place) return false;
  out.push_back(s);
  return true;
}

}  // namespace

void Lowerer::collect_instances(const ShapeNode* root, const Point& world, ir::Function& fn) {
  std::vector<const ShapeNode*> leaves;
  if (!placed_leaves(root, leaves)) return;
  // Shapes that lower to the same values (the builder shares equal IR) are one shape.
  std::map<std::pair<ValueId, ValueId>, std::uint32_t> shape_of;
  std::vector<Sample> locals;
  std::vector<const fe::Expr*> written;  // each local's shape argument where it was first placed
  for (const ShapeNode* leaf : leaves) {
    const Sample local = sample(leaf->a, world);
    auto [it, added] = shape_of.emplace(std::make_pair(local.field, local.material),
                                        static_cast<std::uint32_t>(module_.shapes.size() + locals.size()));
    if (added) {
      locals.push_back(local);
      written.push_back(leaf->expr);
    }
    render::Placement pl = leaf->placement;
    pl.shape = it->second;
    fn.instances.push_back(pl);
  }
  for (std::size_t i = 0; i < locals.size(); ++i) {
    ir::Function shape = extract(fn, locals[i].field, locals[i].material);
    shape.name = fn.name + ".shape" + std::to_string(module_.shapes.size());
    if (const fe::Expr* w = written[i]) shape.placed_as = ir::SourceRange{w->span.file, w->span.begin, w->span.end};
    module_.shapes.push_back(std::move(shape));
  }
}

}  // namespace csg::lower
