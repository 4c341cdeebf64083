#include "compiler/driver/scene_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <variant>

#include "compiler/ir/interpreter_field.hpp"
#include "compiler/ir/printer.hpp"

namespace csg::driver {
namespace {

// Where a scene's warnings point: its name in the main file, when there is one.
fe::Span scene_span(const Compilation& c, const std::string& name) {
  if (c.program && !c.program->modules.empty())
    for (const fe::Item& item : c.program->modules.back().items)
      if (const auto* s = std::get_if<fe::SceneItem>(&item); s && s->name == name) return s->name_span;
  return fe::Span{0, 0, 0};
}

// What a warning about fn names and where it points: a scene by its name; a
// placed shape by its argument to place(...) as written (blanks collapsed,
// long text cut), at that argument.
struct Subject {
  fe::Span where;
  std::string name;
};
Subject subject(const Compilation& c, const ir::Function& fn) {
  if (!fn.placed_as) return {scene_span(c, fn.name), "scene '" + fn.name + "'"};
  const ir::SourceRange& r = *fn.placed_as;
  const std::string_view text = c.sources.file(r.file).text().substr(r.begin, r.end - r.begin);
  std::string written;
  for (char ch : text) {
    const bool blank = ch == ' ' || ch == '\n' || ch == '\t' || ch == '\r';
    if (!blank) written += ch;
    else if (!written.empty() && written.back() != ' ') written += ' ';
  }
  constexpr std::size_t kMax = 40;
  if (written.size() > kMax) written = written.substr(0, kMax) + "...";
  return {fe::Span{r.file, r.begin, r.end}, "placed shape '" + written + "'"};
}

std::string region_text(const ir::Box3& r) {
  std::string s;
  for (int k = 0; k < 3; ++k)
    s += std::string(k ? " x " : "") + "[" + ir::format_number(r.lo[k]) + ", " + ir::format_number(r.hi[k]) + "]";
  return s;
}

}  // namespace

ir::ProvenBounds prove_scene_bounds(Compilation& c, const ir::Function& scene, double t,
                                    std::span<const double> params) {
  ir::Box3 region = ir::default_bounds_region();
  if (scene.bounds_declared)
    for (int k = 0; k < 3; ++k) {
      region.lo[k] = scene.bounds_lo[k];
      region.hi[k] = scene.bounds_hi[k];
    }
  const ir::ProvenBounds proven =
      ir::prove_bounds(*c.module, scene, ia::Interval<double>::point(t), params, region);
  const Subject who = subject(c, scene);
  if (proven.empty) {
    c.diags.warning(fe::DiagKind::EmptyShape, who.where,
                    who.name + " is empty: no point of " + region_text(region) + " has f <= 0");
  } else if (!scene.bounds_declared && proven.faces_reached != 0) {
    std::string faces;
    for (int k = 0; k < 6; ++k)
      if (proven.faces_reached & (1u << k)) faces += std::string(faces.empty() ? "" : ", ") + ir::face_name(k / 2, k % 2);
    // A placed shape has no bounds of its own to declare (its scene's bounds clip it).
    c.diags.warning(fe::DiagKind::BoundsClipped, who.where,
                    who.name + (scene.placed_as ? "" : " declares no bounds and") + " reaches the face" +
                        (faces.find(',') == std::string::npos ? " " : "s ") + faces + " of " + region_text(region) +
                        ": its box is clipped there");
  }
  return proven;
}

void prove_instance_bounds(Compilation& c, const ir::Function& scene, double t, std::span<const double> params) {
  ir::Module& m = *c.module;
  std::vector<bool> proven(m.shapes.size(), false);
  for (const render::Placement& pl : scene.instances) {
    if (proven.at(pl.shape)) continue;
    proven[pl.shape] = true;
    ir::Function& shape = m.shapes[pl.shape];
    shape.bounds_declared = false;
    const ir::ProvenBounds b = prove_scene_bounds(c, shape, t, params);
    for (int k = 0; k < 3; ++k) {
      // An empty shape is a point box: nothing there to hit.
      shape.bounds_lo[k] = b.empty ? 0 : b.box.lo[k];
      shape.bounds_hi[k] = b.empty ? 0 : b.box.hi[k];
    }
  }
  if (scene.bounds_declared || scene.instances.empty()) return;
  const render::SceneDesc d = ir::describe_scene(m, scene);
  ir::Function& fn = m.scenes[static_cast<std::size_t>(&scene - m.scenes.data())];
  for (int k = 0; k < 3; ++k) {
    fn.bounds_lo[k] = HUGE_VAL;
    fn.bounds_hi[k] = -HUGE_VAL;
  }
  for (const render::Instance& in : d.instances)
    for (int k = 0; k < 3; ++k) {
      fn.bounds_lo[k] = std::min(fn.bounds_lo[k], in.world.lo[k]);
      fn.bounds_hi[k] = std::max(fn.bounds_hi[k], in.world.hi[k]);
    }
}

}  // namespace csg::driver
