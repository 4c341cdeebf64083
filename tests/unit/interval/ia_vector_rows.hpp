// Reading the vendored IEEE 1788 vector files (tests/data/ia-vectors/*.tsv):
// one row per test, `op nin in1 in2 in3 out ...`, TAB separated. Shared by the
// interval library's test (test_vectors.cpp) and the generated kernels' test
// (tests/kernels/ia_vectors_test.cpp).
#pragma once

#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "csg/interval.hpp"

namespace ia_test {

struct Arg {
  bool is_int = false;
  long n = 0;
  double lo = 0, hi = 0;
  bool empty = false;
};

// A bound: a C99 hex float, or +-inf. False on anything else.
inline bool parse_num(const std::string& s, double& v) {
  if (s == "inf") return v = std::numeric_limits<double>::infinity(), true;
  if (s == "-inf") return v = -std::numeric_limits<double>::infinity(), true;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && end != s.c_str() && *end == '\0';
}

// `empty`, `i:N` or `lo,hi`; false on anything else (the ops we test take no
// other encoding, so a false is a malformed row).
inline bool parse_arg(const std::string& s, Arg& a) {
  if (s == "empty") {
    a.empty = true;
    return true;
  }
  if (s.rfind("i:", 0) == 0) {
    a.is_int = true;
    char* end = nullptr;
    a.n = std::strtol(s.c_str() + 2, &end, 10);
    return s.size() > 2 && *end == '\0';
  }
  const auto comma = s.find(',');
  if (comma == std::string::npos) return false;
  return parse_num(s.substr(0, comma), a.lo) && parse_num(s.substr(comma + 1), a.hi) && a.lo <= a.hi;
}

template <class T> csg::ia::Interval<T> to_interval(const Arg& a) {
  if (a.empty) return csg::ia::Interval<T>::empty();
  return {static_cast<T>(a.lo), static_cast<T>(a.hi)};  // exact: the files say so
}

// A line split at TABs.
inline std::vector<std::string> columns(const std::string& line) {
  std::vector<std::string> col;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, '\t');) col.push_back(c);
  return col;
}

// The inputs and the expected `out` of a row of columns; false when it does
// not parse (nin outside 1..3, a column in an encoding parse_arg rejects).
inline bool parse_row(const std::vector<std::string>& col, std::vector<Arg>& args, Arg& out) {
  const int nin = col.size() >= 6 ? std::atoi(col[1].c_str()) : 0;
  if (nin < 1 || nin > 3) return false;
  args.assign(static_cast<std::size_t>(nin), Arg{});
  bool ok = parse_arg(col[5], out);
  for (std::size_t i = 0; ok && i < args.size(); ++i) ok = parse_arg(col[2 + i], args[i]);
  return ok;
}

}  // namespace ia_test
