// glcorearb.h (via gl_binding.hpp) before osmesa.h, whose gl.h lacks the
// core-profile typedefs.
#include "runtime/render/gl/gl_binding.hpp"

#include <GL/osmesa.h>

#include <vector>

namespace csg::render::gl {
namespace {

constexpr int kPbufferSize = 4;

GlProc osmesa_proc(const char* name) { return OSMesaGetProcAddress(name); }

class OsmesaBinding final : public GlBinding {
 public:
  OsmesaBinding() {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (ctx_ == nullptr) throw GlError("OSMesa could not create a GL 4.5 core context");
    pbuffer_.assign(kPbufferSize * kPbufferSize * 4, 0);
    if (!bind()) {
      OSMesaDestroyContext(ctx_);
      throw GlError("OSMesaMakeCurrent failed");
    }
  }
  ~OsmesaBinding() override { OSMesaDestroyContext(ctx_); }
  OsmesaBinding(const OsmesaBinding&) = delete;
  OsmesaBinding& operator=(const OsmesaBinding&) = delete;

  void make_current() override {
    if (!bind()) throw GlError("OSMesaMakeCurrent failed");
  }
  GlProcLoader loader() const override { return osmesa_proc; }
  GlApi api() const override { return GlApi::OSMesa; }
  std::string route() const override { return "OSMesa"; }

 private:
  bool bind() { return OSMesaMakeCurrent(ctx_, pbuffer_.data(), GL_UNSIGNED_BYTE, kPbufferSize, kPbufferSize); }

  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> pbuffer_;  // OSMesaMakeCurrent needs a buffer
};

}  // namespace

std::unique_ptr<GlBinding> make_osmesa_binding() { return std::make_unique<OsmesaBinding>(); }

}  // namespace csg::render::gl
