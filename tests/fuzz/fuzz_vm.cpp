// libFuzzer entry point: the bytes are one .vm file (docs/vm.md). Reading,
// printing the diagnostics, the pass pipeline (the verifier between passes)
// and the IR text round trip must never crash, hang or throw.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "compiler/driver/driver.hpp"
#include "compiler/ir/parser.hpp"
#include "compiler/ir/printer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace csg;
  auto c = driver::compile_text("fuzz.vm", std::string(reinterpret_cast<const char*>(data), size),
                                driver::CompileOptions{});
  std::ostringstream out;
  c->diags.print(out);
  if (c->ok() != c->module.has_value()) throw std::runtime_error("a module iff no error");
  if (!c->module) return 0;
  std::ostringstream printed;
  ir::print_module(printed, *c->module);
  ir::ParseResult again = ir::parse_module(printed.str());
  if (!again.module) throw std::runtime_error("the printed IR does not parse back");
  std::ostringstream reprinted;
  ir::print_module(reprinted, *again.module);
  if (reprinted.str() != printed.str()) throw std::runtime_error("IR text round trip differs");
  return 0;
}
