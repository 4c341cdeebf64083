// csgc eval: the reference interpreter (or a built kernel) from the command line, at points,
// over boxes (interval arithmetic) and for gradients, one query or a batch.
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "compiler/driver/driver.hpp"
#include "compiler/driver/render_setup.hpp"
#include "compiler/ir/interpreter_field.hpp"
#include "compiler/kernel_build/scene_kernel.hpp"
#include "runtime/render/kernel/kernel_field.hpp"
#include "tools/csgc/batch_input.hpp"
#include "tools/csgc/commands.hpp"
#include "tools/csgc/evaluator.hpp"
#include "tools/csgc/option_checks.hpp"
#include "tools/csgc/sandbox_option.hpp"

namespace csg::cli {
namespace {

struct EvalArgs {
  std::string file;
  std::string expr;
  std::string scene;
  std::vector<double> point, box;
  std::string points_file, boxes_file;
  bool gradient = false;
  bool material = false;
  bool colour = false;
  double t = 0;
  std::vector<std::string> params;
  std::string precision = "double";
  std::string sandbox;
  std::string backend = "interp";
};

// %.17g, except that every NaN prints as "nan" (printf shows its sign bit).
std::string num(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void print_point_result(const Evaluator& ev, const EvalArgs& a, double x, double y, double z) {
  if (a.gradient) {
    Gradient g = ev.gradient(x, y, z);
    std::printf("%s %s %s\n", num(g.dx).c_str(), num(g.dy).c_str(), num(g.dz).c_str());
  } else if (a.colour) {
    const Shading s = ev.shading(x, y, z);
    std::printf("%s %s %s %s %s %s\n", num(ev.value(x, y, z)).c_str(), s.material.c_str(), num(s.r).c_str(),
                num(s.g).c_str(), num(s.b).c_str(), num(s.specular).c_str());
  } else if (a.material) {
    std::printf("%s %s\n", num(ev.value(x, y, z)).c_str(), ev.material_name(x, y, z).c_str());
  } else {
    std::printf("%s\n", num(ev.value(x, y, z)).c_str());
  }
}

void print_box_result(const Evaluator& ev, const std::vector<double>& b) {
  BoxResult r = ev.box(b[0], b[1], b[2], b[3], b[4], b[5]);
  if (r.empty)
    std::printf("empty\n");
  else
    std::printf("%s %s\n", num(r.lo).c_str(), num(r.hi).c_str());
}

bool valid_box(const std::vector<double>& b, std::string& why) {
  static const char* axis[] = {"x", "y", "z"};
  for (std::size_t i = 0; i < 3; ++i) {
    if (!(b[2 * i] <= b[2 * i + 1])) {
      why = std::string("box ") + axis[i] + " range [" + std::to_string(b[2 * i]) + ", " +
            std::to_string(b[2 * i + 1]) + "] is empty or NaN (want LO <= HI)";
      return false;
    }
  }
  return true;
}

int run_batch(const Evaluator& ev, const EvalArgs& a, const std::string& path, bool boxes) {
  std::ifstream file;
  std::istream* in = &std::cin;
  std::string name = "<stdin>";
  if (path != "-") {
    if (!open_batch_file(path, a.sandbox, file)) return kUserError;
    in = &file;
    name = path;
  }
  BatchReader reader(*in, name, boxes ? 6 : 3);
  while (auto q = reader.next()) {
    if (boxes) {
      std::string why;
      if (!valid_box(*q, why)) {
        std::fflush(stdout);
        std::cerr << name << ": error: " << why << "\n";
        return kUserError;
      }
      print_box_result(ev, *q);
    } else {
      print_point_result(ev, a, (*q)[0], (*q)[1], (*q)[2]);
    }
  }
  std::fflush(stdout);
  if (!reader.error().empty()) {
    std::cerr << reader.error() << "\n";
    return kUserError;
  }
  return kOk;
}

// The interpreter's Field, or (--backend kernel) the scene built through the
// kernel cache into a .so and loaded. Null after printing a setup error.
std::unique_ptr<Evaluator> make_evaluator(const ir::Module& m, const ir::Function& scene, const EvalArgs& a,
                                          const std::vector<double>& params) {
  const Precision precision = a.precision == "float" ? Precision::Float : Precision::Double;
  if (a.backend == "interp")
    return std::make_unique<Evaluator>(ir::interpreter_field(m, scene, a.t, params), ir::describe_scene(m, scene),
                                       precision);
  kbuild::LoadedKernel k;
  try {
    k = kbuild::load_scene_kernel(m, scene);
  } catch (const kbuild::BuildError& e) {
    std::cerr << "csgc: error: " << e.what() << "\n";
    return nullptr;
  }
  return std::make_unique<Evaluator>(render::kernel_field(k.kernel, a.t, params),
                                     render::kernel_scene(k.kernel->descriptor()), precision);
}

int run_eval(const EvalArgs& a) {
  int modes = !a.point.empty() + !a.box.empty() + !a.points_file.empty() + !a.boxes_file.empty();
  if (modes != 1) {
    std::cerr << "csgc: error: eval needs exactly one of --point, --box, --points, --boxes\n";
    return kUsageError;
  }
  if (a.file.empty() == a.expr.empty()) {
    std::cerr << "csgc: error: eval needs a FILE or --expr EXPRESSION (not both)\n";
    return kUsageError;
  }
  if (a.gradient && (!a.box.empty() || !a.boxes_file.empty())) {
    std::cerr << "csgc: error: --gradient works with --point and --points, not boxes\n";
    return kUsageError;
  }
  if (a.colour && (a.gradient || !a.box.empty() || !a.boxes_file.empty())) {
    std::cerr << "csgc: error: --colour works with --point and --points, not with --gradient or boxes\n";
    return kUsageError;
  }
  if (std::string why; !a.box.empty() && !valid_box(a.box, why)) {
    std::cerr << "csgc: error: --box: " << why << "\n";
    return kUsageError;
  }
  driver::CompileOptions opts;
  opts.sandbox_dir = a.sandbox;
  auto c = a.expr.empty() ? driver::compile_file(a.file, opts) : driver::compile_expression(a.expr, opts);
  if (!c->ok()) {
    c->diags.print(std::cerr);
    return kUserError;
  }
  if (std::string bad = driver::unknown_scene_message(*c->module, a.scene); !bad.empty()) {
    std::cerr << "csgc: error: " << bad << "\n";
    return kUsageError;
  }
  const ir::Function* scene = driver::select_scene(*c, a.scene);
  if (!scene) {
    c->diags.print(std::cerr);
    return kUserError;
  }
  std::string error;
  auto params = driver::resolve_params(*c->module, a.params, error);
  if (!params) {
    std::cerr << "csgc: error: " << error << "\n";
    return kUserError;
  }
  std::unique_ptr<Evaluator> made = make_evaluator(*c->module, *scene, a, *params);
  if (!made) return kUserError;
  const Evaluator& ev = *made;
  if (!a.point.empty()) {
    print_point_result(ev, a, a.point[0], a.point[1], a.point[2]);
    return kOk;
  }
  if (!a.box.empty()) {
    print_box_result(ev, a.box);
    return kOk;
  }
  return run_batch(ev, a, a.points_file.empty() ? a.boxes_file : a.points_file, !a.boxes_file.empty());
}

}  // namespace

Runner add_eval_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("eval", "Evaluate a scene at points, over boxes, or its gradient");
  auto a = std::make_shared<EvalArgs>();
  cmd->add_option("file", a->file, "The .csg (or .csgir) file");
  cmd->add_option("--expr", a->expr, "Evaluate this expression over x, y, z (the stdlib is imported)");
  cmd->add_option("--scene", a->scene, "The scene to evaluate (default: 'main', else the only one)");
  cmd->add_option("--point", a->point, "Print the value at X Y Z (%.17g)")->expected(3);
  cmd->add_option("--box", a->box, "Print the enclosure 'LO HI' over X0 X1 Y0 Y1 Z0 Z1")->expected(6);
  cmd->add_option("--points", a->points_file, "Evaluate each 'X Y Z' line of this file ('-' = stdin)");
  cmd->add_option("--boxes", a->boxes_file, "Enclose each 'X0 X1 Y0 Y1 Z0 Z1' line of this file ('-' = stdin)");
  cmd->add_flag("--gradient", a->gradient, "Print the gradient 'DX DY DZ' instead of the value");
  cmd->add_flag("--material", a->material, "Also print the material name at the point");
  cmd->add_flag("--colour,--color", a->colour,
                "Print 'VALUE MATERIAL_NAME R G B SPECULAR': the material a hit at the point is shaded with, "
                "and its colour and specular there (the scene's point colour, where it has one)");
  cmd->add_option("--t", a->t, "Time (the 4th coordinate)")->check(finite_number_check())->capture_default_str();
  cmd->add_option("--param", a->params, "Set a parameter: NAME=VALUE (repeatable)")->check(param_assignment_check());
  cmd->add_option("--precision", a->precision, "Arithmetic: double or float")
      ->check(CLI::IsMember({"double", "float"}))->capture_default_str();
  cmd->add_option("--backend", a->backend,
                  "interp (the reference interpreter) or kernel (the scene built with csgc build's cache into a "
                  ".so and loaded)")
      ->check(CLI::IsMember({"interp", "kernel"}))->capture_default_str();
  add_sandbox_option(*cmd, a->sandbox);
  return [a] { return run_eval(*a); };
}

}  // namespace csg::cli
