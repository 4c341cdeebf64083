// libFuzzer entry point for the whole compiler: the bytes are one source
// file that goes through parsing, sema, lowering, the passes, the GLSL
// backend and the C++ backend (cpp_text_checks.hpp: what the generated
// kernel's text must satisfy without a compiler). Bad input must end in diagnostics, never a crash, a hang or an
// InternalError (a compiler bug). The pipeline verifies the IR before and
// after every pass (verify_each); here the optimized module must also
// verify, and print -> parse -> print as the same IR text. The replay build
// also hands every fragment shader to glslangValidator
// (CSG_FUZZ_GLSLANG_VALIDATOR): a process per shader would slow libFuzzer
// from thousands of runs a second to tens, so the fuzzing build skips it and
// scripts/test.sh replays the new finds instead. Likewise the C++ replay
// (CSG_FUZZ_CXX) runs the system compiler on a bounded sample of the kernels
// (cpp_syntax_check.hpp).
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "compiler/backend/cpp/cpp_backend.hpp"
#include "compiler/backend/glsl/glsl_backend.hpp"
#include "compiler/driver/driver.hpp"
#include "compiler/driver/renderers.hpp"
#include "compiler/ir/parser.hpp"
#include "compiler/ir/printer.hpp"
#include "compiler/ir/verifier.hpp"
#include "cpp_text_checks.hpp"
#ifdef CSG_FUZZ_CXX
#include "cpp_syntax_check.hpp"
#endif

#ifdef CSG_FUZZ_GLSLANG_VALIDATOR
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace {

void check_glsl(const std::string& fragment) {
  const auto path =
      std::filesystem::temp_directory_path() / ("csg_fuzz_" + std::to_string(::getpid()) + ".frag");
  std::ofstream(path) << fragment;
  const std::string cmd = std::string("'") + CSG_FUZZ_GLSLANG_VALIDATOR + "' -S frag '" + path.string() + "' 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) throw std::runtime_error("cannot run glslangValidator");
  std::string log;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), p) != nullptr) log += buf.data();
  const int rc = ::pclose(p);
  std::filesystem::remove(path);
  if (rc != 0) throw std::runtime_error("glslangValidator rejects the fragment shader:\n" + log);
}

}  // namespace
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto c = csg::driver::compile_text("fuzz.csg", std::string(reinterpret_cast<const char*>(data), size), {});
  std::ostringstream out;
  c->diags.print(out);
  if (!c->ok() || !c->module) return 0;
  csg::ir::verify_or_throw(*c->module, "fuzz_compile, after the pipeline");
  const std::string ir_text = csg::ir::print_module(*c->module);
  const csg::ir::ParseResult reread = csg::ir::parse_module(ir_text);
  if (!reread.module) {
    throw std::runtime_error("the printed IR does not parse: " + csg::ir::format_parse_error(reread.errors.at(0)) +
                             "\n" + ir_text);
  }
  if (csg::ir::print_module(*reread.module) != ir_text) {
    throw std::runtime_error("the reparsed IR prints differently:\n" + ir_text);
  }
  for (const auto& scene : c->module->scenes) {
    csg::backend::glsl::GlslOptions options;
    options.shadows = options.reflections = options.transparency = true;
    const std::string fragment = csg::driver::glsl_program(*c->module, scene, options).fragment;
#ifdef CSG_FUZZ_GLSLANG_VALIDATOR
    check_glsl(fragment);
#endif
    out << fragment.size();
    const csg::backend::cpp::CppSources cpp = csg::backend::cpp::emit_cpp(*c->module, scene, {}, "kernel.hpp");
    csg_fuzz::check_cpp_text(cpp, csg::backend::cpp::kernel_symbol(scene, {}), "kernel.hpp");
#ifdef CSG_FUZZ_CXX
    csg_fuzz::maybe_syntax_check(scene, cpp);
#endif
    out << cpp.source.size();
  }
  return 0;
}
