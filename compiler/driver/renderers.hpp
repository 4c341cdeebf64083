#pragma once
// The renderers by name: csgc's --backend values, the conformance suite's
// backend list, the viewer's choice. Each entry turns a SceneJob into what
// its renderer takes (an interpreter Field and a SceneDesc, or an emitted
// GLSL program) and renders one frame. Adding a renderer (cpu, embree) is one
// entry here.
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/backend/glsl/glsl_backend.hpp"
#include "compiler/driver/cpu_eval.hpp"
#include "compiler/driver/render_setup.hpp"
#include "runtime/image/image.hpp"
#include "runtime/render/gl/glsl_renderer.hpp"
#include "runtime/render/cpu/render_cpu.hpp"
#include "runtime/render/embree/render_embree.hpp"
#include "runtime/render/reference/render_reference.hpp"

namespace csg::driver {

struct RendererOptions {
  std::string gl = "auto";  // glsl: auto, osmesa or egl
  unsigned threads = 0;     // CPU renderers: 0 is one per core
  // glsl: when set, one context and the programs it linked serve every frame
  // (csgc bench); made with the same --gl as `gl`.
  render::gl::GlSession* gl_session = nullptr;
  // cpu: the culling switches (runtime/render/cpu/render_cpu.hpp).
  bool cpu_region_cull = true;
  bool cpu_lookahead = true;  // --no-lookahead: off
  std::optional<bool> cpu_specialize{};  // unset: on with the tape VM (see cpu_frame)
  // The tape VM where this CPU runs it: with float boxes, 8 lanes per call
  // (docs/performance.md, "cpu on 3D scenes").
  CpuEval cpu_eval = CpuEval::Auto;
  // embree: primary rays in 8-ray packets (rtcIntersect8), else one at a time.
  bool embree_packets = true;
  // cpu: the field over float boxes (false: double boxes, the reference's
  // bits). On by default: the VM's 8-lane path, the fastest measured.
  bool cpu_float = true;
  // cpu: refine each hit inside its leaf where IA proves it safe (--refine).
  bool cpu_refine = false;
};

// One frame and its costs.
struct Frame {
  image::Image image;
  double render_ms = 0;   // rendering and readback
  double compile_ms = 0;  // shader compile and JIT (glsl only)
  long long capped_rays = 0;  // primary rays answered by the max_steps cap
  std::string summary;        // one line for --stats
};

struct Renderer {
  const char* name;
  const char* description;  // for --help
  // Precision traits: whether it bisects in float, the unit roundoff of that
  // arithmetic, the absolute error allowed on one sin/cos (2^-11 on the GPU).
  bool single_precision;
  double unit_roundoff;
  double trig_abs;
  // Whether it can run here; why not in `why`.
  bool (*available)(const RendererOptions& options, std::string* why);
  // Errors a user can act on (no GL context) are printed to err and give
  // nullopt; a program the backend emitted that does not build is an
  // InternalError.
  std::optional<Frame> (*render)(const SceneJob& job, const RendererOptions& options, std::ostream& err);
  // Whether it walks a scene's placed instances (and never evaluates the
  // flattened union, which the driver then does not optimize; a scene with a
  // point colour, which it casts as the union, is only slower for that).
  bool walks_instances;
};

const std::vector<Renderer>& renderers();

// One scene as a complete GL program: the GLSL backend's scene part, then
// the GL renderer's logic (docs/glsl-interface.md). `csgc compile --emit
// glsl` prints its fragment; the glsl entry renders it.
render::ShaderProgram glsl_program(const ir::Module& module, const ir::Function& scene,
                                   const backend::glsl::GlslOptions& options);
const Renderer* find_renderer(const std::string& name);
// The paper's gradient shading (`--gradient-shading`, the viewer's toggle):
// each hit pixel's color is its normal mapped to 0..1.
void shade_by_gradient(image::Image& img);
std::vector<std::string> renderer_names();

// The adapters behind the entries, for tests that want a renderer's own stats.
// An empty image when the job has no module or scene.
image::Image render_with_reference(const SceneJob& job, render::RenderStats* stats = nullptr, unsigned threads = 0);
// options.specialize is used as given (the registry's cpu entry picks it per evaluator).
image::Image render_with_cpu(const SceneJob& job, const render::CpuOptions& options, render::CpuStats* stats = nullptr,
                             CpuEval eval = CpuEval::Auto);
// Over the interpreter's Field, as the reference renderer.
image::Image render_with_embree(const SceneJob& job, const render::EmbreeOptions& options,
                                render::EmbreeStats* stats = nullptr);
// Throws std::invalid_argument on a job without module or scene (and on
// what render_glsl rejects), InternalError when the emitted program does not build.
image::Image render_with_glsl(const SceneJob& job, render::GlRenderStats* stats = nullptr,
                              const render::GlRenderOptions& options = {});

}  // namespace csg::driver
