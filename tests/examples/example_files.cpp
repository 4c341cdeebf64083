#include "tests/examples/example_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

namespace csg::test {

std::string source_path(const std::string& relative) { return std::string(CSG_SOURCE_DIR) + "/" + relative; }

std::vector<std::string> example_files() {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  fs::path root = source_path("examples");
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file() && e.path().extension() == ".csg")
      out.push_back(fs::relative(e.path(), source_path("")).string());
  std::sort(out.begin(), out.end());
  return out;
}

std::unique_ptr<driver::Compilation> compile_or_fail(const std::string& relative) {
  auto c = driver::compile_file(source_path(relative), {});
  if (!c->ok()) {
    std::ostringstream os;
    c->diags.print(os);
    ADD_FAILURE() << relative << " does not compile:\n" << os.str();
  }
  return c;
}

}  // namespace csg::test
