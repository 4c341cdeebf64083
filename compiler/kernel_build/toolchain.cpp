#include "compiler/kernel_build/toolchain.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>

extern char** environ;

namespace csg::kbuild {
namespace fs = std::filesystem;

namespace {
bool executable_file(const std::string& p) {
  struct stat st{};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
}
std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}
}  // namespace

std::string find_program(const std::string& name) {
  if (name.empty()) return "";
  if (name.find('/') != std::string::npos) {
    if (!executable_file(name)) return "";
    std::error_code ec;
    fs::path abs = fs::absolute(name, ec);
    return ec ? name : abs.string();
  }
  const std::string path = env("PATH");
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t end = path.find(':', start);
    if (end == std::string::npos) end = path.size();
    std::string dir = path.substr(start, end - start);
    if (dir.empty()) dir = ".";
    const std::string candidate = dir + "/" + name;
    if (executable_file(candidate)) return fs::absolute(candidate).string();
    start = end + 1;
  }
  return "";
}

namespace {
Toolchain probe_toolchain() {
  const std::string given = env("CXX");
  const std::string name = given.empty() ? "c++" : given;
  Toolchain t;
  t.cxx = find_program(name);
  if (t.cxx.empty()) {
    if (given.empty())
      throw BuildError("no C++ compiler found: CXX is not set and there is no 'c++' on PATH (set CXX to a compiler)");
    throw BuildError("no C++ compiler found: CXX='" + given + "' is not an executable file" +
                     (given.find('/') == std::string::npos ? " on PATH" : ""));
  }
  std::string version;
  const int rc = run_program({t.cxx, "--version"}, "", &version);
  if (rc != 0) throw BuildError("the C++ compiler " + t.cxx + " does not run ('" + t.cxx + " --version' failed)");
  t.identity = t.cxx + "\n" + version;
  return t;
}
}  // namespace

Toolchain find_toolchain() {
  // `c++ --version` forks a compiler: once per process for each $CXX and
  // PATH, so a bench or viewer frame's cache look-up does not run it again.
  static std::mutex mutex;
  static std::map<std::string, Toolchain> known;
  const std::string key = env("CXX") + '\n' + env("PATH");
  const std::lock_guard<std::mutex> lock(mutex);
  if (const auto it = known.find(key); it != known.end()) return it->second;
  Toolchain t = probe_toolchain();  // a BuildError is not remembered: the next call looks again
  known.emplace(key, t);
  return t;
}

std::string find_ar() {
  const std::string given = env("AR");
  const std::string name = given.empty() ? "ar" : given;
  std::string ar = find_program(name);
  if (ar.empty())
    throw BuildError(given.empty() ? "no archiver found: AR is not set and there is no 'ar' on PATH"
                                   : "no archiver found: AR='" + given + "' is not an executable file");
  return ar;
}

int run_program(const std::vector<std::string>& argv, const std::string& log_path, std::string* captured) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int out_fd = -1;
  int pipe_fd[2] = {-1, -1};
  if (!log_path.empty()) {
    out_fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (out_fd < 0) return -1;
  } else {
    if (::pipe2(pipe_fd, O_CLOEXEC) != 0) return -1;
    out_fd = pipe_fd[1];
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, out_fd, 1);
  posix_spawn_file_actions_adddup2(&fa, out_fd, 2);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(out_fd);
  if (pipe_fd[0] >= 0) {
    if (err == 0) {
      char buf[4096];
      ssize_t n;
      while ((n = ::read(pipe_fd[0], buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR))
        if (n > 0 && captured) captured->append(buf, static_cast<std::size_t>(n));
    }
    ::close(pipe_fd[0]);
  }
  if (err != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

std::string runtime_include_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "include";
    if (fs::is_regular_file(installed / "csg" / "kernel.h", ec)) return installed.string();
  }
  return CSG_SOURCE_RUNTIME_INCLUDE;
}

}  // namespace csg::kbuild
