#pragma once
// Reads whitespace-separated numbers, one query per line, for `--points` and
// `--boxes` (`-` is standard input). Blank lines and lines starting with '#'
// are skipped. A malformed line is a located user error.
#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "compiler/driver/numbers.hpp"

namespace csg::cli {

class BatchReader {
 public:
  BatchReader(std::istream& in, std::string name, std::size_t numbers_per_line);
  // The next query's numbers; nullopt at the end or after an error (see error()).
  std::optional<std::vector<double>> next();
  const std::string& error() const { return error_; }

 private:
  std::istream& in_;
  std::string name_;
  std::size_t count_;
  std::size_t line_no_ = 0;
  std::string error_;
};

using driver::parse_number;

}  // namespace csg::cli
