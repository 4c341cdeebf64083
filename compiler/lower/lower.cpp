#include "compiler/lower/lower.hpp"

#include <cmath>

#include "compiler/lower/lowerer.hpp"
#include "compiler/ir/liveness.hpp"
#include "compiler/sema/binding.hpp"
#include "compiler/support/internal_error.hpp"

namespace csg::lower {

std::optional<ir::Module> lower_program(const fe::Program& program, fe::DiagEngine& diags) {
  Lowerer lowerer(program, diags);
  return lowerer.run();
}

Lowerer::Lowerer(const fe::Program& program, fe::DiagEngine& diags)
    : program_(program), diags_(diags), top_(program) {
  ir::MaterialInfo default_material;
  default_material.name = "default";
  module_.materials.push_back(default_material);
}

std::optional<ir::Module> Lowerer::run() {
  if (program_.modules.empty()) return std::nullopt;
  const std::size_t main = program_.modules.size() - 1;
  const auto& items = program_.modules[main].items;
  try {
    // Every param of the main module is a run-time argument, used or not.
    for (std::size_t i = 0; i < items.size(); ++i)
      if (std::holds_alternative<fe::ParamItem>(items[i])) param_index({main, i});
    for (const fe::Item& item : items)
      if (const auto* scene = std::get_if<fe::SceneItem>(&item)) lower_scene(*scene, main);
  } catch (const Abort&) {
    return std::nullopt;  // reported
  }
  if (failed_) return std::nullopt;
  return std::move(module_);
}

void Lowerer::lower_scene(const fe::SceneItem& scene, std::size_t module) {
  saw_point_colour_ = false;
  const std::size_t unrolled = unrolled_, shapes = module_.shapes.size();
  ir::Function fn = lower_function(scene, module);
  if (saw_point_colour_ && !failed_) {
    // Again, with colour: the loops unrolled count once, the placed shapes are collected once.
    unrolled_ = unrolled;
    module_.shapes.resize(shapes);
    track_colour_ = true;
    fn = lower_function(scene, module);
    track_colour_ = false;
  }
  module_.scenes.push_back(std::move(fn));
}

ir::Function Lowerer::lower_function(const fe::SceneItem& scene, std::size_t module) {
  ir::Function fn;
  fn.name = scene.name;
  if (scene.bounds_lo && scene.bounds_hi) {
    auto lo = constant_value(*scene.bounds_lo, module, 3, "the bounds of '" + scene.name + "'");
    auto hi = constant_value(*scene.bounds_hi, module, 3, "the bounds of '" + scene.name + "'");
    if (lo && hi) {
      fn.bounds_declared = true;
      for (std::size_t a = 0; a < 3; ++a) {
        fn.bounds_lo[a] = (*lo)[a];
        fn.bounds_hi[a] = (*hi)[a];
      }
    }
  }
  FunctionState state{std::make_unique<Emitter>(fn), {}, {}};
  FunctionState* saved = state_;
  state_ = &state;
  Ctx ctx{Scope{Env(), module}, Point{em().coord(ir::Op::X), em().coord(ir::Op::Y), em().coord(ir::Op::Z)}};
  if (scene.value->type == fe::Type::Bool) {
    CondField f = cond_to_field(eval_cond(*scene.value, ctx), false);
    fn.field = f.h;
    fn.material = f.material ? *f.material : em().num(0);
    fn.surface = f.surface;
    fn.colour = atom_colour(f);
  } else {
    const ShapeNode* shape = eval_shape(*scene.value, ctx);
    Sample result = sample(shape, ctx.point);
    fn.field = fn.surface = result.field;
    fn.material = result.material;
    collect_instances(shape, ctx.point, fn);
    fn.colour = result.colour;
  }
  state_ = saved;
  // Folding while emitting leaves its constant operands behind (`x^2` emits
  // the 2 before choosing pown): drop them so even unoptimized IR is lean.
  ir::remove_dead(fn);
  return fn;
}

std::optional<std::array<double, 4>> Lowerer::constant_value(const fe::Expr& e, std::size_t module, int size,
                                                             const std::string& what) {
  ir::Function scratch;
  FunctionState state{std::make_unique<Emitter>(scratch), {}, {}};
  FunctionState* saved = state_;
  state_ = &state;
  Ctx ctx{Scope{Env(), module}, Point{em().coord(ir::Op::X), em().coord(ir::Op::Y), em().coord(ir::Op::Z)}};
  Value v = eval_numeric(e, ctx);
  std::array<double, 4> out{};
  bool ok = v.n == size;
  for (int i = 0; ok && i < size; ++i) {
    auto c = em().constant(v.c[static_cast<std::size_t>(i)]);
    ok = c.has_value();
    if (ok) out[static_cast<std::size_t>(i)] = *c;
  }
  state_ = saved;
  if (ok) return out;
  diags_.error(fe::DiagKind::NotConstant, e.span, what + " must be a compile-time constant");
  failed_ = true;
  return std::nullopt;
}

std::int64_t Lowerer::param_index(sema::TopLevelRef ref) {
  auto key = std::make_pair(ref.module, ref.item);
  if (auto it = param_indexes_.find(key); it != param_indexes_.end()) return it->second;
  const auto& param = std::get<fe::ParamItem>(top_.item(ref));
  ir::ParamInfo info;
  info.name = param.name;
  const std::string what = "param '" + param.name + "'";
  auto def = constant_value(*param.default_value, ref.module, 1, "the default value of " + what);
  auto lo = constant_value(*param.lo, ref.module, 1, "the lower bound of " + what);
  auto hi = constant_value(*param.hi, ref.module, 1, "the upper bound of " + what);
  if (def && lo && hi) {
    info.default_value = (*def)[0];
    info.lo = (*lo)[0];
    info.hi = (*hi)[0];
    // Sema checks this when it can evaluate the parts; here it always can.
    if (!(std::isfinite(info.lo) && std::isfinite(info.hi) && info.lo < info.hi && info.lo <= info.default_value &&
          info.default_value <= info.hi)) {
      diags_.error(fe::DiagKind::ParamOutOfRange, param.span, what + " has an empty range or a default outside it");
      failed_ = true;
    }
  }
  const auto index = static_cast<std::int64_t>(module_.params.size());
  module_.params.push_back(info);
  param_indexes_.emplace(key, index);
  return index;
}

Value Lowerer::material_value(const fe::CallExpr& call, const Ctx& ctx) {
  const sema::BuiltinInfo& info = sema::builtin_info(sema::Builtin::Material);
  std::vector<sema::FormalParam> formals;
  for (const sema::BuiltinParam& p : info.params) formals.push_back({p.name, !p.required, std::nullopt});
  sema::BoundArgs bound = sema::bind_arguments(formals, call.args, info.name, call.span);
  ir::MaterialInfo m;
  m.name = material_name_hint_;
  double* numbers[5] = {nullptr, &m.specular, &m.shininess, &m.reflect, &m.transparency};
  // The colour and specular as values here: constants, or (a point colour)
  // what the scene's colour result carries; the table keeps the default's.
  std::array<std::optional<ValueId>, 4> colour;
  for (std::size_t p = 0; p < formals.size(); ++p) {
    if (bound.arg_for_param[p] < 0) {
      if (numbers[p]) *numbers[p] = info.params[p].default_value;
      continue;
    }
    const fe::Expr& arg = *call.args[static_cast<std::size_t>(bound.arg_for_param[p])].value;
    Value v = eval_numeric(arg, ctx);
    const int want = p == 0 ? 3 : 1;
    bool ok = v.n == want;
    for (int i = 0; ok && i < want; ++i) {
      const ValueId value = v.c[static_cast<std::size_t>(i)];
      auto c = em().constant(value);
      if (p <= 1) colour[p == 0 ? static_cast<std::size_t>(i) : 3] = value;
      if (!c && p <= 1) {
        saw_point_colour_ = true;
        continue;
      }
      ok = c.has_value();
      if (ok) (p == 0 ? m.color[i] : *numbers[p]) = *c;
    }
    if (!ok) {
      diags_.error(fe::DiagKind::NotConstant, arg.span,
                   std::string("material field '") + info.params[p].name + "' must be a compile-time constant");
      failed_ = true;
    }
  }
  auto same = [](const ir::MaterialInfo& a, const ir::MaterialInfo& b) {
    return a.color[0] == b.color[0] && a.color[1] == b.color[1] && a.color[2] == b.color[2] &&
           a.specular == b.specular && a.shininess == b.shininess && a.reflect == b.reflect &&
           a.transparency == b.transparency;
  };
  // Index 0 is the built-in default; user materials are distinct entries from 1 on.
  std::size_t id = 1;
  while (id < module_.materials.size() &&
         !(same(module_.materials[id], m) && (m.name.empty() || m.name == module_.materials[id].name)))
    ++id;
  if (id == module_.materials.size()) {
    if (m.name.empty()) m.name = "material" + std::to_string(id);
    module_.materials.push_back(m);
  }
  if (!track_colour_) return Value::material(em().num(static_cast<double>(id)), std::nullopt);
  Colour c = table_colour(id);
  for (std::size_t i = 0; i < c.size(); ++i)
    if (colour[i]) c[i] = *colour[i];
  return Value::material(em().num(static_cast<double>(id)), c);
}

}  // namespace csg::lower
