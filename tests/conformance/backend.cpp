#include "tests/conformance/backend.hpp"

#include <map>

#include "runtime/render/osmesa/glsl_renderer.hpp"
#include "runtime/render/reference/render_reference.hpp"

namespace csg::conformance {
namespace {

Rendered render_ref(const render::RenderJob& job) {
  render::RenderStats st;
  Rendered r;
  r.img = render::render_reference(job, &st);
  r.capped = st.capped_primary;
  return r;
}

Rendered render_gl(const render::RenderJob& job) {
  render::GlRenderStats st;
  Rendered r;
  r.img = render::render_glsl(job, &st);
  r.capped = st.capped_rays;  // o_steps < 0
  return r;
}

}  // namespace

const Backend& reference_backend() {
  static const Backend b{"reference", false, 0x1p-53, 0, render_ref};
  return b;
}

const Backend& glsl_backend() {
  static const Backend b{"glsl", true, 0x1p-24, 0x1p-11, render_gl};
  return b;
}

const std::vector<const Backend*>& all_backends() {
  static const std::vector<const Backend*> all{&reference_backend(), &glsl_backend()};
  return all;
}

void require_available(const Backend& b) {
  if (&b != &glsl_backend()) return;
  std::string why;
  ASSERT_TRUE(render::osmesa_available(&why)) << "OSMesa GL 4.5 core context unavailable: " << why;
}

const Rendered& cached_render(const Backend& b, const std::string& key, const render::RenderJob& job) {
  static std::map<std::string, Rendered> cache;
  const std::string k = std::string(b.name) + "|" + key;
  auto it = cache.find(k);
  if (it == cache.end()) it = cache.emplace(k, b.render(job)).first;
  return it->second;
}

}  // namespace csg::conformance
