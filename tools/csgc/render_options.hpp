#pragma once
// The options `csgc render` and `csgc bench` share, and their parsing into a
// RenderJob. Values are checked here so a bad flag is a clear usage error.
#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/driver/driver.hpp"
#include "runtime/image/image.hpp"
#include "runtime/render/render_job.hpp"

namespace csg::cli {

struct RenderArgs {
  std::string file;
  std::string scene;
  std::string size = "512x512";
  std::string eps = "2^-16";
  std::string shadow_eps = "2^-10";
  int max_steps = 20000;
  std::string camera;
  double t = 0;
  std::vector<std::string> params;
  bool shadows = false;
  int reflections = 0;
  double transparency = 0;
  bool gradient_shading = false;
  std::string backend = "glsl";
  std::string gl = "auto";  // the GL context of --backend glsl: auto, osmesa or egl
  std::string sandbox;
};

void add_render_options(CLI::App& cmd, RenderArgs& a);

// "512x256" -> 512, 256 (1..16384 each).
bool parse_size(const std::string& text, int& w, int& h);
// A positive finite number, or "2^N" / "2^-N".
std::optional<double> parse_eps(const std::string& text);

// Fills a job for the selected scene of a compiled file; prints the error
// and returns nullopt on a bad value.
std::optional<render::RenderJob> make_job(driver::Compilation& c, const RenderArgs& a);

// A compiled file and the job for its selected scene, with the backend
// checked: what render and bench start from. Errors are printed.
struct PreparedRender {
  std::unique_ptr<driver::Compilation> compilation;
  render::RenderJob job;  // points into compilation
};
std::optional<PreparedRender> prepare_render(const RenderArgs& a);

// One frame with the chosen backend and its costs. GL failures are printed
// and give nullopt; a shader that does not compile is an internal error.
struct Frame {
  image::Image image;
  double render_ms = 0;   // rendering and readback
  double compile_ms = 0;  // shader compile and JIT (glsl only)
  long long capped_rays = 0;
  std::string summary;    // one line for --stats
};
std::optional<Frame> render_frame(const render::RenderJob& job, const std::string& backend,
                                  const std::string& gl = "auto");

}  // namespace csg::cli
