#pragma once
// A compiler bug: never the answer to bad input. Tools print
// "internal error: ..." and exit 3; tests that expect a user error fail on it.
#include <stdexcept>
#include <string>

namespace csg {

class InternalError : public std::logic_error {
 public:
  explicit InternalError(const std::string& what) : std::logic_error(what) {}
};

[[noreturn]] inline void internal_error(const std::string& what) { throw InternalError(what); }

#define CSG_CHECK(cond, msg)                                                              \
  do {                                                                                    \
    if (!(cond)) ::csg::internal_error(std::string(__FILE__) + ":" + std::to_string(__LINE__) + \
                                       ": check failed: " #cond ": " + (msg));          \
  } while (0)

}  // namespace csg
