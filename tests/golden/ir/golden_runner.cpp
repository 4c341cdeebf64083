// Golden tests of the IR text form: each input carries `# RUN: passes|print`
// and `# CHECK:` / `# CHECK-NOT:` lines (FileCheck-lite, substring match in
// order). `--update` rewrites the CHECK lines from the current output.
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "compiler/ir/parser.hpp"
#include "compiler/ir/printer.hpp"
#include "compiler/passes/pipeline.hpp"
#include "compiler/support/internal_error.hpp"

namespace {

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

bool starts(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

// Runs one file; returns the output, or an error line prefixed with "error: ".
std::string run(const std::string& text, const std::string& mode) {
  auto r = csg::ir::parse_module(text);
  if (!r.module) {
    std::string out;
    for (const auto& e : r.errors) out += "error: " + csg::ir::format_parse_error(e) + "\n";
    return out;
  }
  if (mode == "passes") csg::passes::run_pipeline(*r.module, {});
  return csg::ir::print_module(*r.module);
}

bool check(const std::string& file, const std::vector<std::string>& in, const std::vector<std::string>& out) {
  std::size_t pos = 0;  // next output line to search
  std::vector<std::string> nots;
  bool ok = true;
  auto fail = [&](const std::string& msg) {
    std::cerr << file << ": " << msg << "\n";
    ok = false;
  };
  auto check_nots = [&](std::size_t end) {
    for (const std::string& n : nots)
      for (std::size_t i = pos; i < end; ++i)
        if (out[i].find(n) != std::string::npos) fail("CHECK-NOT: '" + n + "' matched: " + out[i]);
    nots.clear();
  };
  int checks = 0;
  for (const std::string& l : in) {
    if (starts(l, "# CHECK-NOT: ")) {
      nots.push_back(l.substr(13));
    } else if (starts(l, "# CHECK: ")) {
      ++checks;
      const std::string want = l.substr(9);
      std::size_t i = pos;
      while (i < out.size() && out[i].find(want) == std::string::npos) ++i;
      if (i == out.size()) {
        fail("CHECK: '" + want + "' not found after output line " + std::to_string(pos + 1));
        return false;
      }
      check_nots(i);
      pos = i + 1;
    }
  }
  check_nots(out.size());
  if (checks == 0) fail("no CHECK lines");
  return ok;
}

std::string update(const std::vector<std::string>& in, const std::vector<std::string>& out) {
  std::string s;
  for (const std::string& l : in)
    if (!starts(l, "# CHECK")) s += l + "\n";
  while (!s.empty() && s.size() >= 2 && s[s.size() - 1] == '\n' && s[s.size() - 2] == '\n') s.pop_back();
  for (const std::string& l : out)
    if (starts(l, "  %") || starts(l, "  field") || starts(l, "  material") || starts(l, "error: "))
      s += "# CHECK: " + l.substr(starts(l, "  ") ? 2 : 0) + "\n";
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  bool do_update = false;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--update") do_update = true;
    else files.push_back(a);
  }
  if (files.empty()) {
    std::cerr << "usage: csg_ir_golden [--update] FILE.csgir...\n";
    return 2;
  }
  int failed = 0;
  for (const std::string& f : files) {
    std::ifstream is(f);
    if (!is) {
      std::cerr << f << ": cannot read\n";
      ++failed;
      continue;
    }
    std::stringstream ss;
    ss << is.rdbuf();
    const std::string text = ss.str();
    const auto in = lines_of(text);
    std::string mode;
    for (const std::string& l : in)
      if (starts(l, "# RUN: ")) mode = l.substr(7);
    if (mode != "passes" && mode != "print") {
      std::cerr << f << ": needs '# RUN: passes' or '# RUN: print'\n";
      ++failed;
      continue;
    }
    std::string output;
    try {
      output = run(text, mode);
    } catch (const csg::InternalError& e) {
      std::cerr << f << ": internal error: " << e.what() << "\n";
      ++failed;
      continue;
    }
    const auto out = lines_of(output);
    if (do_update) {
      std::ofstream(f) << update(in, out);
      std::cout << "updated " << f << "\n";
    } else if (!check(f, in, out)) {
      std::cerr << "--- output ---\n" << output;
      ++failed;
    }
  }
  return failed == 0 ? 0 : 1;
}
