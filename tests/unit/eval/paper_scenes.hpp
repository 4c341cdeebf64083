#pragma once
// The paper's scenes (examples/paper/*.csg) by stem, compiled once per test:
// the listing and compiling of tests/support.
#include <string>
#include <vector>

#include "tests/support/compile_example.hpp"

namespace csg::eval::test {

inline std::vector<std::string> paper_scenes() {
  std::vector<std::string> out;
  const std::string dir = "examples/paper/";
  for (const std::string& f : csg::test::paper_files()) out.push_back(f.substr(dir.size(), f.size() - dir.size() - 4));
  return out;
}

using Compiled = csg::test::CompiledScene;
inline Compiled compile_paper(const std::string& stem) {
  return csg::test::compile_scene("examples/paper/" + stem + ".csg", "");
}

}  // namespace csg::eval::test
