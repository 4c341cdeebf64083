#include "runtime/render/gl/gl_shader.hpp"

#include <algorithm>
#include <set>
#include <sstream>
#include <vector>

namespace csg::render::gl {
namespace {

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> lines;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The line number after "0:" or "0(" at the start of a log line; 0 if none.
int log_line_number(const std::string& line) {
  if (line.size() < 3 || line[0] != '0' || (line[1] != ':' && line[1] != '(')) return 0;
  int n = 0;
  for (std::size_t i = 2; i < line.size() && line[i] >= '0' && line[i] <= '9' && n < 100000000; ++i)
    n = n * 10 + (line[i] - '0');
  return n;
}

std::string shader_log(const GlFunctions& gl, GLuint shader) {
  GLint len = 0;
  gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
  std::string log(static_cast<std::size_t>(std::max(len, 1)), '\0');
  GLsizei got = 0;
  gl.GetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), &got, log.data());
  log.resize(static_cast<std::size_t>(got));
  return log;
}

std::string program_log(const GlFunctions& gl, GLuint program) {
  GLint len = 0;
  gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, &len);
  std::string log(static_cast<std::size_t>(std::max(len, 1)), '\0');
  GLsizei got = 0;
  gl.GetProgramInfoLog(program, static_cast<GLsizei>(log.size()), &got, log.data());
  log.resize(static_cast<std::size_t>(got));
  return log;
}

GLuint compile(const GlContext& ctx, GLenum type, const char* stage, const std::string& source) {
  const GlFunctions& gl = ctx.gl();
  GLuint shader = gl.CreateShader(type);
  if (shader == 0) throw GlError(std::string("glCreateShader failed for the ") + stage + " shader");
  const char* text = source.c_str();
  const GLint len = static_cast<GLint>(source.size());
  gl.ShaderSource(shader, 1, &text, &len);
  gl.CompileShader(shader);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log = shader_log(gl, shader);
    gl.DeleteShader(shader);
    std::string message = std::string(stage) + " shader does not compile:\n" + log;
    std::string quoted = quote_log_lines(source, log);
    if (!quoted.empty()) message += "\nat:\n" + quoted;
    throw ShaderError(stage, log, message);
  }
  return shader;
}

}  // namespace

std::string quote_log_lines(const std::string& source, const std::string& log, int max_lines) {
  const std::vector<std::string> src = split_lines(source);
  std::set<int> seen;
  std::string out;
  for (const std::string& line : split_lines(log)) {
    const int n = log_line_number(line);
    if (n < 1 || n > static_cast<int>(src.size()) || !seen.insert(n).second) continue;
    if (static_cast<int>(seen.size()) > max_lines) break;
    out += "  " + std::to_string(n) + " | " + src[static_cast<std::size_t>(n - 1)] + "\n";
  }
  return out;
}

GlProgram::GlProgram(const GlContext& ctx, const ShaderSources& src) : ctx_(ctx) {
  const GlFunctions& gl = ctx.gl();
  GLuint vs = compile(ctx, GL_VERTEX_SHADER, "vertex", src.vertex);
  GLuint fs = 0;
  try {
    fs = compile(ctx, GL_FRAGMENT_SHADER, "fragment", src.fragment);
  } catch (...) {
    gl.DeleteShader(vs);
    throw;
  }
  id_ = gl.CreateProgram();
  gl.AttachShader(id_, vs);
  gl.AttachShader(id_, fs);
  gl.LinkProgram(id_);
  // The program keeps the shaders it needs; these names can go now.
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint ok = GL_FALSE;
  gl.GetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log = program_log(gl, id_);
    gl.DeleteProgram(id_);
    throw ShaderError("link", log, "program does not link:\n" + log);
  }
  ctx.check("linking the program");
}

GlProgram::~GlProgram() { ctx_.gl().DeleteProgram(id_); }

}  // namespace csg::render::gl
