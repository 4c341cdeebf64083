#pragma once
// Write-then-rename, so a failed write never leaves a partial file.
#include <functional>
#include <string>

namespace csg::image::detail {

// Calls write(temp_path) with a fresh name next to `path`; on success
// renames it to `path`, otherwise removes it. Returns the error, or "".
std::string write_atomically(const std::string& path, const std::function<std::string(const std::string&)>& write);

}  // namespace csg::image::detail
