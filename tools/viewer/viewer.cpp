#include "tools/viewer/viewer.hpp"

#define GLFW_INCLUDE_NONE
#include <GL/glcorearb.h>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <dlfcn.h>
#include <link.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "compiler/ir/printer.hpp"
#include "runtime/image/io.hpp"
#include "runtime/render/gl/gl_session.hpp"
#include "tools/viewer/camera_controls.hpp"
#include "tools/viewer/file_watcher.hpp"
#include "tools/viewer/live_scene.hpp"
#include "tools/viewer/script.hpp"

namespace csg::viewer {
namespace {

using Clock = std::chrono::steady_clock;

// Every library loaded once the window's context exists (libGL's vendor
// library, the Mesa driver it opened) stays loaded for the process's life:
// GL drivers do not survive being unloaded (runtime/render/gl never closes
// OSMesa's either), and glfwTerminate's dlclose would otherwise leave their
// allocations past exit with no module to name (LeakSanitizer's suppressions
// of Mesa, tests/lsan.supp, match by module).
void keep_loaded_libraries() {
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void*) {
        if (info->dlpi_name != nullptr && info->dlpi_name[0] != '\0') {
          void* h = dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
          if (h != nullptr) dlclose(h);  // drops only our reference: the library stays, marked NODELETE
        }
        return 0;
      },
      nullptr);
}

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

constexpr double kReloadTimeoutS = 20;
constexpr double kZero = 0, kOne = 1;  // the transparency slider's range

std::string glfw_error_text;
void on_glfw_error(int, const char* description) { glfw_error_text = description ? description : "?"; }

// The window and GLFW, torn down however run_viewer leaves.
struct GlfwWindow {
  GLFWwindow* window = nullptr;
  bool initialized = false;
  ~GlfwWindow() {
    if (window) glfwDestroyWindow(window);
    if (initialized) glfwTerminate();
  }
};

struct ImGuiGuard {
  bool glfw = false, gl = false;
  ~ImGuiGuard() {
    if (gl) ImGui_ImplOpenGL3_Shutdown();
    if (glfw) ImGui_ImplGlfw_Shutdown();
    if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
  }
};

// The few texture calls the display needs, beside the renderer's GlFunctions.
struct TextureGl {
  PFNGLGENTEXTURESPROC GenTextures = nullptr;
  PFNGLDELETETEXTURESPROC DeleteTextures = nullptr;
  PFNGLBINDTEXTUREPROC BindTexture = nullptr;
  PFNGLTEXIMAGE2DPROC TexImage2D = nullptr;
  PFNGLTEXPARAMETERIPROC TexParameteri = nullptr;
  PFNGLCLEARCOLORPROC ClearColor = nullptr;
  PFNGLCLEARPROC Clear = nullptr;
  PFNGLVIEWPORTPROC Viewport = nullptr;
  PFNGLREADPIXELSPROC ReadPixels = nullptr;
  PFNGLPIXELSTOREIPROC PixelStorei = nullptr;
  bool load() {
    GenTextures = reinterpret_cast<PFNGLGENTEXTURESPROC>(glfwGetProcAddress("glGenTextures"));
    DeleteTextures = reinterpret_cast<PFNGLDELETETEXTURESPROC>(glfwGetProcAddress("glDeleteTextures"));
    BindTexture = reinterpret_cast<PFNGLBINDTEXTUREPROC>(glfwGetProcAddress("glBindTexture"));
    TexImage2D = reinterpret_cast<PFNGLTEXIMAGE2DPROC>(glfwGetProcAddress("glTexImage2D"));
    TexParameteri = reinterpret_cast<PFNGLTEXPARAMETERIPROC>(glfwGetProcAddress("glTexParameteri"));
    ClearColor = reinterpret_cast<PFNGLCLEARCOLORPROC>(glfwGetProcAddress("glClearColor"));
    Clear = reinterpret_cast<PFNGLCLEARPROC>(glfwGetProcAddress("glClear"));
    Viewport = reinterpret_cast<PFNGLVIEWPORTPROC>(glfwGetProcAddress("glViewport"));
    ReadPixels = reinterpret_cast<PFNGLREADPIXELSPROC>(glfwGetProcAddress("glReadPixels"));
    PixelStorei = reinterpret_cast<PFNGLPIXELSTOREIPROC>(glfwGetProcAddress("glPixelStorei"));
    return GenTextures && DeleteTextures && BindTexture && TexImage2D && TexParameteri && ClearColor && Clear &&
           Viewport && ReadPixels && PixelStorei;
  }
};

// The image as the selected view shows it (color replaced, other channels kept).
void apply_view(image::Image& img, const ViewState& v, const std::vector<ir::MaterialInfo>& materials) {
  if (v.mode == ViewMode::Shaded) {
    if (v.gradient) driver::shade_by_gradient(img);
    return;
  }
  float near = INFINITY, far = 0;
  for (int j = 0; j < img.height; ++j)
    for (int i = 0; i < img.width; ++i)
      if (img.hit(i, j)) {
        near = std::min(near, img.depth[img.index(i, j)]);
        far = std::max(far, img.depth[img.index(i, j)]);
      }
  for (int j = 0; j < img.height; ++j)
    for (int i = 0; i < img.width; ++i) {
      const std::size_t k = img.index(i, j);
      float rgb[3] = {0, 0, 0};
      if (img.hit(i, j)) {
        if (v.mode == ViewMode::Depth) {
          const float g = far > near ? 1.0f - 0.85f * (img.depth[k] - near) / (far - near) : 1.0f;
          rgb[0] = rgb[1] = rgb[2] = g;
        } else if (v.mode == ViewMode::Normal) {
          for (std::size_t c = 0; c < 3; ++c) rgb[c] = 0.5f + 0.5f * img.normal[3 * k + c];
        } else {
          const std::uint32_t m = img.material[k] < materials.size() ? img.material[k] : 0;
          for (std::size_t c = 0; c < 3; ++c) rgb[c] = static_cast<float>(materials.empty() ? 0.8 : materials[m].color[c]);
        }
      }
      for (std::size_t c = 0; c < 3; ++c) img.rgba[4 * k + c] = rgb[c];
      img.rgba[4 * k + 3] = 1;
    }
}

class Viewer {
 public:
  explicit Viewer(const ViewerOptions& o) : options_(o), scene_(o.request) {}
  ~Viewer() {
    if (texture_) tex_.DeleteTextures(1, &texture_);  // while the window's context lives
  }
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;
  int run();

 private:
  bool open_window();
  void frame();
  void handle_input();
  void panel();
  void run_script();
  bool step(const Step& s);  // false: blocked until a later frame
  void fail(const Step& s, fe::DiagKind kind, const std::string& message);
  bool render(int divisor);  // false: the renderer failed (printed)
  bool ensure_full_frame();
  void upload(const image::Image& img);
  void draw_image();
  bool write_window(const std::string& path, std::string& error);
  void copy_camera();
  void screenshot(const std::string& path);

  ViewerOptions options_;
  LiveScene scene_;
  ViewState view_;
  FileWatcher watcher_;
  std::unique_ptr<Script> script_;
  GlfwWindow glfw_;
  std::unique_ptr<render::gl::GlSession> session_;
  ImGuiGuard imgui_;
  TextureGl tex_;
  GLuint texture_ = 0;
  int tex_w_ = 0, tex_h_ = 0;

  image::Image shown_;       // the last full or reduced frame, as displayed
  bool dirty_ = true;        // the view changed since the last frame
  bool full_ = false;        // shown_ is the current view at full size
  bool reduced_ = false;     // shown_ is a reduced frame, to refine when the input stops
  bool render_failed_ = false;
  double full_ms_ = 0;       // the last full frame's render time
  double frame_ms_ = 0;
  double compile_ms_ = 0;
  long long capped_ = 0;
  Clock::time_point last_input_{};
  bool playing_ = false;
  long long swaps_ = 0;
  std::string status_;  // the panel's last message (screenshot written, camera copied)
  std::string screenshot_path_ = "csgc-view.png";
  float log2_eps_ = -16;

  // Script state.
  std::size_t pc_ = 0;
  enum class Wait { None, Frame, Draw, Reload, WindowShot } wait_ = Wait::None;
  long long wait_swaps_ = 0;
  Clock::time_point wait_deadline_{};
  int reloads_consumed_ = 0;
  std::string window_shot_;
  const Step* window_shot_step_ = nullptr;
  bool quit_ = false;
  int rc_ = 0;
};

int Viewer::run() {
  if (!options_.script.empty()) {
    script_ = read_script(options_.script);
    if (!script_->ok()) {
      script_->diags.print(std::cerr);
      return 1;
    }
  }
  bool usage_error = false;
  auto v = scene_.load(std::cerr, &usage_error);
  if (!v) return usage_error ? 2 : 1;
  view_ = *v;
  view_.gradient = options_.gradient_shading;
  log2_eps_ = static_cast<float>(std::log2(view_.eps));
  if (!open_window()) return 1;
  watcher_.watch(scene_.files());
  while (!quit_ && !glfwWindowShouldClose(glfw_.window)) frame();
  return rc_;
}

bool Viewer::open_window() {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) {
    std::cerr << "csgc: error: csgc view needs a display (GLFW: " << glfw_error_text
              << "); without one run it under Xvfb: xvfb-run -a csgc view FILE\n";
    return false;
  }
  glfw_.initialized = true;
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  const std::string title = "csgc view: " + options_.request.file;
  glfw_.window = glfwCreateWindow(view_.width, view_.height, title.c_str(), nullptr, nullptr);
  if (!glfw_.window) {
    std::cerr << "csgc: error: no GL 4.5 core window (GLFW: " << glfw_error_text << ")\n";
    return false;
  }
  glfwMakeContextCurrent(glfw_.window);
  keep_loaded_libraries();
  glfwSwapInterval(script_ ? 0 : 1);
  try {
    session_ = std::make_unique<render::gl::GlSession>(&glfwGetProcAddress, "GLFW window");
  } catch (const render::gl::GlError& e) {
    std::cerr << "csgc: error: " << e.what() << "\n";
    return false;
  }
  if (!tex_.load()) {
    std::cerr << "csgc: error: the window's GL lacks texture entry points\n";
    return false;
  }
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
  imgui_.glfw = ImGui_ImplGlfw_InitForOpenGL(glfw_.window, true);
  imgui_.gl = ImGui_ImplOpenGL3_Init("#version 450");
  if (!imgui_.glfw || !imgui_.gl) {
    std::cerr << "csgc: error: ImGui could not start on this window\n";
    return false;
  }
  return true;
}

void Viewer::frame() {
  const bool busy = script_ || dirty_ || playing_ || reduced_;
  if (busy) glfwPollEvents();
  else glfwWaitEventsTimeout(0.1);  // wakes for the watcher and background compiles
  if (watcher_.changed()) scene_.request_reload();
  if (scene_.poll_reload(view_)) {
    watcher_.watch(scene_.files());
    if (scene_.diagnostics().empty()) dirty_ = true;
  }
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  if (!script_) handle_input();
  panel();
  if (script_) run_script();
  if (playing_) {
    view_.t += static_cast<double>(ImGui::GetIO().DeltaTime);
    dirty_ = true;
  }
  const bool interacting = ms_since(last_input_) < 150;
  if (dirty_ && !quit_) {
    int divisor = 1;
    const double slow = options_.interactive_ms;  // frames slower than this are drawn reduced while dragged
    if (interacting && full_ms_ > slow)
      while (divisor < 8 && full_ms_ / (divisor * divisor) > slow) divisor *= 2;
    render(divisor);
  } else if (reduced_ && !interacting && !quit_) {
    render(1);  // refine once the input stops
  }
  draw_image();
  ImGui::Render();
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(glfw_.window, &fw, &fh);
  tex_.Viewport(0, 0, fw, fh);
  tex_.ClearColor(0.1f, 0.1f, 0.12f, 1);
  tex_.Clear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (!window_shot_.empty()) {
    std::string error;
    if (!write_window(window_shot_, error)) fail(*window_shot_step_, fe::DiagKind::ScriptStepFailed, error);
    window_shot_.clear();
    wait_ = Wait::None;
  }
  glfwSwapBuffers(glfw_.window);
  ++swaps_;
}

void Viewer::handle_input() {
  ImGuiIO& io = ImGui::GetIO();
  bool moved = false;
  if (!io.WantCaptureMouse) {
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0)) {
      orbit(view_.camera, -0.4 * static_cast<double>(io.MouseDelta.x), 0.4 * static_cast<double>(io.MouseDelta.y));
      moved = io.MouseDelta.x != 0 || io.MouseDelta.y != 0;
    } else if (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0)) {
      pan(view_.camera, static_cast<double>(io.MouseDelta.x), static_cast<double>(io.MouseDelta.y), static_cast<int>(io.DisplaySize.x), static_cast<int>(io.DisplaySize.y));
      moved = io.MouseDelta.x != 0 || io.MouseDelta.y != 0;
    }
    if (io.MouseWheel != 0) {
      zoom(view_.camera, std::pow(0.9, io.MouseWheel));
      moved = true;
    }
  }
  if (!io.WantCaptureKeyboard) {
    const bool shift = io.KeyShift;
    const auto key = [](int k) { return ImGui::IsKeyPressed(k, true); };
    const double step = shift ? 20 : 5;
    if (key(GLFW_KEY_LEFT)) { shift ? pan(view_.camera, -step, 0, view_.width, view_.height) : orbit(view_.camera, -step, 0); moved = true; }
    if (key(GLFW_KEY_RIGHT)) { shift ? pan(view_.camera, step, 0, view_.width, view_.height) : orbit(view_.camera, step, 0); moved = true; }
    if (key(GLFW_KEY_UP)) { shift ? pan(view_.camera, 0, -step, view_.width, view_.height) : orbit(view_.camera, 0, step); moved = true; }
    if (key(GLFW_KEY_DOWN)) { shift ? pan(view_.camera, 0, step, view_.width, view_.height) : orbit(view_.camera, 0, -step); moved = true; }
    if (key(GLFW_KEY_EQUAL) || key(GLFW_KEY_KP_ADD) || key(GLFW_KEY_PAGE_UP)) { zoom(view_.camera, 0.9); moved = true; }
    if (key(GLFW_KEY_MINUS) || key(GLFW_KEY_KP_SUBTRACT) || key(GLFW_KEY_PAGE_DOWN)) { zoom(view_.camera, 1 / 0.9); moved = true; }
    if (key(GLFW_KEY_R)) { view_.camera = view_.home; dirty_ = true; }
    if (ImGui::IsKeyPressed(GLFW_KEY_C, false)) copy_camera();
    if (ImGui::IsKeyPressed(GLFW_KEY_B, false)) { view_.open_bounds = !view_.open_bounds; dirty_ = true; }
    if (ImGui::IsKeyPressed(GLFW_KEY_SPACE, false)) playing_ = !playing_;
    if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false) || ImGui::IsKeyPressed(GLFW_KEY_Q, false))
      glfwSetWindowShouldClose(glfw_.window, GLFW_TRUE);
  }
  if (moved) {
    dirty_ = true;
    last_input_ = Clock::now();
  }
  // A window resized by the user renders at its new size.
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(glfw_.window, &fw, &fh);
  if (fw > 0 && fh > 0 && (fw != view_.width || fh != view_.height)) {
    view_.width = fw;
    view_.height = fh;
    dirty_ = true;
    last_input_ = Clock::now();
  }
}

void Viewer::panel() {
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(300, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("csgc view");
  bool changed = false;
  const ir::Module& m = *scene_.compilation().module;
  ImGui::Text("%s  [%s]", scene_.scene().name.c_str(), options_.request.renderer.c_str());
  ImGui::Text("frame %.0f ms (%dx%d%s), %lld capped rays", frame_ms_, shown_.width, shown_.height,
              full_ ? "" : ", reduced", capped_);
  if (compile_ms_ > 0) ImGui::Text("shader compile %.0f ms", compile_ms_);
  if (ImGui::SliderFloat("eps", &log2_eps_, -24, -4, "2^%.1f")) {
    view_.eps = std::exp2(static_cast<double>(log2_eps_));
    changed = true;
  }
  for (std::size_t i = 0; i < view_.params.size() && i < m.params.size(); ++i) {
    const ir::ParamInfo& p = m.params[i];
    changed |= ImGui::SliderScalar(p.name.c_str(), ImGuiDataType_Double, &view_.params[i].second, &p.lo, &p.hi, "%.4g");
  }
  if (ImGui::Button(playing_ ? "pause" : "play")) playing_ = !playing_;
  ImGui::SameLine();
  changed |= ImGui::DragScalar("t", ImGuiDataType_Double, &view_.t, 0.01f, nullptr, nullptr, "%.3f");
  if (ImGui::CollapsingHeader("effects and view", ImGuiTreeNodeFlags_DefaultOpen)) {
    changed |= ImGui::Checkbox("shadows", &view_.effects.shadows);
    changed |= ImGui::SliderInt("reflections", &view_.effects.reflections, 0, 4);
    changed |= ImGui::SliderScalar("transparency", ImGuiDataType_Double, &view_.effects.transparency,
                                   &kZero, &kOne, "%.2f");
    changed |= ImGui::Checkbox("gradient shading", &view_.gradient);
    changed |= ImGui::Checkbox("open bounds (B)", &view_.open_bounds);
    int mode = static_cast<int>(view_.mode);
    const char* modes[] = {"shaded", "depth", "normal", "material"};
    for (int k = 0; k < 4; ++k) {
      if (k > 0) ImGui::SameLine();
      changed |= ImGui::RadioButton(modes[k], &mode, k);
    }
    view_.mode = static_cast<ViewMode>(mode);
  }
  if (ImGui::CollapsingHeader("materials")) {
    for (const ir::MaterialInfo& mat : m.materials) {
      const ImVec4 c(static_cast<float>(mat.color[0]), static_cast<float>(mat.color[1]), static_cast<float>(mat.color[2]), 1);
      ImGui::ColorButton(mat.name.c_str(), c, ImGuiColorEditFlags_NoTooltip);
      ImGui::SameLine();
      ImGui::Text("%s  reflect %.2g  transparency %.2g", mat.name.c_str(), mat.reflect, mat.transparency);
    }
  }
  if (ImGui::Button("reset camera")) {
    view_.camera = view_.home;
    changed = true;
  }
  ImGui::SameLine();
  if (ImGui::Button("copy camera")) copy_camera();
  ImGui::InputText("##shot", &screenshot_path_);
  ImGui::SameLine();
  if (ImGui::Button("screenshot")) screenshot(screenshot_path_);
  if (!status_.empty()) ImGui::TextWrapped("%s", status_.c_str());
  if (!scene_.diagnostics().empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1));
    ImGui::TextUnformatted("the file has errors; showing the last good scene:");
    ImGui::TextUnformatted(scene_.diagnostics().c_str());
    ImGui::PopStyleColor();
  }
  ImGui::End();
  if (changed) {
    dirty_ = true;
    last_input_ = Clock::now();
  }
}

void Viewer::copy_camera() {
  const std::string text = "--camera " + render::format_camera(view_.camera);
  std::cout << text << std::endl;
  glfwSetClipboardString(glfw_.window, text.c_str());
  status_ = "copied: " + text;
}

void Viewer::screenshot(const std::string& path) {
  if (!ensure_full_frame()) return;
  image::WriteResult w = image::write_image(path, shown_);
  status_ = w.ok() ? "wrote " + path : "error: " + w.error;
}

void Viewer::fail(const Step& s, fe::DiagKind kind, const std::string& message) {
  fe::Diagnostic& d = script_->diags.error(kind, s.arg_span, message);
  script_->diags.print(std::cerr, d);
  rc_ = 1;
  quit_ = true;
}

void Viewer::run_script() {
  while (!quit_) {
    if (wait_ == Wait::Frame) {
      if (render_failed_) {
        fail(script_->steps[pc_ - 1], fe::DiagKind::ScriptStepFailed, "wait-frame: the frame could not be rendered");
        return;
      }
      if (dirty_ || !full_ || swaps_ <= wait_swaps_) return;
      wait_ = Wait::None;
    } else if (wait_ == Wait::Draw) {
      if (render_failed_) {
        fail(script_->steps[pc_ - 1], fe::DiagKind::ScriptStepFailed, "wait-draw: the frame could not be rendered");
        return;
      }
      if (dirty_ || swaps_ <= wait_swaps_) return;
      wait_ = Wait::None;
    } else if (wait_ == Wait::Reload) {
      if (scene_.reloads() > reloads_consumed_) {
        ++reloads_consumed_;
        wait_ = Wait::None;
      } else {
        if (Clock::now() > wait_deadline_)
          fail(script_->steps[pc_ - 1], fe::DiagKind::ScriptStepFailed,
               "wait-reload: no reload within " + std::to_string(static_cast<int>(kReloadTimeoutS)) + " s");
        return;
      }
    } else if (wait_ == Wait::WindowShot) {
      return;
    }
    if (pc_ >= script_->steps.size()) {  // the end of the script quits
      quit_ = true;
      return;
    }
    if (!step(script_->steps[pc_++])) return;
  }
}

bool Viewer::step(const Step& s) {
  switch (s.kind) {
    case StepKind::Size:
      view_.width = s.width;
      view_.height = s.height;
      glfwSetWindowSize(glfw_.window, s.width, s.height);
      dirty_ = true;
      return true;
    case StepKind::Camera: {
      std::string error;
      auto cam = render::parse_camera(s.text, view_.camera, error);
      if (!cam) {
        fail(s, fe::DiagKind::ScriptSyntax, "camera: " + error);
        return false;
      }
      view_.camera = *cam;
      dirty_ = true;
      return true;
    }
    case StepKind::Orbit:  // as a drag: it counts as input, so a slow frame is drawn reduced
      orbit(view_.camera, s.a, s.b);
      dirty_ = true;
      last_input_ = Clock::now();
      return true;
    case StepKind::Param: {
      const ir::Module& m = *scene_.compilation().module;
      for (std::size_t i = 0; i < m.params.size() && i < view_.params.size(); ++i) {
        if (m.params[i].name != s.text) continue;
        if (s.a < m.params[i].lo || s.a > m.params[i].hi) {
          fail(s, fe::DiagKind::ParamValueOutOfRange,
               "param " + s.text + " " + ir::format_number(s.a) + ": outside the declared range [" +
                   ir::format_number(m.params[i].lo) + ", " + ir::format_number(m.params[i].hi) + "]");
          return false;
        }
        view_.params[i].second = s.a;
        dirty_ = true;
        return true;
      }
      std::string known;
      for (const auto& p : m.params) known += (known.empty() ? "" : ", ") + p.name;
      fail(s, fe::DiagKind::UnknownParam,
           "param " + s.text + ": no such parameter (parameters: " + (known.empty() ? "none" : known) + ")");
      return false;
    }
    case StepKind::Time:
      view_.t = s.a;
      dirty_ = true;
      return true;
    case StepKind::Eps:
      view_.eps = s.a;
      log2_eps_ = static_cast<float>(std::log2(s.a));
      dirty_ = true;
      return true;
    case StepKind::Toggle:
      switch (s.toggle) {
        case Toggle::Shadows: view_.effects.shadows = !view_.effects.shadows; break;
        case Toggle::Reflections: view_.effects.reflections = view_.effects.reflections > 0 ? 0 : 1; break;
        case Toggle::Transparency: view_.effects.transparency = view_.effects.transparency > 0 ? 0 : 0.5; break;
        case Toggle::Gradient: view_.gradient = !view_.gradient; break;
        case Toggle::OpenBounds: view_.open_bounds = !view_.open_bounds; break;
      }
      dirty_ = true;
      return true;
    case StepKind::WaitFrame:
      wait_ = Wait::Frame;
      wait_swaps_ = swaps_;
      return false;
    case StepKind::Screenshot: {
      if (!ensure_full_frame()) {
        fail(s, fe::DiagKind::ScriptStepFailed, "screenshot: the frame could not be rendered");
        return false;
      }
      image::WriteResult w = image::write_image(s.text, shown_);
      if (!w.ok()) {
        fail(s, fe::DiagKind::ScriptStepFailed, "screenshot: " + w.error);
        return false;
      }
      return true;
    }
    case StepKind::ScreenshotWindow:
      window_shot_ = s.text;
      window_shot_step_ = &s;
      wait_ = Wait::WindowShot;
      return false;
    case StepKind::CopyCamera: copy_camera(); return true;
    case StepKind::WaitReload:
      wait_ = Wait::Reload;
      wait_deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kReloadTimeoutS));
      return false;
    case StepKind::Quit: quit_ = true; return false;
    case StepKind::WaitDraw:
      wait_ = Wait::Draw;
      wait_swaps_ = swaps_;
      return false;
    case StepKind::PrintFrame:
      std::cout << "frame " << shown_.width << "x" << shown_.height << (full_ ? " full" : " reduced") << ", "
                << (session_ ? session_->programs_held() : 0) << " programs held" << std::endl;
      return true;
    case StepKind::Close:  // what the window's close button does: the main loop ends, exit 0
      glfwSetWindowShouldClose(glfw_.window, GLFW_TRUE);
      return false;
  }
  return false;
}

bool Viewer::ensure_full_frame() { return (!dirty_ && full_) || render(1); }

bool Viewer::render(int divisor) {
  const int w = std::max(1, view_.width / divisor), h = std::max(1, view_.height / divisor);
  const driver::SceneJob job = scene_.job(view_, w, h);
  const driver::Renderer& r = *driver::find_renderer(options_.request.renderer);
  driver::RendererOptions ro = options_.renderer;
  ro.gl_session = options_.request.renderer == "glsl" ? session_.get() : nullptr;
  const auto t0 = Clock::now();
  std::optional<driver::Frame> f = r.render(job, ro, std::cerr);
  dirty_ = false;
  full_ = reduced_ = false;
  render_failed_ = !f;
  if (!f) return false;  // printed; tried again when the view changes
  // The frame's own cost, without a first shader compile (a reload, a new effect).
  frame_ms_ = f->compile_ms > 0 ? f->render_ms : ms_since(t0);
  compile_ms_ = f->compile_ms;
  if (divisor == 1) full_ms_ = frame_ms_;
  capped_ = f->capped_rays;
  shown_ = std::move(f->image);
  apply_view(shown_, view_, scene_.compilation().module->materials);
  full_ = divisor == 1;
  reduced_ = !full_;
  upload(shown_);
  return true;
}

void Viewer::upload(const image::Image& img) {
  std::vector<std::uint8_t> bytes(4 * static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height));
  for (std::size_t p = 0; p < bytes.size() / 4; ++p) {
    for (std::size_t c = 0; c < 3; ++c) {
      const float v = image::linear_to_srgb(std::clamp(img.rgba[4 * p + c], 0.0f, 1.0f));
      bytes[4 * p + c] = static_cast<std::uint8_t>(std::lround(v * 255.0f));
    }
    bytes[4 * p + 3] = 255;
  }
  if (!texture_) tex_.GenTextures(1, &texture_);
  tex_.BindTexture(GL_TEXTURE_2D, texture_);
  tex_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  tex_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  tex_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  tex_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
  tex_w_ = img.width;
  tex_h_ = img.height;
}

void Viewer::draw_image() {
  if (!texture_) return;
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  // Fit the view's aspect into the window (a reduced frame is stretched to it).
  const float aspect = static_cast<float>(view_.width) / static_cast<float>(view_.height);
  float w = d.x, h = d.x / aspect;
  if (h > d.y) {
    h = d.y;
    w = d.y * aspect;
  }
  const ImVec2 lo((d.x - w) / 2, (d.y - h) / 2), hi(lo.x + w, lo.y + h);
  ImGui::GetBackgroundDrawList()->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture_)), lo, hi);
}

bool Viewer::write_window(const std::string& path, std::string& error) {
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(glfw_.window, &fw, &fh);
  std::vector<std::uint8_t> px(4 * static_cast<std::size_t>(fw) * static_cast<std::size_t>(fh));
  tex_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  tex_.ReadPixels(0, 0, fw, fh, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  image::Image img(fw, fh);
  for (int j = 0; j < fh; ++j)
    for (int i = 0; i < fw; ++i) {
      const std::size_t src = 4 * (static_cast<std::size_t>(fh - 1 - j) * static_cast<std::size_t>(fw) + static_cast<std::size_t>(i));
      const std::size_t dst = 4 * img.index(i, j);
      for (std::size_t c = 0; c < 3; ++c) img.rgba[dst + c] = image::srgb_to_linear(px[src + c] / 255.0f);
      img.rgba[dst + 3] = 1;
    }
  image::WriteResult w = image::write_png(path, img);
  error = w.error;
  return w.ok();
}

}  // namespace

int run_viewer(const ViewerOptions& options) {
  Viewer v(options);
  return v.run();
}

}  // namespace csg::viewer
