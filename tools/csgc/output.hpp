#pragma once
// Standard output or a file (written to a temporary name and renamed on
// success, so a failed run never leaves a truncated output behind).
#include <fstream>
#include <iostream>
#include <string>

namespace csg::cli {

class OutputFile {
 public:
  explicit OutputFile(std::string path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  bool ok() const { return ok_; }
  std::ostream& stream() { return path_.empty() ? std::cout : file_; }
  // Flushes and moves the file into place; prints an error and returns false on failure.
  bool close();

 private:
  std::string path_, temp_;
  std::ofstream file_;
  bool ok_ = true;
  bool closed_ = false;
};

}  // namespace csg::cli
