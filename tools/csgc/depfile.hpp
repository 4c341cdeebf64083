#pragma once
// `csgc compile --depfile FILE`: a Make-style depfile naming the files a
// compilation read (the main file and every imported one; the embedded stdlib
// is part of csgc and is left out), so a build system re-runs csgc when any
// of them changes (CMake's DEPFILE; docs/cli.md).
#include <string>

#include "compiler/driver/driver.hpp"

namespace csg::cli {

// Writes "TARGET: DEP..." (absolute paths, Make escaping); false and a
// message on standard error when the file cannot be written.
bool write_depfile(const std::string& path, const std::string& target, const driver::Compilation& c);

}  // namespace csg::cli
