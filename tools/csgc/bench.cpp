// csgc bench FILE --eps-sweep 2^-8:2^-20: the speed/accuracy trade of the
// bisection epsilon. Each epsilon is rendered several times (the median is
// reported; compile time apart), compared with a finer reference render of
// the same backend, and written as CSV plus a gnuplot PNG of time against error.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "compiler/driver/renderers.hpp"
#include "runtime/image/compare.hpp"
#include "tools/csgc/batch_input.hpp"
#include "tools/csgc/commands.hpp"
#include "tools/csgc/render_options.hpp"

namespace csg::cli {
namespace {

struct BenchArgs {
  RenderArgs render;
  std::string sweep = "2^-8:2^-20";
  int runs = 3;
  std::string csv;
  std::string plot;
};

// The exponents of "2^A:2^B[:S]" (S the step in the exponent, default 1).
bool parse_sweep(const std::string& text, std::vector<int>& exps) {
  std::vector<std::string> parts;
  std::size_t pos = 0;
  while (true) {
    auto colon = text.find(':', pos);
    parts.push_back(text.substr(pos, colon - pos));
    if (colon == std::string::npos) break;
    pos = colon + 1;
  }
  if (parts.size() < 2 || parts.size() > 3) return false;
  int e[2];
  for (int k = 0; k < 2; ++k) {
    if (parts[static_cast<std::size_t>(k)].rfind("2^", 0) != 0) return false;
    auto v = parse_number(parts[static_cast<std::size_t>(k)].substr(2));
    if (!v || *v != std::floor(*v) || std::abs(*v) > 40) return false;
    e[k] = static_cast<int>(*v);
  }
  int step = 1;
  if (parts.size() == 3) {
    auto v = parse_number(parts[2]);
    if (!v || *v != std::floor(*v) || *v < 1 || *v > 40) return false;
    step = static_cast<int>(*v);
  }
  int dir = e[1] < e[0] ? -1 : 1;
  for (int x = e[0]; dir * (e[1] - x) >= 0; x += dir * step) exps.push_back(x);
  return !exps.empty() && exps.size() <= 64;
}

// A gnuplot single-quoted string ('' is a quote inside). The names come from
// the command line and from the .csg file's name, which may be anyone's:
// nothing in them may end the string or the line (gnuplot runs commands).
std::optional<std::string> gnuplot_string(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return std::nullopt;
    if (c == '\'') out += '\'';
    out += c;
  }
  return out + "'";
}

// gnuplot SCRIPT without a shell, its output to standard error.
bool run_gnuplot(const std::string& script) {
  std::string arg = script.rfind('-', 0) == 0 ? "./" + script : script;  // never an option
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, STDERR_FILENO, STDOUT_FILENO);
  char* argv[] = {const_cast<char*>("gnuplot"), arg.data(), nullptr};
  pid_t pid = 0;
  int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return false;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return false;
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// Writes the plot; on failure returns why.
std::optional<std::string> write_plot(const std::string& csv, const std::string& png, std::string title) {
  for (char& c : title) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  }
  auto csv_q = gnuplot_string(csv);
  auto png_q = gnuplot_string(png);
  if (!csv_q || !png_q) return std::string("the CSV or plot file name has a control character");
  std::string script = png + ".gp";
  {
    std::ofstream gp(script);
    gp << "set terminal pngcairo size 900,600\n"
       << "set output " << *png_q << "\n"
       << "set datafile separator ','\n"
       << "set title " << *gnuplot_string(title) << " noenhanced\n"
       << "set xlabel 'render time per frame (ms, median)'\n"
       << "set ylabel 'depth RMS error vs the fine reference'\n"
       << "set y2label 'hit-mask mismatch (fraction of pixels)'\n"
       << "set logscale y\nset logscale y2\nset ytics nomirror\nset y2tics\nset grid\n"
       << "set format y '%g'\nset format y2 '%g'\n"
       << "set key top right\n"
       << "plot " << *csv_q << " skip 1 using 3:($7>0?$7:1e-12) with linespoints pt 7 title 'depth RMS', "
       << "'' skip 1 using 3:($7>0?$7:1e-12):(sprintf('2^{%d}', $2)) with labels offset 1,1 notitle, "
       << "'' skip 1 using 3:($6>0?$6:1e-9) axes x1y2 with linespoints pt 5 title 'mask mismatch'\n";
  }
  bool ok = run_gnuplot(script);
  std::remove(script.c_str());
  if (!ok) return std::string("gnuplot failed");
  return std::nullopt;
}

int run_bench(const BenchArgs& a) {
  std::vector<int> exps;
  if (!parse_sweep(a.sweep, exps)) {
    std::cerr << "csgc: error: --eps-sweep '" << a.sweep << "': expected 2^A:2^B[:STEP] (|A|, |B| <= 40)\n";
    return kUsageError;
  }
  // Honest compile times: Mesa would otherwise reuse its disk cache.
  if (a.render.renderer == "glsl") setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
  bool usage_error = false;
  auto prepared = driver::prepare_render(a.render, std::cerr, &usage_error);
  if (!prepared) return usage_error ? kUsageError : kUserError;
  const driver::Renderer& renderer = *driver::find_renderer(a.render.renderer);
  // One GL context and linked program for every frame of the run: the
  // reference and each eps differ in uniforms only.
  render::gl::GlSession gl_session(render::gl::parse_gl_api(a.render.gl).value_or(render::gl::GlApi::Auto));
  driver::RendererOptions options = renderer_options(a.render);
  if (a.render.renderer == "glsl") options.gl_session = &gl_session;
  driver::SceneJob fine = prepared->job;
  render::RenderJob* job = &prepared->job;
  std::string stem = a.render.file.substr(a.render.file.find_last_of('/') + 1);
  stem = stem.substr(0, stem.rfind('.'));
  std::string csv = a.csv.empty() ? "bench-" + stem + ".csv" : a.csv;
  std::string png = a.plot.empty() ? csv.substr(0, csv.rfind('.')) + ".png" : a.plot;

  int finest = *std::min_element(exps.begin(), exps.end());
  fine.eps = std::ldexp(1.0, finest - 2);
  std::cerr << "reference: " << a.render.renderer << " at eps 2^" << finest - 2 << "\n";
  auto ref = renderer.render(fine, options, std::cerr);
  if (!ref) return kUserError;
  if (a.render.renderer == "glsl")
    std::fprintf(stderr, "compile: %.0f ms, once for the run (the sweep's frames reuse the program)\n", ref->compile_ms);

  std::ofstream out(csv);
  if (!out) {
    std::cerr << "csgc: error: cannot write '" << csv << "'\n";
    return kUserError;
  }
  out << "eps,log2_eps,median_ms,min_ms,compile_ms,mask_mismatch,depth_rms,depth_max,normal_mean_deg,"
         "normal_max_deg,capped_rays\n";
  for (std::size_t k = 0; k < exps.size(); ++k) {
    job->eps = std::ldexp(1.0, exps[k]);
    std::vector<double> times;
    driver::Frame last;
    double compile_ms = 0;
    for (int r = 0; r < a.runs; ++r) {
      auto frame = renderer.render(prepared->job, options, std::cerr);
      if (!frame) return kUserError;
      last = std::move(*frame);
      times.push_back(last.render_ms);
      compile_ms = std::max(compile_ms, last.compile_ms);
    }
    std::sort(times.begin(), times.end());
    double median = times[times.size() / 2];
    image::CompareResult cmp = image::compare(ref->image, last.image);
    const image::CompareStats& s = cmp.stats;
    char line[512];
    std::snprintf(line, sizeof line, "%.9g,%d,%.3f,%.3f,%.1f,%.6g,%.6g,%.6g,%.4g,%.4g,%lld", job->eps, exps[k],
                  median, times.front(), compile_ms, s.mask_mismatch, s.depth_rms, s.depth_max, s.normal_mean_deg,
                  s.normal_max_deg, last.capped_rays);
    out << line << "\n";
    out.flush();
    std::fprintf(stderr, "[%zu/%zu] eps 2^%d: %.1f ms (median of %d), mask mismatch %.4g, depth RMS %.3g\n", k + 1,
                 exps.size(), exps[k], median, a.runs, s.mask_mismatch, s.depth_rms);
  }
  out.close();
  std::cerr << "wrote " << csv << "\n";
  if (auto why = write_plot(csv, png, stem + " (" + a.render.renderer + ", " + a.render.size + ")")) {
    std::cerr << "csgc: error: " << *why << "; the CSV is complete (" << csv << ")\n";
    return kUserError;
  }
  std::cerr << "wrote " << png << "\n";
  return kOk;
}

}  // namespace

Runner add_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "Measure render time against accuracy over a sweep of epsilons");
  auto a = std::make_shared<BenchArgs>();
  add_render_options(*cmd, a->render);
  cmd->add_option("--eps-sweep", a->sweep, "Epsilons 2^A:2^B[:STEP] (exponent step, default 1)")
      ->capture_default_str();
  cmd->add_option("--runs", a->runs, "Renders per epsilon (the median is reported)")
      ->check(CLI::Range(1, 100))->capture_default_str();
  cmd->add_option("--csv", a->csv, "CSV output (default bench-NAME.csv)");
  cmd->add_option("--plot", a->plot, "PNG plot output (default: the CSV's name with .png)");
  return [a] { return run_bench(*a); };
}

}  // namespace csg::cli
