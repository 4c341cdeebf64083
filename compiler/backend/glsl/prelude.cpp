#include "compiler/backend/glsl/prelude.hpp"

#include <cctype>
#include <cstddef>
#include <map>
#include <sstream>

#include "compiler/support/internal_error.hpp"
#include "csg_glsl_prelude_files_embedded.hpp"  // generated: csg_glsl_prelude::kFiles

namespace csg::backend::glsl {
namespace {

constexpr const char* kHeader = "//@ fn ";

std::vector<PreludeSection> parse_all() {
  std::vector<PreludeSection> out;
  for (std::size_t f = 0; f < csg_glsl_prelude::kFileCount; ++f) {
    const auto& file = csg_glsl_prelude::kFiles[f];
    std::istringstream in{std::string(file.text())};
    std::string line;
    PreludeSection* cur = nullptr;  // text before the first header is the file's comment
    while (std::getline(in, line)) {
      if (line.rfind(kHeader, 0) == 0) {
        std::istringstream words(line.substr(std::string(kHeader).size()));
        PreludeSection s;
        s.file = file.name;
        std::string w;
        if (!(words >> s.name)) internal_error("glsl prelude " + s.file + ": header without a name");
        if (words >> w) {
          if (w != "requires") internal_error("glsl prelude " + s.file + ": expected 'requires' after " + s.name);
          while (words >> w) s.requires_.push_back(w);
        }
        out.push_back(std::move(s));
        cur = &out.back();
      } else if (cur) {
        cur->text += line;
        cur->text += '\n';
      }
    }
  }
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!index.emplace(out[i].name, i).second) internal_error("glsl prelude: duplicate section " + out[i].name);
  for (const auto& s : out)
    for (const auto& r : s.requires_)
      if (!index.count(r)) internal_error("glsl prelude: " + s.name + " requires unknown " + r);
  // Trim trailing blank lines so sections join with exactly one.
  for (auto& s : out)
    while (s.text.size() >= 2 && s.text[s.text.size() - 1] == '\n' && s.text[s.text.size() - 2] == '\n')
      s.text.pop_back();
  return out;
}

void visit(const PreludeSection& s, std::set<std::string>& emitted, std::set<std::string>& open,
           std::vector<const PreludeSection*>& out) {
  if (emitted.count(s.name)) return;
  if (!open.insert(s.name).second) internal_error("glsl prelude: requirement cycle at " + s.name);
  for (const auto& r : s.requires_) visit(*find_section(r), emitted, open, out);
  open.erase(s.name);
  emitted.insert(s.name);
  out.push_back(&s);
}

}  // namespace

const std::vector<PreludeSection>& prelude_sections() {
  static const std::vector<PreludeSection> all = parse_all();
  return all;
}

const PreludeSection* find_section(const std::string& name) {
  for (const auto& s : prelude_sections())
    if (s.name == name) return &s;
  return nullptr;
}

void collect_sections(const std::vector<std::string>& roots, std::set<std::string>& emitted,
                      std::vector<const PreludeSection*>& out) {
  std::set<std::string> open;
  for (const auto& r : roots) {
    const PreludeSection* s = find_section(r);
    if (!s) internal_error("glsl backend: no prelude section " + r);
    visit(*s, emitted, open, out);
  }
}

std::set<std::string> called_names(const std::string& code) {
  std::set<std::string> out;
  auto ident = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (std::size_t i = 0; i < code.size();) {
    if (code.compare(i, 2, "//") == 0) {  // comments call nothing
      i = code.find('\n', i);
      if (i == std::string::npos) break;
      continue;
    }
    if (!ident(code[i]) || (i > 0 && ident(code[i - 1]))) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < code.size() && ident(code[j])) ++j;
    std::size_t k = j;
    while (k < code.size() && code[k] == ' ') ++k;
    if (k < code.size() && code[k] == '(' && !std::isdigit(static_cast<unsigned char>(code[i])))
      out.insert(code.substr(i, j - i));
    i = j;
  }
  return out;
}

}  // namespace csg::backend::glsl
