#pragma once
// Top-level names as each module sees them: its own items first, then the
// items of the modules it imports directly (not transitively). Scenes are
// not values, so they live apart. Shared by sema and lowering.
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "compiler/frontend/loader.hpp"

namespace csg::sema {

struct TopLevelRef {
  std::size_t module = 0;
  std::size_t item = 0;  // index into Module::items
  bool operator==(const TopLevelRef&) const = default;
};

// The name an item defines (empty for imports).
const std::string& item_name(const fe::Item& item);
fe::Span item_name_span(const fe::Item& item);

class ProgramScopes {
 public:
  explicit ProgramScopes(const fe::Program& program);

  struct Lookup {
    std::optional<TopLevelRef> found;      // the definition, when there is exactly one
    std::vector<TopLevelRef> candidates;   // every definition seen (two or more: ambiguous)
  };
  Lookup find(std::size_t module, const std::string& name) const;

  // Every non-scene top-level name visible in a module (for suggestions).
  std::vector<std::string> visible_names(std::size_t module) const;

  const fe::Item& item(const TopLevelRef& ref) const { return program_.modules[ref.module].items[ref.item]; }
  const fe::Program& program() const { return program_; }

 private:
  const fe::Program& program_;
  // Per module: the first definition of each own non-scene name.
  std::vector<std::unordered_map<std::string, std::size_t>> own_;
};

}  // namespace csg::sema
