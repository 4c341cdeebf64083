#pragma once
// Reads source files from disk for the loader and the driver: regular files
// only (a FIFO or a device would hang or never end), at most max_bytes, and,
// with a sandbox, only files whose path with every symlink resolved lies
// inside the sandbox directory. Errors never quote a refused file's content.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "compiler/frontend/diag.hpp"

namespace csg::fe {

inline constexpr std::uintmax_t kDefaultMaxSourceBytes = std::uintmax_t{64} << 20;  // 64 MiB

struct ReadOptions {
  // Empty: any path. Else every file read must resolve inside this directory
  // (itself resolved first, so a symlinked directory works).
  std::string sandbox_dir;
  // Larger files are refused ([file-too-large]); capped below the 4 GiB spans can address.
  std::uintmax_t max_bytes = kDefaultMaxSourceBytes;
};

struct ReadError {
  DiagKind kind = DiagKind::FileNotFound;
  std::string why;  // "no such file", "it resolves outside the sandbox directory", ...
};

// The path with every symlink and `..` resolved, if it lies inside
// sandbox_dir; else nullopt and *error (outside-sandbox, or file-not-found
// for a missing file inside). Whether a path outside exists is not revealed.
std::optional<std::filesystem::path> resolve_in_sandbox(const std::string& path, const std::string& sandbox_dir,
                                                        ReadError* error);

// The whole file, or nullopt and *error.
std::optional<std::string> read_source_file(const std::string& path, const ReadOptions& options, ReadError* error);

// The path with its symlinks resolved as far as they exist (the loader's key for a file).
std::filesystem::path resolve_symlinks(const std::filesystem::path& path);

}  // namespace csg::fe
