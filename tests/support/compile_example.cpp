#include "tests/support/compile_example.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace csg::test {
namespace {

std::string diagnostics(const driver::Compilation& c) {
  std::ostringstream os;
  c.diags.print(os);
  return os.str();
}

CompiledScene finish(std::unique_ptr<driver::Compilation> c, const std::string& what, const std::string& scene) {
  CompiledScene s;
  s.comp = std::move(c);
  if (s.comp->ok()) s.fn = driver::select_scene(*s.comp, scene);
  if (!s.comp->ok() || !s.fn) {
    ADD_FAILURE() << what << " does not compile (or has no scene '" << scene << "'):\n" << diagnostics(*s.comp);
    s.fn = nullptr;
  }
  return s;
}

}  // namespace

std::unique_ptr<driver::Compilation> compile_or_fail(const std::string& relative) {
  auto c = driver::compile_file(source_path(relative), {});
  if (!c->ok()) ADD_FAILURE() << relative << " does not compile:\n" << diagnostics(*c);
  return c;
}

CompiledScene compile_scene(const std::string& relative, const std::string& scene) {
  return finish(driver::compile_file(source_path(relative), {}), relative, scene);
}

CompiledScene compile_text_scene(const std::string& text, const std::string& scene) {
  return finish(driver::compile_text("test.csg", text, {}), text, scene);
}

}  // namespace csg::test
