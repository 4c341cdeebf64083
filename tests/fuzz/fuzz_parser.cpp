// libFuzzer entry point: the bytes are one source file; lexing, parsing,
// printing the diagnostics and dumping the AST must never crash, hang or
// throw (an InternalError here is a compiler bug).
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "compiler/frontend/ast_dump.hpp"
#include "compiler/frontend/diag.hpp"
#include "compiler/frontend/parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace csg::fe;
  SourceManager sources;
  DiagEngine diags(sources);
  FileId file = sources.add("fuzz.csg", std::string(reinterpret_cast<const char*>(data), size));
  Module module = parse_module(sources, file, diags);
  std::ostringstream out;
  diags.print(out);
  if (!diags.has_errors()) dump_ast(out, module, sources);
  FileId expr = sources.add("<expr>", std::string(reinterpret_cast<const char*>(data), size));
  DiagEngine expr_diags(sources);
  Module m2 = parse_expression_module(sources, expr, expr_diags);
  expr_diags.print(out);
  return 0;
}
