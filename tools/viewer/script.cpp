#include "tools/viewer/script.hpp"

#include <cmath>
#include <cstdlib>
#include <optional>
#include <string_view>

#include "compiler/driver/numbers.hpp"
#include "compiler/driver/render_setup.hpp"
#include "compiler/frontend/source_reader.hpp"

namespace csg::viewer {
namespace {

struct Word {
  std::string text;
  fe::Span span;
};

// Splits one line (offset `start` in the file) at blanks; '#' starts a comment.
std::vector<Word> words(std::string_view line, std::uint32_t start, fe::FileId file) {
  std::vector<Word> out;
  std::size_t i = 0;
  while (i < line.size()) {
    if (line[i] == ' ' || line[i] == '\t' || line[i] == '\r') {
      ++i;
      continue;
    }
    if (line[i] == '#') break;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    const auto b = static_cast<std::uint32_t>(start + i), e = static_cast<std::uint32_t>(start + j);
    out.push_back({std::string(line.substr(i, j - i)), fe::Span{file, b, e}});
    i = j;
  }
  return out;
}

struct Command {
  const char* name;
  StepKind kind;
  int args;
  const char* usage;
};

constexpr Command kCommands[] = {
    {"size", StepKind::Size, 1, "size WxH"},
    {"camera", StepKind::Camera, 1, "camera eye=X,Y,Z,at=X,Y,Z,up=X,Y,Z,fov=DEG"},
    {"orbit", StepKind::Orbit, 2, "orbit DX DY (degrees)"},
    {"param", StepKind::Param, 2, "param NAME VALUE"},
    {"t", StepKind::Time, 1, "t T"},
    {"eps", StepKind::Eps, 1, "eps E (a number or 2^N)"},
    {"toggle", StepKind::Toggle, 1, "toggle shadows|reflections|transparency|gradient|open-bounds"},
    {"wait-frame", StepKind::WaitFrame, 0, "wait-frame"},
    {"screenshot", StepKind::Screenshot, 1, "screenshot PATH.png|PATH.exr"},
    {"screenshot-window", StepKind::ScreenshotWindow, 1, "screenshot-window PATH.png"},
    {"copy-camera", StepKind::CopyCamera, 0, "copy-camera"},
    {"wait-reload", StepKind::WaitReload, 0, "wait-reload"},
    {"quit", StepKind::Quit, 0, "quit"},
    {"wait-draw", StepKind::WaitDraw, 0, "wait-draw"},
    {"print-frame", StepKind::PrintFrame, 0, "print-frame"},
    {"close", StepKind::Close, 0, "close"},
};

bool ends_with(const std::string& s, const char* suffix) {
  const std::string x(suffix);
  return s.size() > x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
}

std::optional<double> finite(const std::string& text) {
  auto v = driver::parse_number(text);
  if (!v || !std::isfinite(*v)) return std::nullopt;
  return v;
}

// Fills the step's values from its arguments; false after reporting.
bool parse_args(Script& s, Step& st, const std::vector<Word>& w) {
  const auto bad = [&](const Word& at, const std::string& why) {
    s.diags.error(fe::DiagKind::ScriptSyntax, at.span, why);
    return false;
  };
  switch (st.kind) {
    case StepKind::Size:
      if (!driver::parse_size(w[1].text, st.width, st.height))
        return bad(w[1], "size '" + w[1].text + "': expected WxH, each 1..16384");
      return true;
    case StepKind::Camera: {
      std::string error;
      if (!render::parse_camera(w[1].text, render::Camera{}, error)) return bad(w[1], "camera: " + error);
      st.text = w[1].text;
      return true;
    }
    case StepKind::Orbit: {
      auto dx = finite(w[1].text), dy = finite(w[2].text);
      if (!dx) return bad(w[1], "orbit: '" + w[1].text + "' is not a finite number");
      if (!dy) return bad(w[2], "orbit: '" + w[2].text + "' is not a finite number");
      st.a = *dx;
      st.b = *dy;
      return true;
    }
    case StepKind::Param: {
      auto v = finite(w[2].text);
      if (!v) return bad(w[2], "param " + w[1].text + ": '" + w[2].text + "' is not a finite number");
      st.text = w[1].text;
      st.a = *v;
      return true;
    }
    case StepKind::Time: {
      auto v = finite(w[1].text);
      if (!v) return bad(w[1], "t: '" + w[1].text + "' is not a finite number");
      st.a = *v;
      return true;
    }
    case StepKind::Eps: {
      auto v = driver::parse_eps(w[1].text);
      if (!v) return bad(w[1], "eps '" + w[1].text + "': expected a positive number or 2^N");
      st.a = *v;
      return true;
    }
    case StepKind::Toggle: {
      const std::string& n = w[1].text;
      if (n == "shadows") st.toggle = Toggle::Shadows;
      else if (n == "reflections") st.toggle = Toggle::Reflections;
      else if (n == "transparency") st.toggle = Toggle::Transparency;
      else if (n == "gradient") st.toggle = Toggle::Gradient;
      else if (n == "open-bounds") st.toggle = Toggle::OpenBounds;
      else return bad(w[1], "toggle '" + n + "': expected shadows, reflections, transparency, gradient or open-bounds");
      return true;
    }
    case StepKind::Screenshot:
      if (!ends_with(w[1].text, ".png") && !ends_with(w[1].text, ".exr"))
        return bad(w[1], "screenshot '" + w[1].text + "': the path must end in .png or .exr");
      st.text = w[1].text;
      return true;
    case StepKind::ScreenshotWindow:
      if (!ends_with(w[1].text, ".png")) return bad(w[1], "screenshot-window '" + w[1].text + "': the path must end in .png");
      st.text = w[1].text;
      return true;
    case StepKind::WaitFrame:
    case StepKind::CopyCamera:
    case StepKind::WaitReload:
    case StepKind::Quit:
    case StepKind::WaitDraw:
    case StepKind::PrintFrame:
    case StepKind::Close: return true;
  }
  return false;
}

}  // namespace

std::unique_ptr<Script> read_script(const std::string& path) {
  auto s = std::make_unique<Script>();
  fe::ReadError error;
  auto text = fe::read_source_file(path, fe::ReadOptions{}, &error);
  const fe::FileId file = s->sources.add(path, text.value_or(""));
  if (!text) {
    s->diags.error(error.kind, fe::Span{file, 0, 0}, "cannot read the script '" + path + "': " + error.why);
    return s;
  }
  const std::string_view all = s->sources.file(file).text();
  for (std::size_t pos = 0; pos < all.size();) {
    std::size_t nl = all.find('\n', pos);
    if (nl == std::string_view::npos) nl = all.size();
    const std::vector<Word> w = words(all.substr(pos, nl - pos), static_cast<std::uint32_t>(pos), file);
    pos = nl + 1;
    if (w.empty()) continue;
    const Command* cmd = nullptr;
    for (const Command& c : kCommands)
      if (w[0].text == c.name) cmd = &c;
    if (!cmd) {
      s->diags.error(fe::DiagKind::ScriptSyntax, w[0].span,
                     "unknown command '" + w[0].text +
                         "' (commands: size, camera, orbit, param, t, eps, toggle, wait-frame, screenshot, "
                         "screenshot-window, copy-camera, wait-reload, quit, wait-draw, print-frame, close)");
      continue;
    }
    if (static_cast<int>(w.size()) - 1 != cmd->args) {
      const Word& at = static_cast<int>(w.size()) - 1 > cmd->args ? w[static_cast<std::size_t>(cmd->args) + 1] : w[0];
      s->diags.error(fe::DiagKind::ScriptSyntax, at.span,
                     std::string(cmd->name) + " takes " + std::to_string(cmd->args) + " argument" +
                         (cmd->args == 1 ? "" : "s") + ": " + cmd->usage);
      continue;
    }
    Step st;
    st.kind = cmd->kind;
    st.span = w[0].span;
    st.arg_span = w.size() > 1 ? w[1].span : w[0].span;
    if (parse_args(*s, st, w)) s->steps.push_back(st);
  }
  return s;
}

}  // namespace csg::viewer
