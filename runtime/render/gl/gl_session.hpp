#pragma once
// One GL context and the programs linked in it, kept across the frames of a
// run (csgc bench renders one scene many times): each distinct program text
// is compiled and linked once. The context is made on first use, so a run
// that never draws makes none.
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "runtime/render/gl/gl_context.hpp"
#include "runtime/render/gl/gl_shader.hpp"

namespace csg::render::gl {

class GlSession {
 public:
  explicit GlSession(GlApi api = GlApi::Auto) : api_(api) {}
  // Over the window context current on this thread (GlContext's adopting constructor).
  GlSession(GlProcLoader loader, const std::string& route) : api_(GlApi::Window) { context_.emplace(loader, route); }
  GlSession(const GlSession&) = delete;
  GlSession& operator=(const GlSession&) = delete;

  GlApi api() const { return api_; }
  // Throws GlError when no context can be had (and again on the next call).
  GlContext& context();
  // The program linked from `src`, built on the first request for that text;
  // `built` says whether this call built it. Throws ShaderError, GlError.
  const GlProgram& program(const ShaderSources& src, bool* built = nullptr);
  std::size_t programs_built() const { return programs_.size(); }

 private:
  GlApi api_;
  // Declared before the programs: they are deleted first, while it is alive.
  std::optional<GlContext> context_;
  std::map<std::pair<std::string, std::string>, std::unique_ptr<GlProgram>> programs_;
};

}  // namespace csg::render::gl
