#pragma once
// The checker's block, parameter and loop scopes: a stack of scopes with a
// name index, so declaring and finding a name take O(1) however many names a
// scope holds (the HyperFun reader puts thousands of lets in one block; a
// scan of them per use was quadratic). Innermost declaration wins.
#include <cstddef>
#include <deque>
#include <string>
#include <unordered_map>
#include <vector>

#include "compiler/frontend/ast.hpp"
#include "compiler/sema/bindings.hpp"

namespace csg::sema {

struct Local {
  std::string name;
  fe::Span span;
  fe::Type type;
  NameBinding binding;
};

class LocalScopes {
 public:
  void push() { scope_starts_.push_back(locals_.size()); }
  // Drops the innermost scope and its names (which uncovers what they shadowed).
  void pop();
  // Declares in the innermost scope; on a redefinition there, declares
  // nothing and returns the earlier local of that name.
  const Local* declare(Local local);
  const Local* find(const std::string& name) const;
  // Every local in scope, outermost first (for did-you-mean).
  std::vector<std::string> names() const;
  void swap(LocalScopes& other) noexcept;

 private:
  std::deque<Local> locals_;               // in declaration order; stable addresses
  std::vector<std::size_t> scope_starts_;  // each scope's first index in locals_
  // Each name's declarations (indexes into locals_), innermost last.
  std::unordered_map<std::string, std::vector<std::size_t>> by_name_;
};

}  // namespace csg::sema
