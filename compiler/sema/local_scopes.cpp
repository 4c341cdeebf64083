#include "compiler/sema/local_scopes.hpp"

#include <utility>

#include "compiler/support/internal_error.hpp"

namespace csg::sema {

void LocalScopes::pop() {
  CSG_CHECK(!scope_starts_.empty(), "sema: popping a scope that was never pushed");
  const std::size_t start = scope_starts_.back();
  scope_starts_.pop_back();
  while (locals_.size() > start) {
    auto it = by_name_.find(locals_.back().name);
    it->second.pop_back();
    if (it->second.empty()) by_name_.erase(it);
    locals_.pop_back();
  }
}

const Local* LocalScopes::declare(Local local) {
  CSG_CHECK(!scope_starts_.empty(), "sema: declaring a local outside any scope");
  std::vector<std::size_t>& decls = by_name_[local.name];
  if (!decls.empty() && decls.back() >= scope_starts_.back()) return &locals_[decls.back()];
  decls.push_back(locals_.size());
  locals_.push_back(std::move(local));
  return nullptr;
}

const Local* LocalScopes::find(const std::string& name) const {
  auto it = by_name_.find(name);
  return it == by_name_.end() ? nullptr : &locals_[it->second.back()];
}

std::vector<std::string> LocalScopes::names() const {
  std::vector<std::string> out;
  out.reserve(locals_.size());
  for (const Local& l : locals_) out.push_back(l.name);
  return out;
}

void LocalScopes::swap(LocalScopes& other) noexcept {
  locals_.swap(other.locals_);
  scope_starts_.swap(other.scope_starts_);
  by_name_.swap(other.by_name_);
}

}  // namespace csg::sema
