#include "compiler/sema/scope.hpp"

#include <algorithm>

namespace csg::sema {
namespace {

const std::string kNoName;

struct NameOf {
  const std::string& operator()(const fe::ImportItem&) const { return kNoName; }
  const std::string& operator()(const fe::ParamItem& i) const { return i.name; }
  const std::string& operator()(const fe::LetDecl& i) const { return i.name; }
  const std::string& operator()(const fe::FnItem& i) const { return i.name; }
  const std::string& operator()(const fe::SceneItem& i) const { return i.name; }
};
struct NameSpanOf {
  fe::Span operator()(const fe::ImportItem& i) const { return i.span; }
  fe::Span operator()(const fe::ParamItem& i) const { return i.name_span; }
  fe::Span operator()(const fe::LetDecl& i) const { return i.name_span; }
  fe::Span operator()(const fe::FnItem& i) const { return i.name_span; }
  fe::Span operator()(const fe::SceneItem& i) const { return i.name_span; }
};

}  // namespace

const std::string& item_name(const fe::Item& item) { return std::visit(NameOf{}, item); }
fe::Span item_name_span(const fe::Item& item) { return std::visit(NameSpanOf{}, item); }

ProgramScopes::ProgramScopes(const fe::Program& program) : program_(program), own_(program.modules.size()) {
  for (std::size_t m = 0; m < program.modules.size(); ++m) {
    const auto& items = program.modules[m].items;
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (std::holds_alternative<fe::ImportItem>(items[i]) || std::holds_alternative<fe::SceneItem>(items[i]))
        continue;
      own_[m].emplace(item_name(items[i]), i);  // keeps the first; sema reports the others
    }
  }
}

ProgramScopes::Lookup ProgramScopes::find(std::size_t module, const std::string& name) const {
  Lookup out;
  if (module >= own_.size()) return out;
  if (auto it = own_[module].find(name); it != own_[module].end()) {
    out.found = TopLevelRef{module, it->second};
    out.candidates.push_back(*out.found);
    return out;
  }
  if (module < program_.imports.size()) {
    for (std::size_t imported : program_.imports[module]) {
      if (imported >= own_.size()) continue;
      auto it = own_[imported].find(name);
      if (it == own_[imported].end()) continue;
      TopLevelRef ref{imported, it->second};
      if (std::find(out.candidates.begin(), out.candidates.end(), ref) == out.candidates.end())
        out.candidates.push_back(ref);
    }
  }
  if (out.candidates.size() == 1) out.found = out.candidates.front();
  return out;
}

std::vector<std::string> ProgramScopes::visible_names(std::size_t module) const {
  std::vector<std::string> names;
  if (module >= own_.size()) return names;
  for (const auto& [name, index] : own_[module]) names.push_back(name);
  if (module < program_.imports.size())
    for (std::size_t imported : program_.imports[module])
      if (imported < own_.size())
        for (const auto& [name, index] : own_[imported]) names.push_back(name);
  std::sort(names.begin(), names.end());  // deterministic suggestions
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

}  // namespace csg::sema
