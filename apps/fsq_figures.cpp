// `fsq figure N` and `fsq figures`: the paper's figures, regenerated (docs/paper.md#figures).
//
// For each figure: evaluate its curves (lib/fsq/paper/figures.hpp), write plots/data/figNN.csv (the
// fast-path curves it plots; the independent reference is reference_data/figNN_reference.csv) and
// plots/figNN.gp, and render plots/figNN.png and .svg with gnuplot.
//
#include "fsq_figures.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fsq/numerics/format.hpp"
#include "fsq/paper/figures.hpp"

extern char** environ;

namespace fsq_app {

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
  out << text;
}

/// Starts `gnuplot -e VARS SCRIPT...` (no shell); returns its pid, or -1 if it could not start.
static pid_t spawn_gnuplot(const std::string& vars, const std::vector<std::string>& scripts) {
  std::vector<std::string> args{"gnuplot", "-e", vars};
  args.insert(args.end(), scripts.begin(), scripts.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  return posix_spawnp(&pid, "gnuplot", nullptr, nullptr, argv.data(), environ) == 0 ? pid : -1;
}

bool run_gnuplot(const std::string& vars, const std::vector<std::string>& scripts) {
  const pid_t pid = spawn_gnuplot(vars, scripts);
  int wstatus = 0;
  return pid > 0 && waitpid(pid, &wstatus, 0) == pid && WIFEXITED(wstatus) &&
         WEXITSTATUS(wstatus) == 0;
}

inline int run_figures_unguarded(const FiguresOptions& opt);

/// Returns 0 on success, 1 on bad input or an unwritable folder, 3 when gnuplot failed (the CSV
/// and .gp are written).
int run_figures(const FiguresOptions& opt) {
  try {
    return run_figures_unguarded(opt);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsq figure: %s\n", e.what());
    return 1;
  }
}

inline int run_figures_unguarded(const FiguresOptions& opt) {
  namespace fs = std::filesystem;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<int> numbers = opt.numbers.empty() ? fsq::figures::figure_numbers() : opt.numbers;
  for (int n : numbers) {
    bool known = false;
    for (int m : fsq::figures::figure_numbers()) known = known || m == n;
    if (!known) {
      std::fprintf(stderr, "fsq figure: no figure %d (fsq reproduces 3, 6, 7, 8, 9, 10, 11)\n", n);
      return 1;
    }
  }
  if (!(opt.b > 0 && opt.b <= 26)) {
    std::fprintf(stderr, "fsq figure: --b must be in (0, 26]\n");
    return 1;
  }
  fs::create_directories(opt.out_dir);
  fs::create_directories(opt.data_dir);
  const fs::path out_dir = fs::absolute(opt.out_dir), data_dir = fs::absolute(opt.data_dir);
  for (int n : numbers) {
    fsq::figures::Figure fig = fsq::figures::make_figure(n, opt.b);
    const double worst = fsq::figures::evaluate(fig);
    const std::string command = "fsq figure " + std::to_string(n) +
                                (opt.b == 3.0 ? "" : " --b " + fsq::format_number("%g", opt.b));
    write_text(data_dir / (fig.name + ".csv"), fsq::figures::to_csv(fig, command, worst));
    write_text(out_dir / (fig.name + ".gp"), fsq::figures::to_gnuplot(fig));
    std::fprintf(stderr, "fsq figure %d: %s/%s.csv (worst relative error estimate %.2g)\n", n,
                 opt.data_dir.c_str(), fig.name.c_str(), worst);
  }
  const auto t1 = std::chrono::steady_clock::now();
  int status = 0;
  if (opt.render) {
    // One gnuplot process runs every script in turn: a second process in parallel costs a second
    // start-up and wins wall time only on an idle machine.
    // No shell: posix_spawnp. (appends rather than "literal" + std::string: GCC 12 warns falsely
    // with -Wrestrict there)
    std::string vars = "datadir='";
    vars.append(data_dir.string()).append("'; outdir='").append(out_dir.string()).append("'");
    std::vector<std::string> scripts;
    for (int n : numbers)
      scripts.push_back((out_dir / (fsq::figures::make_figure(n, opt.b).name + ".gp")).string());
    if (!run_gnuplot(vars, scripts)) {
      std::fprintf(stderr,
                   "fsq figure: gnuplot failed (is it installed?); CSV and .gp are written\n");
      status = 3;
    }
  }
  const auto t2 = std::chrono::steady_clock::now();
  std::fprintf(stderr, "fsq figure: curves %.3f s, gnuplot %.3f s, total %.3f s\n",
               std::chrono::duration<double>(t1 - t0).count(),
               std::chrono::duration<double>(t2 - t1).count(),
               std::chrono::duration<double>(t2 - t0).count());
  return status;
}

}  // namespace fsq_app
