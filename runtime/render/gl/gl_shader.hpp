#pragma once
// Compiling and linking a vertex + fragment program with full info logs.
#include <string>
#include <utility>

#include "runtime/render/gl/gl_context.hpp"

namespace csg::render::gl {

struct ShaderSources {
  std::string vertex;
  std::string fragment;
};

// A compile or link failure. what() holds the stage, the driver's log and
// the source lines the log points at.
class ShaderError : public GlError {
 public:
  ShaderError(std::string stage, std::string log, const std::string& message)
      : GlError(message), stage_(std::move(stage)), log_(std::move(log)) {}
  const std::string& stage() const { return stage_; }  // "vertex", "fragment" or "link"
  const std::string& log() const { return log_; }

 private:
  std::string stage_, log_;
};

// A linked program, deleted with the object (the context must outlive it).
class GlProgram {
 public:
  GlProgram(const GlContext& ctx, const ShaderSources& src);  // throws ShaderError, GlError
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;
  GLuint id() const { return id_; }

 private:
  const GlContext& ctx_;
  GLuint id_ = 0;
};

// For each "0:LINE(COL)" (Mesa) or "0(LINE)" (NVIDIA) location in `log`, the
// source line, numbered; at most `max_lines` of them.
std::string quote_log_lines(const std::string& source, const std::string& log, int max_lines = 8);

}  // namespace csg::render::gl
