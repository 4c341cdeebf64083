#pragma once
// Watches a set of files for saves (inotify on their directories, so an
// editor that writes a new file and renames it over the old one is seen too)
// and reports a burst of changes once it has been quiet for `debounce`.
#include <chrono>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace csg::viewer {

class FileWatcher {
 public:
  explicit FileWatcher(std::chrono::milliseconds debounce = std::chrono::milliseconds(100));
  ~FileWatcher();
  FileWatcher(const FileWatcher&) = delete;
  FileWatcher& operator=(const FileWatcher&) = delete;

  bool ok() const { return fd_ >= 0; }  // false: inotify unavailable (no reloads)
  // Replaces the watched set (paths as given and with symlinks resolved).
  void watch(const std::vector<std::string>& files);
  // Drains the pending events; true once per burst, after the quiet time.
  bool changed();

 private:
  int fd_ = -1;
  std::chrono::milliseconds debounce_;
  std::map<int, std::string> dirs_;  // watch descriptor -> directory
  std::set<std::string> files_;      // absolute, normalized
  bool pending_ = false;
  std::chrono::steady_clock::time_point last_event_{};
};

}  // namespace csg::viewer
