// libFuzzer entry point for the whole compiler: the bytes are one source
// file that goes through parsing, sema, lowering, the passes and the GLSL
// backend. Bad input must end in diagnostics, never a crash, a hang or an
// InternalError (a compiler bug).
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "compiler/backend/glsl/glsl_backend.hpp"
#include "compiler/driver/driver.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto c = csg::driver::compile_text("fuzz.csg", std::string(reinterpret_cast<const char*>(data), size), {});
  std::ostringstream out;
  c->diags.print(out);
  if (!c->ok() || !c->module) return 0;
  for (const auto& scene : c->module->scenes) {
    csg::backend::glsl::GlslOptions options;
    options.shadows = options.reflections = options.transparency = true;
    out << csg::backend::glsl::emit_glsl(*c->module, scene, options).fragment.size();
  }
  return 0;
}
