#include "runtime/render/gl/gl_binding.hpp"
#include "runtime/render/gl/osmesa_library.hpp"

#include <vector>

namespace csg::render::gl {
namespace {

constexpr int kPbufferSize = 4;

GlProc osmesa_proc(const char* name) { return osmesa_library().GetProcAddress(name); }

class OsmesaBinding final : public GlBinding {
 public:
  OsmesaBinding() : lib_(osmesa_library()) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
    ctx_ = lib_.CreateContextAttribs(attribs, nullptr);
    if (ctx_ == nullptr) throw GlError("OSMesa could not create a GL 4.5 core context");
    pbuffer_.assign(kPbufferSize * kPbufferSize * 4, 0);
    if (!bind()) {
      lib_.DestroyContext(ctx_);
      throw GlError("OSMesaMakeCurrent failed");
    }
  }
  ~OsmesaBinding() override { lib_.DestroyContext(ctx_); }
  OsmesaBinding(const OsmesaBinding&) = delete;
  OsmesaBinding& operator=(const OsmesaBinding&) = delete;

  void make_current() override {
    if (!bind()) throw GlError("OSMesaMakeCurrent failed");
  }
  GlProcLoader loader() const override { return osmesa_proc; }
  GlApi api() const override { return GlApi::OSMesa; }
  std::string route() const override { return "OSMesa"; }

 private:
  bool bind() { return lib_.MakeCurrent(ctx_, pbuffer_.data(), GL_UNSIGNED_BYTE, kPbufferSize, kPbufferSize); }

  const OsmesaLibrary& lib_;
  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> pbuffer_;  // OSMesaMakeCurrent needs a buffer
};

}  // namespace

std::unique_ptr<GlBinding> make_osmesa_binding() { return std::make_unique<OsmesaBinding>(); }

}  // namespace csg::render::gl
