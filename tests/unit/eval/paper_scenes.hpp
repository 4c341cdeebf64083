#pragma once
// The paper's scenes (examples/paper/*.csg), compiled once per test.
#include <algorithm>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "compiler/driver/driver.hpp"

namespace csg::eval::test {

inline std::vector<std::string> paper_scenes() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(CSG_SOURCE_DIR) + "/examples/paper"))
    if (e.is_regular_file() && e.path().extension() == ".csg") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

struct Compiled {
  std::unique_ptr<driver::Compilation> c;
  const ir::Function* fn = nullptr;
};
inline Compiled compile_paper(const std::string& stem) {
  Compiled r;
  r.c = driver::compile_file(std::string(CSG_SOURCE_DIR) + "/examples/paper/" + stem + ".csg", {});
  if (r.c->ok()) r.fn = driver::select_scene(*r.c, "");
  if (!r.c->ok() || !r.fn) {
    std::ostringstream os;
    r.c->diags.print(os);
    ADD_FAILURE() << stem << " does not compile:\n" << os.str();
    r.fn = nullptr;
  }
  return r;
}

}  // namespace csg::eval::test
