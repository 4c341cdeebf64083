#pragma once
// `csgc view --script STEPS`: one command a line, read and checked before the
// window opens, so a malformed line is a located error (STEPS:line:col,
// [script-syntax]) and nothing is drawn. Commands are listed in docs/cli.md.
#include <memory>
#include <string>
#include <vector>

#include "compiler/frontend/diag.hpp"
#include "compiler/frontend/source.hpp"
#include "runtime/render/core/camera.hpp"

namespace csg::viewer {

enum class StepKind { Size, Camera, Orbit, Param, Time, Eps, Toggle, WaitFrame, Screenshot, ScreenshotWindow,
                      CopyCamera, WaitReload, Quit, WaitDraw, PrintFrame, Close };

enum class Toggle { Shadows, Reflections, Transparency, Gradient, OpenBounds };

struct Step {
  StepKind kind = StepKind::Quit;
  fe::Span span;      // the command word
  fe::Span arg_span;  // the first argument (the command word when there is none)
  std::string text;   // camera text, param name, screenshot path
  double a = 0, b = 0;  // orbit DX DY, param value, t, eps
  int width = 0, height = 0;
  Toggle toggle = Toggle::Shadows;
};

struct Script {
  fe::SourceManager sources;
  fe::DiagEngine diags{sources};
  std::vector<Step> steps;
  bool ok() const { return !diags.has_errors(); }
};

// Reads and checks every line; errors are in diags (a file that cannot be
// read is one too, at 1:1).
std::unique_ptr<Script> read_script(const std::string& path);

}  // namespace csg::viewer
