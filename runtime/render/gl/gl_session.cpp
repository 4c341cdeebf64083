#include "runtime/render/gl/gl_session.hpp"

namespace csg::render::gl {

GlContext& GlSession::context() {
  if (!context_) context_.emplace(api_);
  context_->make_current();
  return *context_;
}

const GlProgram& GlSession::program(const ShaderSources& src, bool* built) {
  GlContext& ctx = context();
  auto key = std::make_pair(src.vertex, src.fragment);
  auto it = programs_.find(key);
  const bool fresh = it == programs_.end();
  if (fresh) it = programs_.emplace(std::move(key), std::make_unique<GlProgram>(ctx, src)).first;
  if (built) *built = fresh;
  return *it->second;
}

}  // namespace csg::render::gl
