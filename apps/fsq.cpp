// fsq: exact quadrature of the continuous SPH integrals near a free surface.
// A thin front end over lib/fsq: parse, evaluate, print. Exit codes: 0 ok, 1 bad input,
// 2 requested accuracy not reached.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <variant>
#include <vector>

#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"
#include "fsq/oracle/sweep.hpp"
#include "fsq_bench.hpp"
#include "fsq_crosscheck.hpp"
#include "fsq_figures.hpp"
#include "fsq_maps.hpp"
#include "fsq_table1.hpp"
#include "fsq_table2.hpp"

namespace {

constexpr int kBadInput = 1;
constexpr int kNotReached = 2;

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw fsq::SceneError("cannot read scene file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The temporary of --output, removed by the handler of SIGINT / SIGTERM (unlink and _exit are
// async-signal-safe), so that an interrupted run leaves no half-written file.
char g_temporary[4096] = "";

extern "C" void on_interrupt(int signal) {
  if (g_temporary[0] != '\0') unlink(g_temporary);
  _exit(128 + signal);
}

// An output file written as FILE.tmp and renamed onto FILE when complete.
class AtomicOutput {
 public:
  explicit AtomicOutput(const std::string& path) : path_(path), temporary_(path + ".tmp") {
    if (temporary_.size() >= sizeof g_temporary) throw fsq::SceneError("output path too long");
    std::strcpy(g_temporary, temporary_.c_str());
    std::signal(SIGINT, on_interrupt);
    std::signal(SIGTERM, on_interrupt);
    out_.open(temporary_, std::ios::binary | std::ios::trunc);
    if (!out_) fail("cannot write '" + temporary_ + "'");
  }
  ~AtomicOutput() {
    if (g_temporary[0] != '\0') std::remove(temporary_.c_str());  // not committed: an exception
    g_temporary[0] = '\0';
  }
  std::ostream& stream() { return out_; }
  void commit() {
    out_.close();
    if (!out_) fail("cannot write '" + temporary_ + "'");
    if (std::rename(temporary_.c_str(), path_.c_str()) != 0)
      fail("cannot rename '" + temporary_ + "' to '" + path_ + "'");
    g_temporary[0] = '\0';
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    const int error = errno;
    std::remove(temporary_.c_str());
    g_temporary[0] = '\0';
    throw fsq::SceneError(what + ": " + std::strerror(error));
  }
  std::string path_, temporary_;
  std::ofstream out_;
};

// Writes `text` (a JSON value dumped with indent 1) indented by `indent` more spaces.
void write_indented(std::ostream& out, const std::string& text, const char* indent) {
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    out << indent;
    out.write(text.data() + start, std::streamsize(end - start));
    if (end < text.size()) out << '\n';
    start = end + 1;
  }
}

/// "fsq eval: 4096 / 100000 points, 12 s left" on stderr, over the previous report.
void report_progress(std::size_t done, std::size_t n, double seconds) {
  const double left = seconds / double(done) * double(n - done);
  std::fprintf(stderr, "\rfsq eval: %zu / %zu points, %.0f s left   ", done, n, left);
}

// Evaluates the scene and writes {"points": [...], "summary": {...}} point by point, exactly as
// nlohmann::json::dump(1) of the whole document would, so memory does not grow with the points:
// the points go through the library's batch (evaluate_points, in parallel) a chunk at a time.
int run_eval(const std::string& path, const std::string& output, int threads) {
  const fsq::Scene scene = fsq::parse_scene_text(
      path == "-" ? std::string(std::istreambuf_iterator<char>(std::cin), {}) : read_file(path));
  const auto t0 = std::chrono::steady_clock::now();
  const fsq::Oracle oracle(scene);
  const auto t1 = std::chrono::steady_clock::now();
  std::optional<AtomicOutput> file;
  if (!output.empty()) file.emplace(output);
  std::ostream& out = file ? file->stream() : std::cout;
  const std::size_t n = scene.point_count();
  constexpr std::size_t kChunk = 256;  // a second's work at most for the slowest points per core
  std::vector<std::array<double, 2>> chunk;
  auto last_report = t1;
  bool reported = false;
  double worst = 0.0;
  bool converged = true;
  out << "{\n \"points\": [\n";
  for (std::size_t start = 0; start < n; start += kChunk) {
    chunk.clear();
    for (std::size_t i = start; i < std::min(n, start + kChunk); ++i)
      chunk.push_back(scene.point(i));
    const std::vector<fsq::PointResult> results = fsq::evaluate_points(oracle, chunk, threads);
    for (std::size_t k = 0; k < results.size(); ++k) {
      worst = std::max(worst, results[k].worst_relative);
      converged = converged && results[k].converged;
      write_indented(out, fsq::to_json(results[k]).dump(1), "  ");
      out << (start + k + 1 < n ? ",\n" : "\n");
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - last_report > std::chrono::seconds(1) && start + chunk.size() < n) {
      report_progress(start + chunk.size(), n, std::chrono::duration<double>(now - t1).count());
      last_report = now;
      reported = true;
    }
  }
  if (reported) std::fprintf(stderr, "\rfsq eval: %zu / %zu points%20s\n", n, n, "");
  const auto t2 = std::chrono::steady_clock::now();
  const double support = std::visit([](const auto& k) { return k.support(); }, scene.kernel);
  nlohmann::json summary = {
      {"kernel", {{"type", scene.kernel_type}, {"h", scene.h}, {"support", support}}},
      {"points", n},
      {"tolerance", scene.tolerance},
      {"worst_relative_error_estimate", worst},
      {"setup_seconds", std::chrono::duration<double>(t1 - t0).count()},
      {"seconds", std::chrono::duration<double>(t2 - t1).count()}};
  if (const auto* table = oracle.gamma_table())
    summary["gamma_table"] = {{"samples", table->samples()}, {"error", table->error()}};
  out << " ],\n \"summary\": ";
  const std::string summary_text = summary.dump(1);
  out << summary_text.substr(0, summary_text.find('\n') + 1);
  write_indented(out, summary_text.substr(summary_text.find('\n') + 1), " ");
  out << "\n}\n";
  out.flush();
  if (file) file->commit();
  if (worst > scene.tolerance || !converged) {
    std::fprintf(stderr,
                 "fsq eval: requested tolerance %.3g not reached: worst relative error estimate "
                 "%.3g%s\n",
                 scene.tolerance, worst,
                 converged ? "" : " (an adaptive rule hit its panel limit)");
    return kNotReached;
  }
  return 0;
}

CLI::App* add_eval(CLI::App& app, std::string& scene_path, std::string& output_path, int& threads) {
  auto* eval = app.add_subcommand("eval", "Evaluate a scene (JSON) and print the results as JSON");
  eval->add_option("scene", scene_path, "Scene file (JSON), or - for standard input")->required();
  eval->add_option(
      "-o,--output", output_path,
      "Write the results to FILE (as FILE.tmp, renamed when complete; removed on SIGINT)");
  eval->add_option("--threads", threads,
                   "Threads (0: OpenMP's default); the output is the same bytes for any number")
      ->check(CLI::Range(0, 1024));
  return eval;
}

void add_figure_options(CLI::App* c, fsq_app::FiguresOptions& fig_opt) {
  c->add_option("--b", fig_opt.b, "Gaussian support ratio delta/h (the paper: b = O(1))")
      ->capture_default_str();
  c->add_option("--out-dir", fig_opt.out_dir, "Folder for the gnuplot scripts and pictures")
      ->capture_default_str();
  c->add_option("--data-dir", fig_opt.data_dir, "Folder for the curves (CSV)")
      ->capture_default_str();
  c->add_flag("!--no-render", fig_opt.render, "Write CSV and .gp only; do not run gnuplot");
}

CLI::App* add_maps(CLI::App& app, fsq_app::MapsOptions& maps_opt) {
  auto* maps = app.add_subcommand(
      "maps", "Maps of Gamma and |grad Gamma| near a corner and a drop: CSV, PNG, SVG");
  maps->add_option("--b", maps_opt.b, "Gaussian support ratio delta/h")->capture_default_str();
  maps->add_option("--n", maps_opt.n, "Grid points per side")
      ->capture_default_str()
      ->check(CLI::Range(3, 2001));
  maps->add_option("--out-dir", maps_opt.out_dir, "Folder for the gnuplot scripts and pictures")
      ->capture_default_str();
  maps->add_option("--data-dir", maps_opt.data_dir, "Folder for the maps (CSV)")
      ->capture_default_str();
  maps->add_flag("!--no-render", maps_opt.render, "Write CSV and .gp only; do not run gnuplot");
  return maps;
}

CLI::App* add_bench(CLI::App& app, fsq_app::BenchOptions& bench_opt) {
  auto* bench = app.add_subcommand("bench", "Work-precision study: fsq against generic quadrature");
  bench->add_flag("--quick", bench_opt.quick, "CI smoke run (< 1 min): one setting per method");
  bench->add_flag("--json", bench_opt.json,
                  "Print the measurements as JSON instead of the summary table");
  bench->add_option("--out-dir", bench_opt.out_dir,
                    "Write work_precision.{json,csv,md,png,svg} and cost_growth.* here");
  bench->add_option("--reference", bench_opt.reference, "float128 reference CSV")
      ->capture_default_str();
  bench->add_option(
      "--curved-reference", bench_opt.curved_reference,
      "float128 reference CSV of the drop and wave rows (default: next to --reference)");
  bench->add_option("--geometries", bench_opt.geometries, "Only these of flat, drop, wave")
      ->delimiter(',');
  bench
      ->add_option("--methods", bench_opt.methods, "Only these methods (fsq and/or baseline names)")
      ->delimiter(',');
  bench
      ->add_option("--quantities", bench_opt.quantities,
                   "Only these (Gamma, gradGamma, gradp_B, gradp_C, divu_full, "
                   "divu_C); skips the cost growth")
      ->delimiter(',');
  bench->add_option("--merge", bench_opt.merge,
                    "Keep the rows of an earlier run in this folder (work_precision.csv, "
                    "cost_growth.dat) for the "
                    "cells this run does not measure");
  bench->add_flag("!--no-render", bench_opt.render, "Do not run gnuplot");
  return bench;
}

CLI::App* add_table1(CLI::App& app, fsq_app::Table1Options& table1_opt) {
  auto* table1 =
      app.add_subcommand("table1", "Table I of the paper, measured: consistency of the 12 forms");
  table1->add_flag("--json", table1_opt.json, "Print JSON instead of Markdown");
  table1->add_option("--out-dir", table1_opt.out_dir, "Write table1.md and table1.json here")
      ->capture_default_str();
  return table1;
}

CLI::App* add_table2(CLI::App& app, fsq_app::Table2Options& table2_opt) {
  auto* table2 = app.add_subcommand(
      "table2", "Table II of the paper measured: PVW and momentum residuals of the nine pairs");
  table2->add_flag("--json", table2_opt.json, "Print the JSON instead of the Markdown table");
  table2->add_option("--out-dir", table2_opt.out_dir, "Write table2.md and table2.json here")
      ->capture_default_str();
  table2
      ->add_option("--kronrod", table2_opt.kronrod,
                   "Points of the outer Kronrod rule per direction")
      ->check(CLI::IsMember({21, 41, 61}))
      ->capture_default_str();
  table2->add_flag("--nested", table2_opt.nested,
                   "C and D nested on the rectangle too, checked against the exchanged order "
                   "(about 0.2 s of CPU a node near its corners: hours at --kronrod 61)");
  return table2;
}

CLI::App* add_crosscheck(CLI::App& app, fsq_app::CrosscheckOptions& cc_opt) {
  auto* crosscheck = app.add_subcommand(
      "crosscheck", "The oracle against particles: a snapshot (CSV) against its scene, or --study");
  crosscheck->add_option("snapshot", cc_opt.snapshot,
                         "Particle snapshot (CSV; header in lib/fsq/particles/snapshot.hpp)");
  crosscheck->add_option(
      "scene", cc_opt.scene,
      "Scene (JSON): kernel, surface, fields, quantities; points may be left out");
  crosscheck->add_option("--columns", cc_opt.columns,
                         "Column mapping field=header,... (e.g. x=Points:0,y=Points:2,p=Pressure)");
  crosscheck->add_flag("--json", cc_opt.json, "Print the summary as JSON instead of Markdown");
  crosscheck->add_option("--plot", cc_opt.plot,
                         "Picture of the errors (PNG; .dat and .gp beside it)");
  crosscheck->add_option("-o,--output", cc_opt.output,
                         "Per-particle table: CSV, or VTK PolyData for a .vtp name");
  crosscheck
      ->add_option("--shift", cc_opt.shift,
                   "DX,DY added to every particle position (a code's surface onto the scene's)")
      ->delimiter(',');
  crosscheck
      ->add_option("--region", cc_opt.region,
                   "X0,X1,Y0,Y1: summarise only these particles (all enter the sums)")
      ->delimiter(',');
  crosscheck->add_flag("--study", cc_opt.study,
                       "The lattice convergence study (flat surface, drop)");
  crosscheck->add_option("--ratios", cc_opt.ratios, "h/dx of the study")
      ->delimiter(',')
      ->capture_default_str();
  crosscheck->add_flag("!--no-render", cc_opt.render, "Do not run gnuplot");
  return crosscheck;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "fsq: continuous SPH integrals near a free surface, by exact quadrature.\n"
      "Colagrossi, Antuono & Le Touze, Phys. Rev. E 79, 056701 (2009)."};
  app.require_subcommand(1);
  std::string scene_path, output_path;
  int eval_threads = 0;
  auto* eval = add_eval(app, scene_path, output_path, eval_threads);
  fsq_app::FiguresOptions fig_opt;
  int fig_number = 0;
  auto* figure = app.add_subcommand(
      "figure",
      "Regenerate one figure of the paper (3, 6, 7, 8, 9, 10, 11): CSV, gnuplot script, PNG, SVG");
  figure->add_option("N", fig_number, "Figure number")
      ->required()
      ->check(CLI::IsMember({3, 6, 7, 8, 9, 10, 11}));
  add_figure_options(figure, fig_opt);
  auto* figures = app.add_subcommand(
      "figures", "Regenerate every figure of the paper (run from the repository root)");
  add_figure_options(figures, fig_opt);
  fsq_app::MapsOptions maps_opt;
  auto* maps = add_maps(app, maps_opt);
  fsq_app::BenchOptions bench_opt;
  auto* bench = add_bench(app, bench_opt);
  fsq_app::Table1Options table1_opt;
  auto* table1 = add_table1(app, table1_opt);
  fsq_app::Table2Options table2_opt;
  auto* table2 = add_table2(app, table2_opt);
  fsq_app::CrosscheckOptions cc_opt;
  auto* crosscheck = add_crosscheck(app, cc_opt);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kBadInput;
  }
  try {
    if (*eval) return run_eval(scene_path, output_path, eval_threads);
    if (*figure) {
      fig_opt.numbers = {fig_number};
      return fsq_app::run_figures(fig_opt);
    }
    if (*figures) return fsq_app::run_figures(fig_opt);
    if (*maps) return fsq_app::run_maps(maps_opt);
    if (*bench) return fsq_app::run_bench(bench_opt);
    if (*table1) return fsq_app::run_table1(table1_opt);
    if (*table2) return fsq_app::run_table2(table2_opt);
    if (*crosscheck) return fsq_app::run_crosscheck(cc_opt);
  } catch (const fsq::SceneError& e) {
    std::fprintf(stderr, "fsq: %s\n", e.what());
    return kBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "fsq: %s\n", e.what());
    return kBadInput;
  }
  return 0;
}
