#include "tools/csgc/option_checks.hpp"

#include <cctype>
#include <cmath>

#include "compiler/driver/render_setup.hpp"
#include "runtime/render/core/camera.hpp"
#include "tools/csgc/batch_input.hpp"

namespace csg::cli {

CLI::Validator finite_number_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        auto v = parse_number(text);
        return v && std::isfinite(*v) ? "" : "'" + text + "' is not a finite number";
      },
      "NUMBER");
}

CLI::Validator size_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        int w = 0, h = 0;
        return driver::parse_size(text, w, h) ? "" : "'" + text + "': expected WxH, each 1..16384";
      },
      "WxH");
}

CLI::Validator eps_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        return driver::parse_eps(text) ? "" : "'" + text + "': expected a positive number or 2^N (|N| <= 60)";
      },
      "EPS");
}

CLI::Validator param_assignment_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        auto eq = text.find('=');
        if (eq == std::string::npos || eq == 0) return "'" + text + "': expected NAME=VALUE";
        for (std::size_t i = 0; i < eq; ++i) {
          auto c = static_cast<unsigned char>(text[i]);
          if (!std::isalnum(c) && c != '_') return "'" + text + "': NAME must be an identifier";
        }
        auto v = parse_number(text.substr(eq + 1));
        if (!v || !std::isfinite(*v)) return "'" + text + "': VALUE must be a finite number";
        return "";
      },
      "NAME=VALUE");
}

// The keys and their values are checked by parsing against two unrelated
// cameras: the real one frames the scene and is known only after compiling.
// A spec that fails on both is wrong by itself (bad syntax, eye = at, a zero
// or parallel up); one that fails only on the scene's framing exits 1 later.
CLI::Validator camera_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        render::Camera a;
        a.eye = {3, 2, 7};
        a.at = {1, -1, 2};
        a.up = {0, 1, 0};
        render::Camera b;
        b.eye = {-4, 5, -2};
        b.at = {-1, 3, 1};
        b.up = {1, 0, 0};
        std::string error_a, error_b;
        if (render::parse_camera(text, a, error_a) || render::parse_camera(text, b, error_b)) return "";
        // parse_camera's messages start with "--camera: "; CLI11 names the flag itself.
        const std::string prefix = "--camera: ";
        return error_a.rfind(prefix, 0) == 0 ? error_a.substr(prefix.size()) : error_a;
      },
      "CAMERA");
}

}  // namespace csg::cli
