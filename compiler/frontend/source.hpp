#pragma once
// Source files and locations. A Span is a byte range in one file; line and
// column are computed on demand (1-based, columns count bytes).
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace csg::fe {

using FileId = std::uint32_t;

struct Span {
  FileId file = 0;
  std::uint32_t begin = 0;  // byte offset of the first character
  std::uint32_t end = 0;    // one past the last character (end >= begin)
};

struct LineCol {
  std::uint32_t line = 1;
  std::uint32_t col = 1;
};

class SourceFile {
 public:
  SourceFile(std::string name, std::string text);
  const std::string& name() const { return name_; }
  std::string_view text() const { return text_; }
  LineCol line_col(std::uint32_t offset) const;
  std::string_view line_text(std::uint32_t line) const;  // without the newline

 private:
  std::string name_;
  std::string text_;
  std::vector<std::uint32_t> line_starts_;
};

// Owns every file read during one compilation, including embedded stdlib modules.
class SourceManager {
 public:
  FileId add(std::string name, std::string text);
  const SourceFile& file(FileId id) const { return *files_.at(id); }
  std::size_t size() const { return files_.size(); }

 private:
  std::vector<std::unique_ptr<SourceFile>> files_;
};

}  // namespace csg::fe
