#include "tools/csgc/batch_input.hpp"

namespace csg::cli {

BatchReader::BatchReader(std::istream& in, std::string name, std::size_t numbers_per_line)
    : in_(in), name_(std::move(name)), count_(numbers_per_line) {}

std::optional<std::vector<double>> BatchReader::next() {
  std::string line;
  while (std::getline(in_, line)) {
    ++line_no_;
    std::vector<double> values;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == ',')) ++i;
      if (i >= line.size()) break;
      if (line[i] == '#' && values.empty()) break;
      std::size_t start = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' && line[i] != ',') ++i;
      std::string word = line.substr(start, i - start);
      auto v = parse_number(word);
      if (!v) {
        error_ = name_ + ":" + std::to_string(line_no_) + ":" + std::to_string(start + 1) +
                 ": error: '" + word + "' is not a number";
        return std::nullopt;
      }
      values.push_back(*v);
    }
    if (values.empty()) continue;
    if (values.size() != count_) {
      error_ = name_ + ":" + std::to_string(line_no_) + ":1: error: expected " + std::to_string(count_) +
               " numbers, found " + std::to_string(values.size());
      return std::nullopt;
    }
    return values;
  }
  if (in_.bad()) error_ = name_ + ": error: read failed";
  return std::nullopt;
}

}  // namespace csg::cli
