#pragma once
// Helpers for the GLSL backend tests: compile a .csg text or file, emit a
// scene, and validate shader text with glslangValidator.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <unistd.h>

#include "compiler/backend/glsl/glsl_backend.hpp"
#include "compiler/driver/driver.hpp"
#include "runtime/render/gl/glsl_render_logic.hpp"

namespace csg::backend::glsl::testing {

struct Validation {
  bool ok = false;
  std::string log;
};

// Writes `text` to a temp file with the stage's extension and runs
// `glslangValidator -S STAGE FILE`.
inline Validation validate(const std::string& text, const std::string& stage) {
  static std::atomic<int> counter{0};
  const std::string tool = CSG_GLSLANG_VALIDATOR;
  if (tool.empty() || tool.find("NOTFOUND") != std::string::npos || !std::filesystem::exists(tool))
    return {false, "glslangValidator not found (install glslang-tools)"};
  const auto path = std::filesystem::temp_directory_path() /
                    ("csg_glsl_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + "." + stage);
  {
    std::ofstream f(path);
    f << text;
  }
  const std::string cmd = "'" + tool + "' -S " + stage + " '" + path.string() + "' 2>&1";
  Validation v;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return {false, "popen failed"};
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), p)) v.log += buf.data();
  v.ok = ::pclose(p) == 0;
  std::filesystem::remove(path);
  return v;
}

inline std::unique_ptr<driver::Compilation> compile_source(const std::string& name, const std::string& text) {
  auto c = driver::compile_text(name, text, driver::CompileOptions{});
  return c;
}

inline GlslProgram emit_text(const std::string& csg, const GlslOptions& o = {}, const std::string& scene = "") {
  auto c = compile_source("test.csg", csg);
  EXPECT_TRUE(c->ok());
  if (!c->ok()) return {};
  const ir::Function* f = driver::select_scene(*c, scene);
  EXPECT_NE(f, nullptr);
  if (!f) return {};
  return emit_glsl(*c->module, *f, o);
}

// The complete fragment shader: the scene part and the GL renderer's logic.
inline std::string complete(const GlslProgram& p) { return render::gl::complete_fragment(p.fragment); }

inline bool contains(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

}  // namespace csg::backend::glsl::testing
