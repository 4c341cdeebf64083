#include "compiler/frontend/diag.hpp"

#include <ostream>

namespace csg::fe {

const char* diag_kind_name(DiagKind kind) {
  switch (kind) {
#define DIAG(id, name) \
  case DiagKind::id:   \
    return name;
#include "compiler/frontend/Diagnostics.def"
#undef DIAG
  }
  return "unknown";
}

DiagEngine::DiagEngine(const SourceManager& sources, std::size_t max_errors)
    : sources_(sources), max_errors_(max_errors) {}

Diagnostic& DiagEngine::error(DiagKind kind, Span span, std::string message) {
  if (limit_reached_) {
    dropped_ = Diagnostic{kind, span, std::move(message), {}};
    return dropped_;
  }
  if (diags_.size() >= max_errors_) {
    limit_reached_ = true;
    diags_.push_back(Diagnostic{DiagKind::TooManyErrors, span,
                                "too many errors (" + std::to_string(max_errors_) + "), stopping", {}});
    dropped_ = Diagnostic{kind, span, std::move(message), {}};
    return dropped_;
  }
  diags_.push_back(Diagnostic{kind, span, std::move(message), {}});
  return diags_.back();
}

void DiagEngine::warning(DiagKind kind, Span span, std::string message) {
  warnings_.push_back(Diagnostic{kind, span, std::move(message), {}, true});
}

namespace {

// The source line, then a caret line: tabs copied so the caret aligns, '^' at
// the span start and '~' under the rest of the span on that line.
void print_snippet(std::ostream& out, const SourceFile& file, Span span) {
  if (file.text().empty()) return;
  LineCol lc = file.line_col(span.begin);
  std::string_view line = file.line_text(lc.line);
  out << line << '\n';
  std::size_t start = lc.col - 1;
  std::string caret;
  for (std::size_t i = 0; i < start && i < line.size(); ++i) caret += line[i] == '\t' ? '\t' : ' ';
  for (std::size_t i = line.size(); i < start; ++i) caret += ' ';
  caret += '^';
  std::size_t len = span.end > span.begin ? span.end - span.begin : 1;
  for (std::size_t i = start + 1; i < start + len && i < line.size(); ++i) caret += line[i] == '\t' ? '\t' : '~';
  out << caret << '\n';
}

void print_header(std::ostream& out, const SourceManager& sources, Span span, const char* what,
                  const std::string& message) {
  if (span.file < sources.size()) {
    const SourceFile& f = sources.file(span.file);
    LineCol lc = f.line_col(span.begin);
    out << f.name() << ':' << lc.line << ':' << lc.col << ": ";
  }
  out << what << ": " << message;
}

}  // namespace

void DiagEngine::print(std::ostream& out, const Diagnostic& d) const {
  print_header(out, sources_, d.span, d.warning ? "warning" : "error", d.message);
  out << " [" << diag_kind_name(d.kind) << "]\n";
  if (d.span.file < sources_.size()) print_snippet(out, sources_.file(d.span.file), d.span);
  for (const Note& n : d.notes) {
    print_header(out, sources_, n.span, "note", n.message);
    out << '\n';
    if (n.span.file < sources_.size()) print_snippet(out, sources_.file(n.span.file), n.span);
  }
}

void DiagEngine::print(std::ostream& out) const {
  for (const Diagnostic& d : diags_) print(out, d);
}

void DiagEngine::print_warnings(std::ostream& out) const {
  for (const Diagnostic& d : warnings_) print(out, d);
}

}  // namespace csg::fe
