#pragma once
// Scene preparation, shared by every front end (csgc render and bench, the
// tests, later the viewer and the embedding example): compile a file, choose
// a scene, resolve its params, frame it, and hand a SceneJob to a renderer
// from the registry (compiler/driver/renderers.hpp). Errors are printed to
// the given stream in csgc's format ("csgc: error: ...", or located
// diagnostics) and give nullopt.
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/driver/driver.hpp"
#include "runtime/render/core/render_job.hpp"
#include "runtime/render/core/scene.hpp"

namespace csg::driver {

// What to render, as text values from a command line or a UI.
struct RenderRequest {
  std::string file;
  std::string scene;
  std::string size = "512x512";
  std::string eps = "2^-16";
  std::string shadow_eps = "2^-10";
  int max_steps = 20000;
  std::string camera;
  double t = 0;
  std::vector<std::string> params;  // NAME=VALUE
  bool shadows = false;
  int reflections = 0;
  double transparency = 0;
  bool open_bounds = false;       // the bounds only clip rays (RenderJob::open_bounds)
  std::string renderer = "glsl";  // a name in the registry
  std::string gl = "auto";        // the GL context of glsl: auto, osmesa or egl
  std::string sandbox;            // non-empty: every file read must resolve inside it
  // false: only the scene preparation is used and the caller evaluates the
  // scene's Field itself (mesh, --2d), so a scene of instances' flattened
  // union is optimized even where the renderer walks the instances.
  bool renders = true;
};

// "512x256" -> 512, 256 (1..16384 each).
bool parse_size(const std::string& text, int& w, int& h);
// A positive finite number, or "2^N" / "2^-N".
std::optional<double> parse_eps(const std::string& text);

// Turns NAME=VALUE strings into a full parameter vector (defaults filled in),
// checking names and ranges; nullopt with a message on error.
std::optional<std::vector<double>> resolve_params(const ir::Module& m, const std::vector<std::string>& assignments,
                                                  std::string& error);

// One scene of a compiled module and the job that renders it: what the
// registry's renderers take. module and scene point into a Compilation.
struct SceneJob : render::RenderJob {
  const ir::Module* module = nullptr;
  const ir::Function* scene = nullptr;
};

// A job for `scene` framed by the default camera at size x size (tests, tools).
SceneJob scene_job(const ir::Module& module, const ir::Function& scene, int width, int height);

// Fills the job for the selected scene of a compiled file. A scene that
// declares no bounds gets its proven box (scene_bounds.hpp) written into
// c.module, so every renderer casts in it; its warnings are printed to err.
std::optional<SceneJob> make_job(Compilation& c, const RenderRequest& r, std::ostream& err);

// A compiled file and the job for its selected scene, with the renderer
// checked available: what render and bench start from.
struct PreparedRender {
  std::unique_ptr<Compilation> compilation;
  SceneJob job;  // points into compilation
};
// *usage_error (when given) is set for a --scene that names no scene (exit 2).
std::optional<PreparedRender> prepare_render(const RenderRequest& r, std::ostream& err, bool* usage_error = nullptr);

}  // namespace csg::driver
