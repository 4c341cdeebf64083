#include "tools/viewer/file_watcher.hpp"

#include <sys/inotify.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>

namespace csg::viewer {
namespace {

namespace fs = std::filesystem;

std::string absolute_path(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  return (ec ? p : a).lexically_normal().string();
}

}  // namespace

FileWatcher::FileWatcher(std::chrono::milliseconds debounce)
    : fd_(inotify_init1(IN_NONBLOCK | IN_CLOEXEC)), debounce_(debounce) {}

FileWatcher::~FileWatcher() {
  if (fd_ >= 0) close(fd_);
}

void FileWatcher::watch(const std::vector<std::string>& files) {
  if (fd_ < 0) return;
  std::set<std::string> wanted_files, wanted_dirs;
  for (const std::string& f : files) {
    std::error_code ec;
    for (const fs::path& p : {fs::path(f), fs::weakly_canonical(fs::path(f), ec)}) {
      if (p.empty()) continue;
      const std::string a = absolute_path(p);
      wanted_files.insert(a);
      wanted_dirs.insert(fs::path(a).parent_path().string());
    }
  }
  for (auto it = dirs_.begin(); it != dirs_.end();) {
    if (wanted_dirs.count(it->second)) {
      wanted_dirs.erase(it->second);
      ++it;
    } else {
      inotify_rm_watch(fd_, it->first);
      it = dirs_.erase(it);
    }
  }
  for (const std::string& d : wanted_dirs) {
    const int wd = inotify_add_watch(fd_, d.c_str(), IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_DELETE);
    if (wd >= 0) dirs_[wd] = d;
  }
  files_ = std::move(wanted_files);
}

bool FileWatcher::changed() {
  if (fd_ < 0) return false;
  alignas(inotify_event) char buf[8192];
  for (;;) {
    const ssize_t n = read(fd_, buf, sizeof buf);
    if (n <= 0) break;  // EAGAIN: drained
    for (ssize_t off = 0; off < n;) {
      const auto* e = reinterpret_cast<const inotify_event*>(buf + off);
      off += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
      auto dir = dirs_.find(e->wd);
      if (dir == dirs_.end() || e->len == 0) continue;
      if (files_.count((fs::path(dir->second) / e->name).string())) {
        pending_ = true;
        last_event_ = std::chrono::steady_clock::now();
      }
    }
  }
  if (!pending_ || std::chrono::steady_clock::now() - last_event_ < debounce_) return false;
  pending_ = false;
  return true;
}

}  // namespace csg::viewer
