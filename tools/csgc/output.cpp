#include "tools/csgc/output.hpp"

#include <cstdio>

namespace csg::cli {

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  if (path_.empty()) return;
  temp_ = path_ + ".tmp";
  file_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!file_) {
    std::cerr << "csgc: error: cannot write '" << path_ << "'\n";
    ok_ = false;
  }
}

OutputFile::~OutputFile() {
  if (!path_.empty() && !closed_) {
    file_.close();
    std::remove(temp_.c_str());
  }
}

bool OutputFile::close() {
  closed_ = true;
  if (path_.empty()) {
    std::cout.flush();
    return static_cast<bool>(std::cout);
  }
  file_.close();
  if (!file_ || std::rename(temp_.c_str(), path_.c_str()) != 0) {
    std::cerr << "csgc: error: cannot write '" << path_ << "'\n";
    std::remove(temp_.c_str());
    return false;
  }
  return true;
}

}  // namespace csg::cli
