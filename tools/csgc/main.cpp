// csgc: the command line, a thin layer over the compiler libraries.
#include <exception>
#include <iostream>
#include <string>

#include "compiler/support/internal_error.hpp"
#include "compiler/support/version.hpp"
#include "tools/csgc/commands.hpp"

int main(int argc, char** argv) {
  using namespace csg::cli;
  CLI::App app{"csgc: a compiler for implicit surfaces and CSG (.csg files)", "csgc"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("csgc ") + csg::kCsgcVersion);
  Runner check = add_check_command(app);
  Runner compile = add_compile_command(app);
  Runner eval = add_eval_command(app);
  Runner render = add_render_command(app);
  Runner bench = add_bench_command(app);
  Runner build = add_build_command(app);
  Runner mesh = add_mesh_command(app);
  Runner view = add_view_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return kOk;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return kOk;
  } catch (const CLI::CallForVersion& e) {
    std::cout << e.what() << "\n";
    return kOk;
  } catch (const CLI::ParseError& e) {
    // Subcommand --help arrives here as CallForHelp from the subcommand.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    std::cerr << "csgc: error: " << e.what() << "\n" << "run 'csgc --help' for usage\n";
    return kUsageError;
  }
  try {
    for (const CLI::App* sub : app.get_subcommands()) {
      const std::string& name = sub->get_name();
      if (name == "check") return check();
      if (name == "compile") return compile();
      if (name == "eval") return eval();
      if (name == "render") return render();
      if (name == "bench") return bench();
      if (name == "build") return build();
      if (name == "mesh") return mesh();
      if (name == "view") return view();
    }
    std::cerr << "csgc: error: no subcommand\n";
    return kUsageError;
  } catch (const csg::InternalError& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return kInternalError;
  } catch (const std::bad_alloc&) {
    std::cerr << "csgc: error: out of memory\n";
    return kUserError;
  } catch (const std::exception& e) {
    std::cerr << "internal error: unexpected exception: " << e.what() << "\n";
    return kInternalError;
  }
}
