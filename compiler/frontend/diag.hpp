#pragma once
// User diagnostics (errors in the input) with stable kinds. Internal compiler
// bugs are NOT diagnostics: they throw InternalError (see internal_error.hpp).
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "compiler/frontend/source.hpp"

namespace csg::fe {

enum class DiagKind : std::uint16_t {
#define DIAG(id, name) id,
#include "compiler/frontend/Diagnostics.def"
#undef DIAG
};

const char* diag_kind_name(DiagKind kind);  // the stable "[name]"

struct Note {
  Span span;
  std::string message;
};

struct Diagnostic {
  DiagKind kind;
  Span span;
  std::string message;
  std::vector<Note> notes;
  bool warning = false;  // printed as "warning:"; never makes has_errors()
};

class DiagEngine {
 public:
  explicit DiagEngine(const SourceManager& sources, std::size_t max_errors = 50);

  // Records an error. After max_errors, one TooManyErrors is recorded and the
  // rest are dropped (callers may keep going; the parser stops early).
  Diagnostic& error(DiagKind kind, Span span, std::string message);

  // Records a warning: kept apart from the errors (warnings(), print_warnings).
  void warning(DiagKind kind, Span span, std::string message);
  const std::vector<Diagnostic>& warnings() const { return warnings_; }
  void print_warnings(std::ostream& out) const;

  bool has_errors() const { return !diags_.empty(); }
  std::size_t error_count() const { return diags_.size(); }
  bool limit_reached() const { return limit_reached_; }
  const std::vector<Diagnostic>& diagnostics() const { return diags_; }

  // file:line:col: error: message [kind], then the source line and a caret
  // under the span (~ for the rest of it, clipped to the line), then notes.
  void print(std::ostream& out) const;
  void print(std::ostream& out, const Diagnostic& d) const;

 private:
  const SourceManager& sources_;
  std::size_t max_errors_;
  bool limit_reached_ = false;
  std::vector<Diagnostic> diags_;
  std::vector<Diagnostic> warnings_;
  Diagnostic dropped_{};  // returned for errors past the limit, so callers can still add notes
};

}  // namespace csg::fe
