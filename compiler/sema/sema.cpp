#include "compiler/sema/sema.hpp"

#include <cmath>
#include <unordered_map>

#include <fmt/format.h>

#include "compiler/sema/checker.hpp"

namespace csg::fe {

bool check_program(Program& program, DiagEngine& diags) {
  sema::Checker checker(program, diags);
  return checker.run();
}

}  // namespace csg::fe

namespace csg::sema {

Checker::Checker(fe::Program& program, fe::DiagEngine& diags)
    : program_(program), diags_(diags), top_(program), consteval_(top_, bindings_) {
  items_.resize(program.modules.size());
  for (std::size_t m = 0; m < program.modules.size(); ++m) items_[m].resize(program.modules[m].items.size());
}

bool Checker::run() {
  const std::size_t errors_before = diags_.error_count();
  for (std::size_t m = 0; m < program_.modules.size(); ++m) {
    check_redefinitions(m);
    for (std::size_t i = 0; i < program_.modules[m].items.size(); ++i) {
      const TopLevelRef ref{m, i};
      active_.emplace_back(ref, item_name_span(top_.item(ref)));
      check_item(ref);
      active_.pop_back();
    }
  }
  if (!program_.modules.empty()) {
    const fe::Module& main = program_.modules.back();
    bool has_scene = false;
    for (const fe::Item& item : main.items) has_scene |= std::holds_alternative<fe::SceneItem>(item);
    if (!has_scene) diags_.error(fe::DiagKind::NoScene, fe::Span{main.file, 0, 0}, "the program defines no scene");
  }
  return diags_.error_count() == errors_before;
}

void Checker::check_defined_name(const std::string& name, fe::Span span) {
  if (is_reserved_name(name))
    diags_.error(fe::DiagKind::ReservedName, span, "'" + name + "' is a built-in name and cannot be defined");
}

void Checker::check_redefinitions(std::size_t module) {
  std::unordered_map<std::string, fe::Span> values, scenes;
  for (const fe::Item& item : program_.modules[module].items) {
    if (std::holds_alternative<fe::ImportItem>(item)) continue;
    const std::string& name = item_name(item);
    const fe::Span span = item_name_span(item);
    check_defined_name(name, span);
    auto& seen = std::holds_alternative<fe::SceneItem>(item) ? scenes : values;
    auto [it, inserted] = seen.emplace(name, span);
    if (!inserted) {
      diags_.error(fe::DiagKind::Redefinition, span, "redefinition of '" + name + "'")
          .notes.push_back({it->second, "first defined here"});
    }
  }
}

void Checker::check_item(TopLevelRef ref) {
  ItemInfo& info = items_[ref.module][ref.item];
  if (info.state != ItemState::Unchecked) return;
  info.state = ItemState::InProgress;
  // An item is checked in its own module with no locals, whatever led here.
  const std::size_t saved_module = module_;
  LocalScopes saved_locals;
  saved_locals.swap(locals_);
  module_ = ref.module;
  fe::Item& item = program_.modules[ref.module].items[ref.item];
  if (auto* param = std::get_if<fe::ParamItem>(&item)) {
    check_param_item(*param);
    items_[ref.module][ref.item].type = fe::Type::Num;
  } else if (auto* let = std::get_if<fe::LetDecl>(&item)) {
    items_[ref.module][ref.item].type = check_let_item(*let);
  } else if (auto* fn = std::get_if<fe::FnItem>(&item)) {
    items_[ref.module][ref.item].type = check_fn_item(*fn);
  } else if (auto* scene = std::get_if<fe::SceneItem>(&item)) {
    check_scene_item(*scene);
  }
  module_ = saved_module;
  locals_.swap(saved_locals);
  items_[ref.module][ref.item].state = ItemState::Done;
}

fe::Type Checker::item_type(TopLevelRef ref, fe::Span use) {
  ItemInfo& info = items_[ref.module][ref.item];
  if (info.state == ItemState::InProgress) {
    report_recursion(ref, use);
    return fe::Type::Error;
  }
  if (info.state == ItemState::Unchecked) {
    active_.emplace_back(ref, use);
    check_item(ref);
    active_.pop_back();
  }
  return items_[ref.module][ref.item].type;
}

void Checker::report_recursion(TopLevelRef ref, fe::Span use) {
  // The cycle is the part of the active chain from `ref` to here.
  std::size_t start = 0;
  while (start < active_.size() && !(active_[start].first == ref)) ++start;
  std::string chain;
  for (std::size_t i = start; i < active_.size(); ++i) chain += "'" + item_name(top_.item(active_[i].first)) + "' -> ";
  chain += "'" + item_name(top_.item(ref)) + "'";
  const bool direct = start + 1 >= active_.size();
  fe::Diagnostic& d = diags_.error(
      fe::DiagKind::Recursion, use,
      direct ? "'" + item_name(top_.item(ref)) + "' uses itself (recursion is not allowed)"
             : "recursion is not allowed: " + chain);
  for (std::size_t i = start + 1; i < active_.size(); ++i)
    d.notes.push_back({active_[i].second, "'" + item_name(top_.item(active_[i - 1].first)) + "' uses '" +
                                              item_name(top_.item(active_[i].first)) + "' here"});
  if (start < active_.size())
    d.notes.push_back({item_name_span(top_.item(ref)), "'" + item_name(top_.item(ref)) + "' is defined here"});
}

ConstResult Checker::require_constant(const fe::Expr& e, const std::string& what) {
  if (e.type == fe::Type::Error) return ConstResult{};  // already reported
  ConstResult r = consteval_.eval(e);
  if (r.state == Constness::Dynamic) {
    fe::Diagnostic& d =
        diags_.error(fe::DiagKind::NotConstant, e.span, what + " must be a compile-time constant, but " + r.why);
    if (r.culprit.begin != e.span.begin || r.culprit.end != e.span.end) d.notes.push_back({r.culprit, "not constant"});
  }
  return r;
}

void Checker::check_param_item(fe::ParamItem& param) {
  const std::string what = "param '" + param.name + "'";
  fe::Expr* parts[3] = {param.default_value.get(), param.lo.get(), param.hi.get()};
  const char* labels[3] = {"default value", "lower bound", "upper bound"};
  double values[3] = {0, 0, 0};
  bool all_known = true;
  for (int i = 0; i < 3; ++i) {
    if (!parts[i]) {
      all_known = false;
      continue;
    }
    check(*parts[i]);
    if (!expect(*parts[i], fe::Type::Num, "the " + std::string(labels[i]) + " of " + what)) {
      all_known = false;
      continue;
    }
    ConstResult r = require_constant(*parts[i], "the " + std::string(labels[i]) + " of " + what);
    // A shape-typed (sampled) part is dynamic and was reported above.
    if (r.state != Constness::Known || r.value.type != fe::Type::Num) {
      all_known = false;
      continue;
    }
    values[i] = r.value.v[0];
    if (!std::isfinite(values[i])) {
      diags_.error(fe::DiagKind::ParamOutOfRange, parts[i]->span,
                   "the " + std::string(labels[i]) + " of " + what + " must be finite, got " + fmt::format("{}", values[i]));
      all_known = false;
    }
  }
  if (!all_known) return;
  const double def = values[0], lo = values[1], hi = values[2];
  if (!(lo < hi)) {
    fe::Span range{param.lo->span.file, param.lo->span.begin, param.hi->span.end};
    diags_.error(fe::DiagKind::ParamOutOfRange, range,
                 fmt::format("the range of {} is empty: [{}, {}] (the lower bound must be below the upper)", what, lo, hi));
    return;
  }
  if (def < lo || def > hi)
    diags_.error(fe::DiagKind::ParamOutOfRange, param.default_value->span,
                 fmt::format("the default value {} of {} is outside its range [{}, {}]", def, what, lo, hi));
}

fe::Type Checker::check_let_item(fe::LetDecl& let) {
  if (!let.value) return fe::Type::Error;
  fe::Type t = check(*let.value);
  if (!let.annotated) return t;
  expect(*let.value, *let.annotated, "the value of '" + let.name + "'");
  return *let.annotated;
}

fe::Type Checker::check_fn_item(fe::FnItem& fn) {
  push_scope();
  for (fe::FnParam& param : fn.params) {
    check_defined_name(param.name, param.name_span);
    if (param.default_value) {
      // Defaults see the function's module and the parameters before them.
      check(*param.default_value);
      expect(*param.default_value, param.type, "the default of parameter '" + param.name + "'");
    }
    NameBinding b;
    b.kind = NameBinding::Kind::FnParam;
    declare_local({param.name, param.name_span, param.type, b});
  }
  fe::Type body = fn.body ? check(*fn.body) : fe::Type::Error;
  pop_scope();
  if (!fn.return_type) return body;
  if (fn.body && !compatible(body, *fn.return_type)) {
    diags_.error(fe::DiagKind::ReturnTypeMismatch, fn.body->span,
                 "'" + fn.name + "' is declared to return " + fe::type_name(*fn.return_type) + ", but its body is " +
                     fe::type_name(body));
  }
  return *fn.return_type;
}

void Checker::check_scene_item(fe::SceneItem& scene) {
  if (scene.value) {
    fe::Type t = check(*scene.value);
    if (t != fe::Type::Error && t != fe::Type::Shape && t != fe::Type::Num && t != fe::Type::Bool)
      diags_.error(fe::DiagKind::TypeMismatch, scene.value->span,
                   "scene '" + scene.name + "' must be a shape, a num or a condition, found " + fe::type_name(t));
  }
  if (!scene.bounds_lo || !scene.bounds_hi) return;
  const fe::Expr* corners[2] = {scene.bounds_lo.get(), scene.bounds_hi.get()};
  ConstValue values[2];
  bool all_known = true;
  for (int i = 0; i < 2; ++i) {
    fe::Expr& e = *(i == 0 ? scene.bounds_lo : scene.bounds_hi);
    check(e);
    const std::string what = std::string("the ") + (i == 0 ? "lower" : "upper") + " corner of the bounds of '" +
                             scene.name + "'";
    if (e.type != fe::Type::Vec3) {
      expect(e, fe::Type::Vec3, what);
      all_known = false;
      continue;
    }
    ConstResult r = require_constant(e, what);
    if (r.state != Constness::Known || r.value.type != fe::Type::Vec3) {
      all_known = false;
      continue;
    }
    values[i] = r.value;
  }
  if (!all_known) return;
  fe::Span both{corners[0]->span.file, corners[0]->span.begin, corners[1]->span.end};
  static const char* const kAxes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const double lo = values[0].v[a], hi = values[1].v[a];
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
      diags_.error(fe::DiagKind::InvalidBounds, both,
                   fmt::format("the bounds of '{}' must be finite, got {} .. {} on the {} axis", scene.name, lo, hi, kAxes[a]));
      return;
    }
    if (!(lo < hi)) {
      diags_.error(fe::DiagKind::InvalidBounds, both,
                   fmt::format("the bounds of '{}' are empty on the {} axis: lower {} is not below upper {}", scene.name,
                               kAxes[a], lo, hi));
      return;
    }
  }
}

}  // namespace csg::sema
