#pragma once
// Compiling the shipped examples (or test text) in gtest tests.
#include <memory>
#include <string>

#include "compiler/driver/driver.hpp"
#include "tests/support/example_files.hpp"

namespace csg::test {

struct CompiledScene {
  std::unique_ptr<driver::Compilation> comp;
  const ir::Function* fn = nullptr;  // null when it did not compile or has no such scene
  const ir::Module& module() const { return *comp->module; }
};

// ADD_FAILUREs with the diagnostics when it does not compile.
std::unique_ptr<driver::Compilation> compile_or_fail(const std::string& relative);
// The scene named (the file's default for ""); ADD_FAILUREs (fn stays null) otherwise.
CompiledScene compile_scene(const std::string& relative, const std::string& scene);
CompiledScene compile_text_scene(const std::string& text, const std::string& scene);

}  // namespace csg::test
