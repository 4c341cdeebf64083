#include "tools/csgc/depfile.hpp"

#include <filesystem>

#include "tools/csgc/output.hpp"

namespace csg::cli {
namespace {

// Make's spelling of a path: spaces and '#' escaped with '\', '$' doubled.
std::string make_escaped(const std::string& path) {
  std::string out;
  for (char ch : path) {
    if (ch == ' ' || ch == '#') out += '\\';
    if (ch == '$') out += '$';
    out += ch;
  }
  return out;
}

std::string absolute(const std::string& path) {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::absolute(path, ec);
  return ec ? path : p.lexically_normal().string();
}

}  // namespace

bool write_depfile(const std::string& path, const std::string& target, const driver::Compilation& c) {
  OutputFile out(path);
  if (!out.ok()) return false;
  out.stream() << make_escaped(absolute(target)) << ':';
  for (std::size_t i = 0; i < c.sources.size(); ++i) {
    const std::string& name = c.sources.file(static_cast<fe::FileId>(i)).name();
    if (name.empty() || name.front() == '<') continue;  // <stdlib>/..., <expr>
    out.stream() << " \\\n  " << make_escaped(absolute(name));
  }
  out.stream() << '\n';
  return out.close();
}

}  // namespace csg::cli
