#pragma once
// Turns one source file into tokens. Lexical errors are reported to diags and
// the bad bytes become one Error token, so the parser can keep going.
#include <memory>
#include <vector>

#include "compiler/frontend/diag.hpp"
#include "compiler/frontend/source.hpp"
#include "compiler/frontend/token.hpp"

namespace csg::fe {

// On demand, so lexical and syntax errors are reported in source order. The
// last token is Eof, placed just past the last non-whitespace byte; next()
// keeps returning it.
class Lexer {
 public:
  Lexer(const SourceManager& sources, FileId file, DiagEngine& diags);
  ~Lexer();
  Lexer(const Lexer&) = delete;
  Lexer& operator=(const Lexer&) = delete;
  Token next();

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// The whole file at once (ends with Eof).
std::vector<Token> lex(const SourceManager& sources, FileId file, DiagEngine& diags);

}  // namespace csg::fe
