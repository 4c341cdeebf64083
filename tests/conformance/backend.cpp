#include "tests/conformance/backend.hpp"

#include <map>
#include <memory>
#include <sstream>

namespace csg::conformance {
namespace {

const std::vector<Backend>& backends() {
  static const std::vector<Backend> all = [] {
    std::vector<Backend> v;
    for (const driver::Renderer& r : driver::renderers())
      v.push_back({&r, r.name, r.single_precision, r.unit_roundoff, r.trig_abs, {}});
    return v;
  }();
  return all;
}

const Backend& named(const std::string& name) {
  for (const Backend& b : backends())
    if (name == b.name) return b;
  throw std::out_of_range("no renderer '" + name + "' in the registry");
}

}  // namespace

Rendered Backend::render(const driver::SceneJob& job) const {
  std::ostringstream err;
  auto frame = renderer->render(job, options, err);
  if (!frame) {
    ADD_FAILURE() << name << ": " << err.str();
    return {};
  }
  return {std::move(frame->image), frame->capped_rays};
}

const Backend& reference_backend() { return named("reference"); }
const Backend& glsl_backend() { return named("glsl"); }
const Backend& embree_backend() { return named("embree"); }
const Backend& oracle_backend() { return embree_backend(); }
const Backend& cpu_backend() { return named("cpu"); }

const std::vector<const Backend*>& all_backends() {
  static const std::vector<const Backend*> all = [] {
    std::vector<const Backend*> v;
    for (const Backend& b : backends()) v.push_back(&b);
    return v;
  }();
  return all;
}

namespace {
std::vector<const Backend*> pointers(const std::vector<Backend>& modes) {
  std::vector<const Backend*> v;
  for (const Backend& b : modes) v.push_back(&b);
  return v;
}
}  // namespace

const std::vector<const Backend*>& cpu_modes() {
  static const std::vector<Backend> modes = [] {
    const Backend& cpu = named("cpu");
    std::vector<Backend> v(5, cpu);
    v[0].name = "cpu_double";
    v[1].name = "cpu_interp_float";
    v[1].options.cpu_eval = driver::CpuEval::Interp;
    v[2].name = "cpu_vm_specialize_float";
    v[2].options.cpu_eval = driver::CpuEval::Vm;
    v[2].options.cpu_specialize = true;
    v[3].name = "cpu_no_cull_no_lookahead_float";  // both switches off; the other modes have them on
    v[3].options.cpu_region_cull = false;
    v[3].options.cpu_lookahead = false;
    v[4].name = "cpu_refine_float";
    v[4].options.cpu_refine = true;
    for (Backend& b : v) b.options.cpu_float = true;
    v[0].options.cpu_float = false;
    return v;
  }();
  static const std::vector<const Backend*> all = pointers(modes);
  return all;
}

const std::vector<const Backend*>& kernel_modes() {
  static const std::vector<Backend> modes = [] {
    std::vector<Backend> v(2, named("cpu"));
    v[0].name = "cpu_kernel";
    v[1].name = "cpu_kernel_float";
    v[0].options.cpu_float = false;  // the renderer's default is float boxes
    v[1].options.cpu_float = true;
    for (Backend& b : v) b.options.cpu_eval = driver::CpuEval::Kernel;
    return v;
  }();
  static const std::vector<const Backend*> all = pointers(modes);
  return all;
}

void require_available(const Backend& b) {
  std::string why;
  ASSERT_TRUE(b.renderer->available(b.options, &why)) << b.name << ": " << why;
}

const Rendered& cached_render(const Backend& b, const std::string& key, const driver::SceneJob& job) {
  static std::map<std::string, Rendered> cache;
  const std::string k = std::string(b.name) + "|" + key;
  auto it = cache.find(k);
  if (it == cache.end()) it = cache.emplace(k, b.render(job)).first;
  return it->second;
}

}  // namespace csg::conformance
