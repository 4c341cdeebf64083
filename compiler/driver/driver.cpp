#include "compiler/driver/driver.hpp"


#include "compiler/ir/parser.hpp"
#include "compiler/lower/lower.hpp"
#include "compiler/passes/pipeline.hpp"
#include "compiler/sema/sema.hpp"
#include "compiler/vm/vm_reader.hpp"

namespace csg::driver {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Byte offset of a 1-based line:col in text (clamped to the text).
std::uint32_t offset_of(std::string_view text, std::uint32_t line, std::uint32_t col) {
  std::size_t off = 0;
  for (std::uint32_t l = 1; l < line && off < text.size(); ++off)
    if (text[off] == '\n') ++l;
  off += col > 0 ? col - 1 : 0;
  return static_cast<std::uint32_t>(std::min(off, text.size()));
}

fe::ReadOptions read_options(const CompileOptions& options) {
  fe::ReadOptions r;
  r.sandbox_dir = options.sandbox_dir;
  r.max_bytes = options.max_file_bytes;
  return r;
}

void optimize(Compilation& c, const CompileOptions& options) {
  passes::PipelineOptions po;
  po.dump_after_each = options.dump_after_each_pass;
  po.skip_scenes_of_instances = !options.optimize_scenes_of_instances;
  passes::run_pipeline(*c.module, po);
}

void run_source_stages(Compilation& c, const CompileOptions& options) {
  if (!c.program || !c.ok() || options.last_stage == Stage::Parse) return;
  fe::check_program(*c.program, c.diags);
  if (!c.ok() || options.last_stage == Stage::Check) return;
  c.module = lower::lower_program(*c.program, c.diags);
  if (!c.ok() || !c.module || options.last_stage == Stage::Lower) return;
  optimize(c, options);
}

void read_ir(Compilation& c, fe::FileId file, const CompileOptions& options) {
  const fe::SourceFile& src = c.sources.file(file);
  ir::ParseResult parsed = ir::parse_module(src.text());  // verifies too
  for (const ir::ParseError& e : parsed.errors) {
    std::uint32_t off = offset_of(src.text(), static_cast<std::uint32_t>(e.line), static_cast<std::uint32_t>(e.col));
    c.diags.error(fe::DiagKind::IrSyntax, fe::Span{file, off, off}, e.message);
  }
  if (!c.ok() || !parsed.module) return;
  c.module = std::move(parsed.module);
  if (options.last_stage == Stage::Optimize) optimize(c, options);
}

// A .vm file is one scene, read straight into IR: every stage up to Lower at once.
void read_vm_file(Compilation& c, fe::FileId file, const CompileOptions& options) {
  c.module = vm::read_vm(c.sources, file, c.diags);
  if (c.module && options.last_stage == Stage::Optimize) optimize(c, options);
}

// .csgir and .vm files are read whole and go straight to IR.
using IrReader = void (*)(Compilation&, fe::FileId, const CompileOptions&);
IrReader ir_reader_for(const std::string& path) {
  if (ends_with(path, ".csgir")) return read_ir;
  if (ends_with(path, ".vm")) return read_vm_file;
  return nullptr;
}

}  // namespace

std::unique_ptr<Compilation> compile_file(const std::string& path, const CompileOptions& options) {
  auto c = std::make_unique<Compilation>();
  if (IrReader reader = ir_reader_for(path)) {
    fe::ReadError error;
    auto text = fe::read_source_file(path, read_options(options), &error);
    if (!text) {
      fe::FileId f = c->sources.add(path, "");
      c->diags.error(error.kind, fe::Span{f, 0, 0}, "cannot open file '" + path + "': " + error.why);
      return c;
    }
    reader(*c, c->sources.add(path, std::move(*text)), options);
    return c;
  }
  c->program = fe::load_program(path, c->sources, c->diags, read_options(options));
  run_source_stages(*c, options);
  return c;
}

std::unique_ptr<Compilation> compile_text(const std::string& name, std::string text,
                                          const CompileOptions& options) {
  auto c = std::make_unique<Compilation>();
  if (IrReader reader = ir_reader_for(name)) {
    reader(*c, c->sources.add(name, std::move(text)), options);
    return c;
  }
  c->program = fe::load_program_text(name, std::move(text), c->sources, c->diags, read_options(options));
  run_source_stages(*c, options);
  return c;
}

std::unique_ptr<Compilation> compile_expression(std::string text, const CompileOptions& options) {
  auto c = std::make_unique<Compilation>();
  c->program = fe::load_expression(std::move(text), c->sources, c->diags);
  run_source_stages(*c, options);
  return c;
}

std::string unknown_scene_message(const ir::Module& m, const std::string& name) {
  if (name.empty() || m.find_scene(name)) return "";
  std::string known;
  for (const auto& s : m.scenes) known += (known.empty() ? "" : ", ") + s.name;
  return "--scene '" + name + "': no such scene (scenes: " + (known.empty() ? "none" : known) + ")";
}

const ir::Function* select_scene(Compilation& c, const std::string& name) {
  const ir::Module& m = *c.module;
  fe::Span where{0, 0, 0};
  std::string known;
  for (const auto& s : m.scenes) known += (known.empty() ? "" : ", ") + s.name;
  if (!name.empty()) {
    if (const ir::Function* f = m.find_scene(name)) return f;
    c.diags.error(fe::DiagKind::UnknownScene, where,
                  "no scene named '" + name + "' (scenes: " + (known.empty() ? "none" : known) + ")");
    return nullptr;
  }
  if (const ir::Function* f = m.find_scene("main")) return f;
  if (m.scenes.size() == 1) return &m.scenes.front();
  if (m.scenes.empty()) {
    c.diags.error(fe::DiagKind::NoScene, where, "the file declares no scene");
    return nullptr;
  }
  c.diags.error(fe::DiagKind::AmbiguousScene, where,
                "several scenes and none named 'main': pick one with --scene (" + known + ")");
  return nullptr;
}

}  // namespace csg::driver
