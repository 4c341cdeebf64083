#include "tools/viewer/live_scene.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <sstream>

#include "compiler/ir/interpreter.hpp"

namespace csg::viewer {
namespace {

std::vector<std::string> files_read(const driver::Compilation& c) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < c.sources.size(); ++i) {
    const std::string& name = c.sources.file(static_cast<fe::FileId>(i)).name();
    if (!name.empty() && name.front() != '<') out.push_back(name);  // not <stdlib>/...
  }
  return out;
}

}  // namespace

LiveScene::~LiveScene() {
  if (pending_.valid()) pending_.wait();
}

std::unique_ptr<driver::Compilation> LiveScene::compile() const {
  driver::CompileOptions options;
  options.sandbox_dir = request_.sandbox;
  return driver::compile_file(request_.file, options);
}

std::optional<ViewState> LiveScene::load(std::ostream& err, bool* usage_error) {
  auto c = compile();
  files_ = files_read(*c);
  files_.push_back(request_.file);
  if (!c->ok()) {
    c->diags.print(err);
    return std::nullopt;
  }
  if (std::string bad = driver::unknown_scene_message(*c->module, request_.scene); !bad.empty()) {
    err << "csgc: error: " << bad << "\n";
    *usage_error = true;
    return std::nullopt;
  }
  auto job = driver::make_job(*c, request_, err);
  if (!job) return std::nullopt;
  ViewState v;
  v.width = job->width;
  v.height = job->height;
  v.camera = v.home = job->camera;
  v.camera_given = !request_.camera.empty();
  for (std::size_t i = 0; i < c->module->params.size(); ++i) v.params.emplace_back(c->module->params[i].name, job->params[i]);
  v.t = job->t;
  v.eps = job->eps;
  v.shadow_eps = job->shadow_eps;
  v.max_steps = job->max_steps;
  v.effects = job->effects;
  v.open_bounds = request_.open_bounds;
  scene_ = job->scene;
  current_ = std::move(c);
  return v;
}

driver::SceneJob LiveScene::job(const ViewState& v, int width, int height) const {
  driver::SceneJob j = driver::scene_job(*current_->module, *scene_, width, height);
  j.camera = v.camera;
  j.params = ir::default_params(*current_->module);
  for (std::size_t i = 0; i < current_->module->params.size(); ++i)
    for (const auto& [name, value] : v.params)
      if (name == current_->module->params[i].name) j.params[i] = value;
  j.t = v.t;
  j.eps = v.eps;
  j.shadow_eps = v.shadow_eps;
  j.max_steps = v.max_steps;
  j.effects = v.effects;
  j.open_bounds = v.open_bounds;
  return j;
}

std::vector<std::string> LiveScene::files() const { return files_; }

void LiveScene::request_reload() {
  if (pending_.valid()) {
    again_ = true;
    return;
  }
  pending_ = std::async(std::launch::async, [this] { return compile(); });
}

void LiveScene::adopt_params(ViewState& v) const {
  std::vector<std::pair<std::string, double>> kept;
  for (const ir::ParamInfo& p : current_->module->params) {
    double value = p.default_value;
    for (const auto& [name, old] : v.params)
      if (name == p.name) value = std::clamp(old, p.lo, p.hi);
    kept.emplace_back(p.name, value);
  }
  v.params = std::move(kept);
}

bool LiveScene::poll_reload(ViewState& v) {
  if (!pending_.valid() || pending_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return false;
  std::unique_ptr<driver::Compilation> c = pending_.get();
  ++reloads_;
  files_ = files_read(*c);
  files_.push_back(request_.file);
  const ir::Function* scene = c->ok() ? driver::select_scene(*c, request_.scene) : nullptr;
  if (!scene) {  // errors in the file, or the scene is gone: keep the last good one
    std::ostringstream text;
    c->diags.print(text);
    diagnostics_ = text.str();
    std::cerr << diagnostics_ << std::flush;
  } else {
    current_ = std::move(c);
    scene_ = scene;
    diagnostics_.clear();
    adopt_params(v);
    std::cerr << "csgc view: reloaded " << request_.file << "\n";
  }
  if (again_) {
    again_ = false;
    request_reload();
  }
  return true;
}

}  // namespace csg::viewer
