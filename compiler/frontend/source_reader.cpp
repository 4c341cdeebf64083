#include "compiler/frontend/source_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <deque>
#include <fcntl.h>
#include <fmt/format.h>
#include <limits>
#include <sys/stat.h>
#include <unistd.h>

namespace csg::fe {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxSymlinkHops = 40;  // as Linux's ELOOP limit
// Spans are 32-bit offsets (source.hpp).
constexpr std::uintmax_t kMaxAddressableBytes = std::numeric_limits<std::uint32_t>::max() - 1;

struct Resolved {
  fs::path path;
  bool loop = false;
};

// Follows symlinks component by component (their targets too) and applies
// `..` to the resolved prefix, as the kernel does. Past the first missing
// component the rest is applied lexically, so a dangling symlink resolves
// to where it points.
Resolved resolve(const fs::path& input) {
  std::error_code ec;
  fs::path abs = fs::absolute(input, ec);
  if (ec) abs = input;
  const fs::path rel = abs.relative_path();
  std::deque<fs::path> todo(rel.begin(), rel.end());
  fs::path out = abs.root_path();
  bool missing = false;
  int hops = 0;
  while (!todo.empty()) {
    fs::path part = std::move(todo.front());
    todo.pop_front();
    if (part.empty() || part == ".") continue;
    if (part == "..") {
      out = out.parent_path();
      continue;
    }
    fs::path next = out / part;
    if (!missing) {
      fs::file_status st = fs::symlink_status(next, ec);
      if (ec || !fs::exists(st)) {
        missing = true;
      } else if (fs::is_symlink(st)) {
        if (++hops > kMaxSymlinkHops) return {next, true};
        fs::path target = fs::read_symlink(next, ec);
        if (!ec) {
          if (target.is_absolute()) out = target.root_path();
          const fs::path target_rel = target.relative_path();
          todo.insert(todo.begin(), target_rel.begin(), target_rel.end());
          continue;
        }
        missing = true;
      }
    }
    out = std::move(next);
  }
  return {out, false};
}

bool inside(const fs::path& path, const fs::path& root) {
  auto [r, p] = std::mismatch(root.begin(), root.end(), path.begin(), path.end());
  return r == root.end();
}

std::string size_text(std::uintmax_t bytes) {
  if (bytes % (std::uintmax_t{1} << 20) == 0) return fmt::format("{} MiB", bytes >> 20);
  return fmt::format("{} bytes", bytes);
}

bool fail(ReadError* error, DiagKind kind, std::string why) {
  error->kind = kind;
  error->why = std::move(why);
  return false;
}

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

bool read_all(int fd, std::uintmax_t limit, std::string* text, ReadError* error) {
  char buf[1 << 16];
  while (true) {
    ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail(error, DiagKind::FileNotFound, "it cannot be read");
    if (n == 0) return true;
    // The size was checked before reading; this catches a file that grows meanwhile.
    if (text->size() + static_cast<std::size_t>(n) > limit)
      return fail(error, DiagKind::FileTooLarge, "it is larger than the limit of " + size_text(limit));
    text->append(buf, static_cast<std::size_t>(n));
  }
}

}  // namespace

fs::path resolve_symlinks(const fs::path& path) { return resolve(path).path; }

std::optional<fs::path> resolve_in_sandbox(const std::string& path, const std::string& sandbox_dir,
                                           ReadError* error) {
  Resolved root = resolve(sandbox_dir);
  std::error_code ec;
  if (root.loop || !fs::is_directory(root.path, ec)) {
    fail(error, DiagKind::OutsideSandbox, "the sandbox directory '" + sandbox_dir + "' is not a directory");
    return std::nullopt;
  }
  Resolved file = resolve(path);
  if (file.loop) {
    fail(error, DiagKind::FileNotFound, "too many levels of symbolic links");
    return std::nullopt;
  }
  if (!inside(file.path, root.path)) {
    fail(error, DiagKind::OutsideSandbox, "it resolves outside the sandbox directory");
    return std::nullopt;
  }
  return file.path;
}

std::optional<std::string> read_source_file(const std::string& path, const ReadOptions& options, ReadError* error) {
  fs::path target = path;
  int flags = O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK;  // O_NONBLOCK: opening a FIFO must not wait
  if (!options.sandbox_dir.empty()) {
    auto resolved = resolve_in_sandbox(path, options.sandbox_dir, error);
    if (!resolved) return std::nullopt;
    target = *resolved;
    flags |= O_NOFOLLOW;  // the path is resolved: a symlink here appeared since
  }
  Fd fd(::open(target.c_str(), flags));
  if (fd.get() < 0) {
    int e = errno;
    if (e == ENOENT || e == ENOTDIR) fail(error, DiagKind::FileNotFound, "no such file");
    else if (e == ELOOP) fail(error, DiagKind::FileNotFound, "too many levels of symbolic links");
    else if (e == EACCES || e == EPERM) fail(error, DiagKind::FileNotFound, "permission denied");
    else fail(error, DiagKind::FileNotFound, "it cannot be opened");
    return std::nullopt;
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) {
    fail(error, DiagKind::FileNotFound, "it cannot be read");
    return std::nullopt;
  }
  if (S_ISDIR(st.st_mode)) {
    fail(error, DiagKind::NotARegularFile, "it is a directory");
    return std::nullopt;
  }
  if (!S_ISREG(st.st_mode)) {
    fail(error, DiagKind::NotARegularFile, "it is not a regular file (a device, FIFO or socket)");
    return std::nullopt;
  }
  const std::uintmax_t limit = std::min(options.max_bytes, kMaxAddressableBytes);
  if (static_cast<std::uintmax_t>(st.st_size) > limit) {
    fail(error, DiagKind::FileTooLarge, "it is larger than the limit of " + size_text(limit));
    return std::nullopt;
  }
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  if (!read_all(fd.get(), limit, &text, error)) return std::nullopt;
  return text;
}

}  // namespace csg::fe
