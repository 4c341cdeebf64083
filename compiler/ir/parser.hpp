#pragma once
// Reads the text form (docs/ir.md). Errors are user errors with a position;
// the parser never throws on bad input and never crashes on garbage.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/ir/ir.hpp"

namespace csg::ir {

struct ParseError {
  int line = 0;  // 1-based
  int col = 0;   // 1-based, in bytes
  std::string message;
};
std::string format_parse_error(const ParseError& e);  // "3:14: message"

struct ParseOptions {
  bool verify = true;  // run the verifier; its problems become ParseErrors
};

struct ParseResult {
  std::optional<Module> module;  // set iff errors is empty
  std::vector<ParseError> errors;
};

ParseResult parse_module(std::string_view text, const ParseOptions& options = {});

}  // namespace csg::ir
