#pragma once
// Compiling the shipped examples in tests.
#include <memory>
#include <string>
#include <vector>

#include "compiler/driver/driver.hpp"

namespace csg::test {

std::string source_path(const std::string& relative);  // under the repository root
// Every .csg file under examples/ (relative paths, sorted).
std::vector<std::string> example_files();
// Compiles or fails the current test with the diagnostics.
std::unique_ptr<driver::Compilation> compile_or_fail(const std::string& relative);

}  // namespace csg::test
