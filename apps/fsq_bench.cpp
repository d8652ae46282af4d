// `fsq bench`: the work-precision study (see fsq_bench.hpp for what and how to run).
//
// Timing: each (method, setting, quantity, depth) is called once as a probe (discarded: first
// calls build caches), then in batches of at least min_time, `repeats` times; the best batch's
// time per call is kept (on a shared machine noise only adds time). The clock is the thread's
// CPU time (the machine is shared: wall time would count other processes); the parallel sweeps
// use wall time, their purpose. A setting slower than the
// budget stops the method for that quantity and depth (tighter settings would be slower still).
// Times are never asserted anywhere; ratios between methods of the same run are what the report
// quotes.
#include "fsq_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "baselines.hpp"
#include "fsq/moments/gamma_table.hpp"
#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"
#include "fsq/oracle/sweep.hpp"
#include "fsq_bench_rows.hpp"
#include "reference.hpp"
#include "study.hpp"

namespace fsq_app {
namespace {

using bench_report::Row;
using fsq::bench::Quantity;
using Clock = std::chrono::steady_clock;

namespace study = fsq::bench::study;
const std::vector<double> kQuickBaselineDepths = {1.0, 2.99};  // --quick: fsq at every depth
const std::vector<double> kQuickCurvedDepths = {1.0};

struct Timing {
  double min_time, budget;
  int repeats;
};

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// CPU time of the calling thread: on a shared machine it counts only our own work, where the
/// wall clock would also count the time other processes hold the core.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Best thread-CPU time per call of f (see the file comment).
template <class F>
double time_per_call(F&& f, const Timing& t) {
  double t0 = thread_cpu_seconds();
  f();
  const double probe = thread_cpu_seconds() - t0;
  int repeats = probe * t.repeats < t.budget ? t.repeats : (probe < t.budget ? 1 : 0);
  if (repeats == 0) return probe;
  const long batch = std::max(1L, static_cast<long>(t.min_time / std::max(probe, 1e-9)));
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    t0 = thread_cpu_seconds();
    for (long i = 0; i < batch; ++i) f();
    best = std::min(best, (thread_cpu_seconds() - t0) / static_cast<double>(batch));
  }
  return best;
}

/// Best wall time of f over `repeats` calls (the parallel sweeps: their point is the wall time).
template <class F>
double wall_time(F&& f, int repeats) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, seconds_since(t0));
  }
  return best;
}

const std::vector<double> kFsqTolerances = {1e-5, 1e-7, 1e-9, 1e-11, 1e-13, 1e-15};

// ---------------------------------------------------------------------------------------------
// The study
// ---------------------------------------------------------------------------------------------
struct Runner {
  Runner(const BenchOptions& o, Timing t, const std::string& reference, const std::string& curved)
      : opt(o), timing(t), ref(reference), curved_ref(curved.empty() ? reference : curved) {}
  const BenchOptions& opt;
  Timing timing;
  fsq::bench::Reference ref, curved_ref;
  bench_report::Study results;
  std::unique_ptr<fsq::FlatGammaTable> table;
  std::unique_ptr<fsq::GammaTable> drop_table;  ///< the drop's C-form baselines' Gamma(x*)

  bool wanted(const std::string& method) const {
    if (opt.methods.empty()) return true;
    return std::find(opt.methods.begin(), opt.methods.end(), method) != opt.methods.end();
  }

  bool wanted_quantity(Quantity q) const {
    const auto& qs = opt.quantities;
    return qs.empty() || std::find(qs.begin(), qs.end(), fsq::bench::quantity_name(q)) != qs.end();
  }

  void progress(const Row& r) const {
    std::fprintf(stderr, "fsq bench: %-4s %-22s %-9s d/h %-4g %s %-8.3g error %.2e  %.3g s/eval\n",
                 r.geometry.c_str(), r.method.c_str(), r.quantity.c_str(), r.d_over_h,
                 r.setting_name.c_str(), r.setting, r.error, r.seconds_per_eval);
  }

  const fsq::bench::Reference& reference_of(const std::string& g) const {
    return g == "flat" ? ref : curved_ref;
  }

  fsq::bench::Problem problem(const std::string& g, Quantity q, double d_over_h) const {
    return g == "flat" ? study::problem(q, d_over_h, *table)
                       : study::curved_problem(q, g, d_over_h, drop_table.get());
  }

  void run_fsq(const std::string& g, double d_over_h, Quantity q) {
    const auto x = study::point(g, d_over_h);
    const auto reference = reference_of(g).at(x, q);
    const fsq::bench::Problem p = problem(g, q, d_over_h);
    const std::vector<double> tolerances =
        opt.quick ? std::vector<double>{fsq::kDefaultTolerance} : kFsqTolerances;
    for (double tol : tolerances) {
      const fsq::Scene scene =
          fsq::parse_scene(study::scene_json({x}, {study::scene_quantity(q)}, tol, g));
      const fsq::Oracle oracle(scene);
      fsq::PointResult r;
      const double s = time_per_call([&] { r = oracle.evaluate(x); }, timing);
      Row row{"fsq",       fsq::bench::quantity_name(q),
              "tolerance", fsq::bench::needs_gamma_star(q) ? "fsq_table" : "none",
              g,           d_over_h,
              tol};
      row.error = fsq::bench::true_error(study::fsq_value(r, q, &row.error_estimate), reference,
                                         p.components(), p.scale());
      row.seconds_per_eval = s;
      row.evaluations = r.evaluations;
      row.converged = r.converged;
      progress(row);
      results.rows.push_back(row);
    }
  }

  void run_baseline(const fsq::bench::MethodInfo& m, const std::string& g, double d_over_h,
                    Quantity q) {
    const bool cform = fsq::bench::needs_gamma_star(q);
    if (m.c_forms_only && !cform) return;
    const auto reference = reference_of(g).at(study::point(g, d_over_h), q);
    const fsq::bench::Problem p = problem(g, q, d_over_h);
    for (double setting : study::settings(m, g, q, opt.quick)) {
      if (m.prepare) m.prepare(p, setting);
      fsq::bench::Estimate e;
      const double s = time_per_call([&] { e = m.run(p, setting); }, timing);
      Row row{m.name,
              fsq::bench::quantity_name(q),
              m.setting_name,
              cform ? (m.own_gamma_star ? "own" : "fsq_table") : "none",
              g,
              d_over_h,
              setting};
      row.error = fsq::bench::true_error(e.value, reference, p.components(), p.scale());
      row.seconds_per_eval = s;
      row.error_estimate = e.error_estimate;
      row.evaluations = e.evaluations;
      row.converged = e.converged;
      progress(row);
      results.rows.push_back(row);
      if (s > timing.budget) break;  // tighter settings cost more still
    }
  }

  void run_work_precision() {
    double t0 = thread_cpu_seconds();
    {  // the first Gamma-only evaluation of a kernel builds its cap series (flat_moments.cpp)
      const auto x = study::point(1.0);
      const fsq::Oracle gamma_only(
          fsq::parse_scene(study::scene_json({x}, {"Gamma"}, fsq::kDefaultTolerance)));
      (void)gamma_only.evaluate(x);
      results.setup.push_back(
          {"the Gamma-only cap series (Gaussian b = 3, h = 1; built by the first Gamma-only "
           "evaluation of a kernel, once per thread)",
           thread_cpu_seconds() - t0});
    }
    t0 = thread_cpu_seconds();
    table = std::make_unique<fsq::FlatGammaTable>(study::kernel());
    results.setup.push_back(
        {"FlatGammaTable (Gaussian b = 3, h = 1): the Gamma(x*) table of the C/D forms",
         thread_cpu_seconds() - t0});
    t0 = thread_cpu_seconds();
    drop_table = study::drop_gamma_table();
    results.setup.push_back(
        {"the drop's GammaTable (Gaussian b = 3, h = 0.1, R = 1; sampled by the disc's radial "
         "integral, as fsq's Oracle builds it): Gamma(x*) of the drop's C-form baselines",
         thread_cpu_seconds() - t0});
    const auto baselines = fsq::bench::all_baselines();
    if (wanted("fsq")) results.methods.push_back("fsq");
    for (const auto& m : baselines)
      if (wanted(m.name)) results.methods.push_back(m.name);
    results.depths = study::kDepths;
    for (const auto& g : study::kGeometries) {
      if (!opt.geometries.empty() &&
          std::find(opt.geometries.begin(), opt.geometries.end(), g) == opt.geometries.end())
        continue;
      results.geometries.push_back(g);
      // --quick: fsq at every depth (but the wave's C forms), the baselines at two depths (flat) or
      // one (curved)
      const std::vector<double>& quick_depths =
          g == "flat" ? kQuickBaselineDepths : kQuickCurvedDepths;
      for (double d : study::kDepths)
        for (Quantity q : fsq::bench::kQuantities) {
          if (!study::has_quantity(g, q) || !wanted_quantity(q)) continue;
          const bool baselines_here =
              !opt.quick ||
              std::find(quick_depths.begin(), quick_depths.end(), d) != quick_depths.end();
          // --quick: the wave's C forms (fsq's slow band integral) at the baselines' depth only
          const bool slow_fsq = g == "wave" && fsq::bench::needs_gamma_star(q);
          if (wanted("fsq") && (baselines_here || !slow_fsq)) run_fsq(g, d, q);
          for (const auto& m : baselines)
            if (wanted(m.name) && baselines_here) run_baseline(m, g, d, q);
        }
    }
  }

  /// Cost growth: sweeps through the layer |y| <= delta at x = x0, N points.
  void run_scaling() {
    const std::vector<long> sizes =
        opt.quick ? std::vector<long>{10, 100} : std::vector<long>{10, 100, 1000, 10000};
    const std::vector<std::pair<std::string, nlohmann::json>> kinds = {
        {"figure", {"Gamma", "gradGamma", "p", "gradp:std,B,S", "divu:full,B,S"}},
        {"CD", {"gradp:C,D", "divu:C,D"}}};
    for (const auto& [kind, quantities] : kinds)
      for (long n : sizes) {
        std::vector<std::array<double, 2>> pts(static_cast<std::size_t>(n));
        for (long i = 0; i < n; ++i)
          pts[static_cast<std::size_t>(i)] = study::point(study::kB * static_cast<double>(i) /
                                                          static_cast<double>(std::max(n - 1, 1L)));
        const fsq::Scene scene =
            fsq::parse_scene(study::scene_json(pts, quantities, fsq::kDefaultTolerance));
        const double t0 = thread_cpu_seconds();
        const fsq::Oracle oracle(scene);
        const double setup = thread_cpu_seconds() - t0;
        for (int threads : {1, 2}) {
          const double s =
              wall_time([&] { return fsq::evaluate_points(oracle, scene.points, threads); },
                        opt.quick ? 1 : 3);
          results.scaling.push_back({kind, n, threads, setup, s});
          std::fprintf(
              stderr,
              "fsq bench: sweep %-6s %6ld points %d thread(s): set-up %.3g s, sweep %.3g s\n",
              kind.c_str(), n, threads, setup, s);
        }
      }
  }
};

std::string machine_note() {
  std::string note;
  std::ifstream load("/proc/loadavg");
  std::string l1, l5, l15;
  if (load >> l1 >> l5 >> l15)
    note.append("load average ").append(l1).append(" ").append(l5).append(" ").append(l15);
  return note;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
  out << text;
}

/// The command line of this run, for the record (the options that change what is measured).
std::string command_of(const BenchOptions& opt) {
  std::string c = "fsq bench";
  if (opt.quick) c += " --quick";
  auto list = [&](const char* name, const std::vector<std::string>& v) {
    if (v.empty()) return;
    c.append(" ").append(name).append(" ");
    for (std::size_t i = 0; i < v.size(); ++i) c.append(i ? "," : "").append(v[i]);
  };
  list("--geometries", opt.geometries);
  list("--methods", opt.methods);
  list("--quantities", opt.quantities);
  if (!opt.merge.empty()) c.append(" --merge ").append(opt.merge);
  c.append(" --out-dir ").append(opt.out_dir.empty() ? "plots" : opt.out_dir);
  return c;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read '" + path.string() + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// --merge: an earlier run's rows for the (geometry, method, quantity) cells this run did not
/// measure, and its sweeps if this run has none; methods and geometries then in the study's order.
void merge_earlier_run(bench_report::Study& s, const std::string& dir) {
  namespace fs = std::filesystem;
  std::string machine;
  const auto earlier =
      bench_report::rows_from_csv(read_text(fs::path(dir) / "work_precision.csv"), &machine);
  std::set<std::tuple<std::string, std::string, std::string>> measured;
  for (const Row& r : s.rows) measured.insert({r.geometry, r.method, r.quantity});
  std::size_t kept = 0;
  for (const Row& r : earlier)
    if (!measured.count({r.geometry, r.method, r.quantity})) {
      s.rows.push_back(r);
      ++kept;
    }
  auto geometry_index = [](const std::string& g) {
    return std::find(study::kGeometries.begin(), study::kGeometries.end(), g) -
           study::kGeometries.begin();
  };
  std::stable_sort(s.rows.begin(), s.rows.end(), [&](const Row& a, const Row& b) {
    return geometry_index(a.geometry) < geometry_index(b.geometry);
  });
  std::vector<std::string> order{"fsq"};
  for (const auto& m : fsq::bench::all_baselines()) order.push_back(m.name);
  auto has = [&](auto field, const std::string& v) {
    return std::any_of(s.rows.begin(), s.rows.end(), [&](const Row& r) { return r.*field == v; });
  };
  s.methods.clear();
  for (const auto& m : order)
    if (has(&Row::method, m)) s.methods.push_back(m);
  s.geometries.clear();
  for (const auto& g : study::kGeometries)
    if (has(&Row::geometry, g)) s.geometries.push_back(g);
  const fs::path sweeps = fs::path(dir) / "cost_growth.dat";
  if (s.scaling.empty() && fs::exists(sweeps))
    s.scaling = bench_report::scaling_from_data(read_text(sweeps));
  s.machine.append("; with ")
      .append(std::to_string(kept))
      .append(" rows of the earlier run in ")
      .append(dir);
  s.machine.append(" (").append(machine).append(")");
  std::fprintf(stderr, "fsq bench: kept %zu rows of %s for the cells not measured here\n", kept,
               dir.c_str());
}

}  // namespace

int run_bench(const BenchOptions& opt) {
  try {
    std::string curved = opt.curved_reference;
    if (curved.empty())
      curved =
          (std::filesystem::path(opt.reference).parent_path() / "bench_curved_gaussian_h0.1_b3.csv")
              .string();
    for (const auto& g : opt.geometries)
      if (std::find(study::kGeometries.begin(), study::kGeometries.end(), g) ==
          study::kGeometries.end())
        throw std::invalid_argument("unknown geometry '" + g + "'");
    Runner run{opt, opt.quick ? Timing{1e-3, 0.2, 1} : Timing{0.03, 3.0, 3}, opt.reference, curved};
    for (const auto& q : opt.quantities) {
      bool known = false;
      for (Quantity k : fsq::bench::kQuantities) known = known || fsq::bench::quantity_name(k) == q;
      if (!known) throw std::invalid_argument("unknown quantity '" + q + "'");
    }
    for (const auto& m : opt.methods) {
      bool known = m == "fsq";
      for (const auto& b : fsq::bench::all_baselines()) known = known || b.name == m;
      if (!known) throw std::invalid_argument("unknown method '" + m + "'");
    }
    run.results.quick = opt.quick;
    run.results.machine = "before: " + machine_note();
    const auto t0 = Clock::now();
    run.run_work_precision();
    if (opt.quantities.empty()) run.run_scaling();
    run.results.machine.append("; after: ").append(machine_note());
    run.results.command = command_of(opt);
    std::fprintf(stderr, "fsq bench: %zu measurements in %.1f s\n", run.results.rows.size(),
                 seconds_since(t0));
    if (!opt.merge.empty()) merge_earlier_run(run.results, opt.merge);
    const bench_report::Study& s = run.results;
    if (opt.json)
      std::printf("%s\n", bench_report::to_json(s).dump(1).c_str());
    else
      std::printf("%s", bench_report::to_markdown(s).c_str());
    if (!opt.out_dir.empty()) {
      namespace fs = std::filesystem;
      fs::create_directories(opt.out_dir);
      const fs::path dir = fs::absolute(opt.out_dir);
      write_text(dir / "work_precision.json", bench_report::to_json(s).dump(1) + "\n");
      write_text(dir / "work_precision.csv", bench_report::to_csv(s));
      write_text(dir / "work_precision.md", bench_report::to_markdown(s));
      write_text(dir / "work_precision.dat", bench_report::work_precision_data(s));
      write_text(dir / "work_precision.gp", bench_report::work_precision_gnuplot(s));
      write_text(dir / "cost_growth.dat", bench_report::cost_growth_data(s));
      write_text(dir / "cost_growth.gp", bench_report::cost_growth_gnuplot(s));
      if (opt.render) {
        std::string cmd = "cd '";
        cmd.append(dir.string()).append("' && gnuplot work_precision.gp cost_growth.gp");
        if (std::system(cmd.c_str()) != 0) {
          std::fprintf(
              stderr,
              "fsq bench: gnuplot failed (is it installed?); the data and .gp are written\n");
          return 3;
        }
      }
      std::fprintf(
          stderr,
          "fsq bench: wrote %s/work_precision.{json,csv,md,png,svg}, cost_growth.{png,svg}\n",
          opt.out_dir.c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsq bench: %s\n", e.what());
    return 1;
  }
}

}  // namespace fsq_app
