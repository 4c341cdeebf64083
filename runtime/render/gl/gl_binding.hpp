#pragma once
// Internal: one way of getting a current GL context (OSMesa, EGL device,
// EGL surfaceless). GlContext owns one and loads GL through its loader.
#include <memory>
#include <string>

#include "runtime/render/gl/gl_context.hpp"

namespace csg::render::gl {

class GlBinding {
 public:
  virtual ~GlBinding() = default;
  virtual void make_current() = 0;  // throws GlError
  virtual GlProcLoader loader() const = 0;
  virtual GlApi api() const = 0;             // OSMesa or Egl
  virtual std::string route() const = 0;     // "OSMesa", "EGL surfaceless", "EGL device /dev/dri/..."
};

// Each throws GlError with the reason the route is unavailable; the context
// is current on return.
std::unique_ptr<GlBinding> make_osmesa_binding();
// A device that is not Mesa's software device; when `gpu_only` is false the
// software device is taken if nothing else is there.
std::unique_ptr<GlBinding> make_egl_device_binding(bool gpu_only);
std::unique_ptr<GlBinding> make_egl_surfaceless_binding();

}  // namespace csg::render::gl
