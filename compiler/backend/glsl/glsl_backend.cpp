#include "compiler/backend/glsl/glsl_backend.hpp"

#include <algorithm>
#include <set>
#include <sstream>

#include "compiler/backend/c_like/c_like_printer.hpp"
#include "compiler/backend/glsl/glsl_target.hpp"
#include "compiler/backend/glsl/pown.hpp"
#include "compiler/backend/glsl/prelude.hpp"
#include "compiler/support/internal_error.hpp"
#include "csg/interval/fp.hpp"

namespace csg::backend::glsl {
namespace {

using c_like::Mode;

const char* type_spelling(UniformType t) {
  switch (t) {
    case UniformType::Float: return "float";
    case UniformType::Int: return "int";
    case UniformType::Vec2: return "vec2";
    case UniformType::Vec3: return "vec3";
  }
  return "float";
}

std::vector<UniformInfo> uniforms_for(const ir::Module& module, bool time, const std::vector<std::int64_t>& params,
                                      const GlslOptions& o) {
  std::vector<UniformInfo> u = {
      {"u_resolution", UniformType::Vec2, "W, H in pixels"},
      {"u_eye", UniformType::Vec3, "camera position"},
      {"u_right", UniformType::Vec3, "camera right (unit)"},
      {"u_up", UniformType::Vec3, "camera up' = right x forward (unit)"},
      {"u_forward", UniformType::Vec3, "camera forward (unit)"},
      {"u_tan_half_fov", UniformType::Float, "tan(fov / 2)"},
      {"u_ortho_half_width", UniformType::Float, "orthographic: half the view's width (0: perspective)"},
      {"u_eps", UniformType::Float, "bisection epsilon (absolute, along the unit ray)"},
      {"u_max_steps", UniformType::Int, "interval evaluations per ray before the cap answer"},
      {"u_open_bounds", UniformType::Int, "1: the bounds only clip rays; 0: they cut solids (a cut face)"},
  };
  if (o.shadows) u.push_back({"u_shadow_eps", UniformType::Float, "shadow-ray epsilon"});
  // t and params are vec2 enclosures of their real values (flushed_enclosure).
  if (time) u.push_back({"u_time", UniformType::Vec2, "time t: [lo, hi] around it"});
  for (std::int64_t i : params) {
    const ir::ParamInfo& p = module.params[static_cast<std::size_t>(i)];
    UniformInfo info{param_uniform(p), UniformType::Vec2, "param " + p.name + ": [lo, hi] around it"};
    info.param_index = static_cast<int>(i);
    info.lo = p.lo;
    info.hi = p.hi;
    u.push_back(info);
  }
  if (o.reflections) u.push_back({"u_reflections", UniformType::Int, "reflection rays per chain"});
  if (o.transparency) u.push_back({"u_transparency", UniformType::Float, "transparency of materials without their own"});
  return u;
}

std::string vec3_literal(float a, float b, float c) {
  return "vec3(" + float_literal(a) + ", " + float_literal(b) + ", " + float_literal(c) + ")";
}

// Bounds (widened to floats that contain them), the normal step and materials.
void emit_constants(std::ostream& os, const ir::Module& module, const ir::Function& scene, const GlslOptions& o) {
  const auto& b0 = scene.bounds_lo;
  const auto& b1 = scene.bounds_hi;
  os << "const vec3 B_LO = " << vec3_literal(ia::float_down(b0[0]), ia::float_down(b0[1]), ia::float_down(b0[2]))
     << ";\n";
  os << "const vec3 B_HI = " << vec3_literal(ia::float_up(b1[0]), ia::float_up(b1[1]), ia::float_up(b1[2])) << ";\n";
  const double extent = std::max({b1[0] - b0[0], b1[1] - b0[1], b1[2] - b0[2]});
  os << "const float NORMAL_H = " << float_literal(static_cast<float>(extent * 0x1p-12)) << ";  // 2^-12 max extent\n";
  const std::size_t n = module.materials.size();
  if (n == 0) internal_error("glsl: a module with scenes has material 0");
  auto array = [&](const char* name, auto get) {
    os << "const float " << name << "[" << n << "] = float[" << n << "](";
    for (std::size_t i = 0; i < n; ++i) os << (i ? ", " : "") << float_literal(static_cast<float>(get(module.materials[i])));
    os << ");\n";
  };
  os << "const int NUM_MATERIALS = " << n << ";\n";
  os << "const vec3 MAT_COLOR[" << n << "] = vec3[" << n << "](";
  for (std::size_t i = 0; i < n; ++i) {
    const auto& c = module.materials[i].color;
    os << (i ? ", " : "") << vec3_literal(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]));
  }
  os << ");\n";
  array("MAT_SPECULAR", [](const ir::MaterialInfo& m) { return m.specular; });
  array("MAT_SHININESS", [](const ir::MaterialInfo& m) { return m.shininess; });
  array("MAT_REFLECT", [](const ir::MaterialInfo& m) { return m.reflect; });
  if (o.transparency) array("MAT_TRANSPARENCY", [](const ir::MaterialInfo& m) { return m.transparency; });
}

void emit_function(std::ostream& os, const std::string& signature, const ir::Function& fn, ir::ValueId result,
                   const GlslTarget& target, Mode mode) {
  const ir::ValueId roots[] = {result};
  os << signature << " {\n";
  c_like::print_statements(os, fn, c_like::live_values(fn, roots), target, mode, "  ");
  os << "  return " << c_like::value_name(result) << ";\n}\n";
}

// vec4 colour_point(vec3 p): the colour result (r, g, b, specular), only in
// scenes with a point colour.
void emit_colour_function(std::ostream& os, const ir::Function& fn, const GlslTarget& target) {
  const auto& c = *fn.colour;
  os << "vec4 colour_point(vec3 p) {\n";
  c_like::print_statements(os, fn, c_like::live_values(fn, c), target, Mode::Point, "  ");
  os << "  return vec4(" << c_like::value_name(c[0]) << ", " << c_like::value_name(c[1]) << ", "
     << c_like::value_name(c[2]) << ", " << c_like::value_name(c[3]) << ");\n}\n";
}

bool is_library_file(const std::string& file) { return file.rfind("ia_", 0) == 0 || file == "point.glsl"; }

}  // namespace

GlslProgram emit_glsl(const ir::Module& module, const ir::Function& scene, const GlslOptions& options) {
  GlslProgram prog;
  const GlslTarget target(module);

  // What the scene reads, over all its results.
  const std::vector<bool> live = c_like::live_values(scene, scene.results());
  prog.uniforms = uniforms_for(module, c_like::reads_time(scene, live), c_like::params_read(scene, live), options);

  std::ostringstream code;
  code << "// The scene's field over a box (interval), its surface and material at a point.\n";
  emit_function(code, "vec2 F_interval(vec2 X, vec2 Y, vec2 Z)", scene, scene.field, target, Mode::Interval);
  emit_function(code, "float surface_point(vec3 p)", scene, scene.surface, target, Mode::Point);
  emit_function(code, "float material_point(vec3 p)", scene, scene.material, target, Mode::Point);
  if (scene.colour) emit_colour_function(code, scene, target);
  const std::string scene_code = code.str();

  // Prelude: the library sections the scene code calls, and ray_axis, which
  // the renderer's bisection calls (docs/glsl-interface.md).
  std::set<std::string> emitted;
  std::vector<const PreludeSection*> library;
  std::vector<std::string> roots = {"base", "ray_axis"};
  const std::set<std::string> calls = called_names(scene_code);
  for (const auto& name : calls) {
    const PreludeSection* s = find_section(name);
    if (s && is_library_file(s->file)) roots.push_back(name);
  }
  const std::set<std::int64_t> powers = pown_exponents(calls);
  if (!powers.empty()) roots.push_back("ipown_chain");
  collect_sections(roots, emitted, library);

  std::ostringstream fs;
  fs << "#version 450 core\n";
  fs << "// Generated by csgc (docs/glsl-backend.md): scene '" << scene.name
     << "' ray-cast by interval bisection (docs/rendering.md);\n"
        "// the scene part, then the GL renderer's logic (docs/glsl-interface.md).\n";
  fs << "// Effects:" << (options.shadows ? " shadows" : "") << (options.reflections ? " reflections" : "")
     << (options.transparency ? " transparency" : "")
     << (!options.shadows && !options.reflections && !options.transparency ? " none" : "")
     << "; outward rounding " << (options.outward_rounding ? "on" : "OFF (unsound)") << ".\n";
  fs << "// Uniforms:\n";
  for (const auto& u : prog.uniforms) {
    fs << "//   " << type_spelling(u.type) << ' ' << u.name << ": " << u.meaning;
    if (u.param_index >= 0) fs << " in [" << u.lo << ", " << u.hi << "]";
    fs << "\n";
  }
  fs << "layout(location = 0) out vec4 o_color;\n"
        "layout(location = 1) out vec4 o_normal_depth;\n"
        "layout(location = 2) out float o_material;\n"
        "layout(location = 3) out float o_steps;\n";
  for (const auto& u : prog.uniforms) fs << "uniform " << type_spelling(u.type) << ' ' << u.name << ";\n";
  fs << "const bool IA_OUTWARD = " << (options.outward_rounding ? "true" : "false") << ";\n";
  // The effects the renderer's logic compiles in (#if, 0 or 1).
  fs << "#define CSG_SHADOWS " << int{options.shadows} << "\n#define CSG_REFLECTIONS " << int{options.reflections}
     << "\n#define CSG_TRANSPARENCY " << int{options.transparency} << "\n";
  if (scene.colour) fs << "#define CSG_POINT_COLOUR 1\n";  // shading calls colour_point
  emit_constants(fs, module, scene, options);
  for (const auto* s : library) fs << "\n" << s->text;
  for (std::int64_t n : powers) fs << "\n" << pown_function(n);
  fs << "\n" << scene_code;
  prog.fragment = fs.str();

  prog.vertex =
      "#version 450 core\n"
      "// One full-screen triangle from gl_VertexID (no attributes).\n"
      "void main() {\n"
      "  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));\n"
      "  gl_Position = vec4(2.0 * p - 1.0, 0.0, 1.0);\n"
      "}\n";
  return prog;
}

}  // namespace csg::backend::glsl
