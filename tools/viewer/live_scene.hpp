#pragma once
// The scene the viewer shows and what the user set on it: the last good
// compilation of the file, recompiled in the background on a save; a failed
// compile keeps the last good one and its diagnostics as `csgc check`
// prints them. The view (camera, params by name, t, eps, effects) outlives
// reloads.
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "compiler/driver/render_setup.hpp"

namespace csg::viewer {

enum class ViewMode { Shaded, Depth, Normal, Material };

struct ViewState {
  int width = 512, height = 512;
  render::Camera camera;
  render::Camera home;       // the reset camera: --camera, else the default framing
  bool camera_given = false;  // home came from --camera
  std::vector<std::pair<std::string, double>> params;  // in the module's order
  double t = 0;
  double eps = 0x1p-16, shadow_eps = 0x1p-10;
  int max_steps = 20000;
  render::Effects effects;
  bool gradient = false;
  bool open_bounds = false;  // the bounds only clip rays (RenderJob::open_bounds)
  ViewMode mode = ViewMode::Shaded;
};

class LiveScene {
 public:
  explicit LiveScene(driver::RenderRequest request) : request_(std::move(request)) {}
  ~LiveScene();  // waits for a compile in flight

  // The first compile, in the foreground: the view from the request's values.
  // Errors are printed to err; *usage_error for an unknown --scene.
  std::optional<ViewState> load(std::ostream& err, bool* usage_error);

  const driver::Compilation& compilation() const { return *current_; }
  const ir::Function& scene() const { return *scene_; }
  // The job for the view at width x height (the view's camera and values).
  driver::SceneJob job(const ViewState& v, int width, int height) const;
  // Every file the last compile read (good or not), for the watcher.
  std::vector<std::string> files() const;

  // Starts a background compile (one at a time: a save during one starts another after it).
  void request_reload();
  // Called every frame: true when a compile finished; a good one is adopted
  // into the view (params kept by name, clamped to their new range).
  bool poll_reload(ViewState& v);
  const std::string& diagnostics() const { return diagnostics_; }  // of the last failed reload, else empty
  int reloads() const { return reloads_; }                         // finished, good or not

 private:
  std::unique_ptr<driver::Compilation> compile() const;
  void adopt_params(ViewState& v) const;

  driver::RenderRequest request_;
  std::unique_ptr<driver::Compilation> current_;
  const ir::Function* scene_ = nullptr;
  std::vector<std::string> files_;
  std::future<std::unique_ptr<driver::Compilation>> pending_;
  bool again_ = false;
  std::string diagnostics_;
  int reloads_ = 0;
};

}  // namespace csg::viewer
