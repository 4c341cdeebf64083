// What fuzz_compile checks in a generated C++ kernel without a compiler
// (docs/kernel-abi.md): the exported symbol is a C identifier, declared by
// the header and defined by the source; the source hash is the FNV-1a of the
// source without its hash line; includes name only the header, standard
// headers (<name>, no path) or files of runtime/include (CSG_FUZZ_RUNTIME_INCLUDE);
// brackets balance outside literals and comments. Throws std::runtime_error.
#pragma once

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "compiler/backend/cpp/cpp_backend.hpp"

#ifndef CSG_FUZZ_RUNTIME_INCLUDE
#error "CSG_FUZZ_RUNTIME_INCLUDE must name runtime/include"
#endif

namespace csg_fuzz {

inline void cpp_fail(const std::string& what, const std::string& text) {
  throw std::runtime_error("generated C++: " + what + "\n" + text.substr(0, 4000));
}

inline bool c_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

inline void check_hash(const std::string& src) {
  const std::string marker = "constexpr std::uint64_t kSourceHash = ";
  const std::size_t at = src.find(marker);
  if (at == std::string::npos || src.find(marker, at + 1) != std::string::npos) cpp_fail("not one hash line", src);
  const std::size_t end = src.find('\n', at);
  if (end == std::string::npos) cpp_fail("the hash line does not end", src);
  const std::string line = src.substr(at, end - at);
  const std::string rest = src.substr(0, at) + src.substr(end + 1);
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : rest) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  char want[64];
  std::snprintf(want, sizeof want, "0x%016llxULL;", static_cast<unsigned long long>(h));
  if (line != marker + want) cpp_fail("hash line " + line + ", want " + marker + want, src);
}

inline void check_includes(const std::string& src, const std::string& header_name) {
  std::istringstream in(src);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("#include", 0) != 0) continue;
    const std::string arg = line.size() > 9 ? line.substr(9) : "";
    if (arg.size() > 2 && arg.front() == '<' && arg.back() == '>') {
      const std::string name = arg.substr(1, arg.size() - 2);
      if (name.find('/') != std::string::npos || name.find('.') != std::string::npos)
        cpp_fail("not a standard C++ header: " + line, src);
    } else if (arg.size() > 2 && arg.front() == '"' && arg.back() == '"') {
      const std::string name = arg.substr(1, arg.size() - 2);
      if (name != header_name && !std::filesystem::is_regular_file(std::filesystem::path(CSG_FUZZ_RUNTIME_INCLUDE) / name))
        cpp_fail("includes a file that is neither its header nor in runtime/include: " + line, src);
    } else {
      cpp_fail("malformed include: " + line, src);
    }
  }
}

// (), [] and {} balance and nest outside string and character literals and comments.
inline void check_brackets(const std::string& text) {
  std::vector<char> open;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      i = text.find('\n', i);
      if (i == std::string::npos) break;
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      i = text.find("*/", i + 2);
      if (i == std::string::npos) cpp_fail("an unterminated comment", text);
      ++i;
    } else if (c == '"' || c == '\'') {
      for (++i; i < text.size() && text[i] != c; ++i)
        if (text[i] == '\\') ++i;
      if (i >= text.size()) cpp_fail("an unterminated literal", text);
    } else if (c == '(' || c == '[' || c == '{') {
      open.push_back(c);
    } else if (c == ')' || c == ']' || c == '}') {
      const char want = c == ')' ? '(' : c == ']' ? '[' : '{';
      if (open.empty() || open.back() != want) cpp_fail(std::string("unbalanced '") + c + "'", text);
      open.pop_back();
    }
  }
  if (!open.empty()) cpp_fail(std::string("unclosed '") + open.back() + "'", text);
}

inline void check_cpp_text(const csg::backend::cpp::CppSources& cpp, const std::string& symbol,
                           const std::string& header_name) {
  const std::string prefix = "csg_kernel_";
  if (symbol.rfind(prefix, 0) != 0 || !c_identifier(symbol.substr(prefix.size())))
    cpp_fail("the symbol is not csg_kernel_<identifier>: " + symbol, cpp.header);
  if (cpp.header.find("const csg_kernel* " + symbol + "(void);") == std::string::npos)
    cpp_fail("the header does not declare " + symbol, cpp.header);
  if (cpp.source.find("extern \"C\" const csg_kernel* " + symbol + "(void) {") == std::string::npos)
    cpp_fail("the source does not define " + symbol, cpp.source);
  check_hash(cpp.source);
  check_includes(cpp.source, header_name);
  check_includes(cpp.header, header_name);
  check_brackets(cpp.source);
  check_brackets(cpp.header);
}

}  // namespace csg_fuzz
