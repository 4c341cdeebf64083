// csgc mesh FILE -o OUT.stl|OUT.obj|OUT.ply: the scene's surface as a
// triangle mesh, by interval-culled octree dual contouring (docs/mesh.md).
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#include <unistd.h>

#include "compiler/driver/render_setup.hpp"
#include "compiler/driver/renderers.hpp"
#include "compiler/ir/interpreter_field.hpp"  // describe_scene
#include "runtime/mesh/mesh.hpp"
#include "runtime/mesh/mesh_io.hpp"
#include "tools/csgc/commands.hpp"
#include "tools/csgc/option_checks.hpp"
#include "tools/csgc/sandbox_option.hpp"

namespace csg::cli {
namespace {

struct MeshArgs {
  driver::RenderRequest request;
  std::string output;
  int depth = 0;       // 0: not given
  int resolution = 0;  // 0: not given
  unsigned threads = 0;
  bool quiet = false;
};

// The octree depth for --resolution R: the least D with 2^D >= R.
int depth_for(int resolution) {
  int d = 1;
  while ((1 << d) < resolution) ++d;
  return d;
}

std::unique_ptr<render::Field> make_field(const driver::SceneJob& job) {
  return driver::cpu_field(job, driver::CpuEval::Auto);  // the tape VM where this CPU runs it
}

int run_mesh(MeshArgs a) {
  const auto format = mesh::format_of(a.output);
  if (!format) {
    std::cerr << "csgc: error: -o '" << a.output << "': the output must end in .stl, .obj or .ply\n";
    return kUsageError;
  }
  a.request.renderer = "reference";  // only the scene preparation is used
  a.request.renders = false;
  bool usage_error = false;  // an unknown --scene, as in render
  auto prepared = driver::prepare_render(a.request, std::cerr, &usage_error);
  if (!prepared) return usage_error ? kUsageError : kUserError;
  const driver::SceneJob& job = prepared->job;
  const render::SceneDesc desc = ir::describe_scene(*job.module, *job.scene);
  render::Region region{};
  for (int k = 0; k < 3; ++k) {
    region.lo[k] = desc.bounds_lo[k];
    region.hi[k] = desc.bounds_hi[k];
    if (!(region.hi[k] > region.lo[k]) || !std::isfinite(region.hi[k] - region.lo[k])) {
      std::cerr << "csgc: error: scene '" << desc.name << "': its bounds have zero size on "
                << "xyz"[k] << "; nothing to mesh\n";
      return kUserError;
    }
  }
  mesh::MeshOptions options;
  options.depth = a.resolution > 0 ? depth_for(a.resolution) : a.depth > 0 ? a.depth : 7;
  options.threads = a.threads > 0 ? a.threads : std::max(1u, std::thread::hardware_concurrency());
  options.material_count = static_cast<int>(desc.materials.size());
  // Progress on a terminal: one line, rewritten per octree level and stage.
  const bool show_progress = !a.quiet && ::isatty(2);
  if (show_progress)
    options.progress = [t0 = std::chrono::steady_clock::now()](int level, int depth, long long cells) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cerr << "\rmesh: ";
      if (level <= depth)
        std::cerr << "octree level " << level << "/" << depth << ", " << cells << " cells evaluated";
      else
        std::cerr << (level == depth + 1 ? "faces" : "materials") << "                  ";
      std::cerr << ", " << s << " s   " << std::flush;
    };
  auto field = make_field(job);
  mesh::MeshStats stats;
  const auto start = std::chrono::steady_clock::now();
  const mesh::Mesh m = mesh::mesh_field(*field, region, options, &stats);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (show_progress) std::cerr << "\n";
  const std::string error = mesh::write_mesh(a.output, *format, m);
  if (!error.empty()) {
    std::cerr << "csgc: error: " << error << "\n";
    return kUserError;
  }
  if (!a.quiet)
    std::cerr << "mesh: depth " << options.depth << ", " << stats.cells_evaluated << " cells evaluated, "
              << stats.cells_culled << " culled, " << stats.leaf_cells << " surface cells, " << m.vertices.size()
              << " vertices, " << m.triangles.size() << " triangles, " << seconds << " s\n";
  if (stats.open_edges > 0)
    std::cerr << "csgc: warning: " << stats.open_edges << " sign changes without four surface cells: the mesh has holes\n";
  return kOk;
}

}  // namespace

Runner add_mesh_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("mesh", "Triangulate a scene's surface to STL, OBJ or PLY");
  auto a = std::make_shared<MeshArgs>();
  cmd->add_option("file", a->request.file, "The .csg (or .csgir) file")->required();
  cmd->add_option("--scene", a->request.scene, "The scene (default: 'main', else the only one)");
  cmd->add_option("-o,--output", a->output, "OUT.stl (binary), OUT.obj or OUT.ply (normals, material per face)")
      ->required();
  auto* depth = cmd->add_option("--depth", a->depth, "Octree depth: 2^D cells per axis (default 7)")
                    ->check(CLI::Range(1, mesh::kMaxDepth));
  cmd->add_option("--resolution", a->resolution, "Cells per axis, rounded up to a power of two")
      ->check(CLI::Range(2, 1 << mesh::kMaxDepth))
      ->excludes(depth);
  cmd->add_option("--t", a->request.t, "Time (the 4th coordinate)")->check(finite_number_check());
  cmd->add_option("--param", a->request.params, "Set a parameter: NAME=VALUE (repeatable)")
      ->check(param_assignment_check());
  cmd->add_option("--threads", a->threads, "Threads (default: one per core)")->check(CLI::Range(1, 256));
  cmd->add_flag("--quiet", a->quiet, "No statistics on standard error");
  add_sandbox_option(*cmd, a->request.sandbox);
  return [a] { return run_mesh(*a); };
}

}  // namespace csg::cli
