#include "runtime/image/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <system_error>

namespace csg::image::detail {

std::string write_atomically(const std::string& path, const std::function<std::string(const std::string&)>& write) {
  static std::atomic<unsigned> counter{0};
  std::string temp = path + ".tmp" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
  std::string error;
  try {
    error = write(temp);
  } catch (const std::exception& e) {
    error = e.what();
  }
  std::error_code ec;
  if (error.empty()) {
    std::filesystem::rename(temp, path, ec);
    if (ec) error = "cannot rename " + temp + " to " + path + ": " + ec.message();
  }
  if (!error.empty()) std::filesystem::remove(temp, ec);
  return error;
}

}  // namespace csg::image::detail
