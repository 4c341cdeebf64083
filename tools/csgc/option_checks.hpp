#pragma once
// CLI11 validators for flag values that are wrong whatever the input file:
// they fail while the command line is parsed, a usage error (exit 2) with
// the flag's name, before any file is read. Values that are wrong only for
// a given file (an unknown --param name, a camera the scene's framing makes
// degenerate) are checked later and exit 1.
#include <CLI/CLI.hpp>

namespace csg::cli {

CLI::Validator finite_number_check();  // parse_number's syntax, finite
CLI::Validator size_check();           // WxH, each 1..16384
CLI::Validator eps_check();            // a positive number or 2^N
CLI::Validator param_assignment_check();  // NAME=VALUE, VALUE finite
CLI::Validator camera_check();         // render::parse_camera's keys and values

}  // namespace csg::cli
