// Google Benchmark of the work-precision study: fsq and every baseline of
// bench/baselines/ on the same integrals (Gaussian b = 3, quadratic fields;
// bench/baselines/study.hpp), each over its range of settings, at one depth d/h (default 1;
// FSQ_BENCH_DEPTH to change it: 0, 0.5, 1, 2, 2.99) on one geometry (FSQ_BENCH_GEOMETRY: flat
// (default; h = 1, x0 = 0.3 h), drop or wave (h = 0.1); the wave's C-form baselines capped:
// study::settings). Counters: `error` (the true error against the float128 reference,
// reference_data/bench_gaussian_h1_b3.csv or, curved, bench_curved_gaussian_h0.1_b3.csv, as in `fsq
// bench`) and `evaluations`. Names: <method>/<quantity>/<setting>; filter with --benchmark_filter.
// Times are reported, never asserted. `fsq bench` is the same study with all depths, the plot and
// the table.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "baselines.hpp"
#include "fsq/moments/gamma_table.hpp"
#include "fsq/numerics/format.hpp"
#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"
#include "reference.hpp"
#include "study.hpp"

namespace {

using fsq::bench::Quantity;

namespace study = fsq::bench::study;

std::string geometry_name() {
  const char* g = std::getenv("FSQ_BENCH_GEOMETRY");
  return g != nullptr ? g : "flat";
}

struct Setup {
  double d = 1.0;
  std::string geometry = geometry_name();
  fsq::FlatGammaTable table{study::kernel()};
  std::unique_ptr<fsq::GammaTable> drop_table =
      geometry == "drop" ? study::drop_gamma_table() : nullptr;
  fsq::bench::Reference reference{std::string(FSQ_SOURCE_DIR) +
                                  (geometry == "flat"
                                       ? "/reference_data/bench_gaussian_h1_b3.csv"
                                       : "/reference_data/bench_curved_gaussian_h0.1_b3.csv")};
  std::array<double, 2> point() const { return study::point(geometry, d); }
  fsq::bench::Problem problem(Quantity q) const {
    return geometry == "flat" ? study::problem(q, d, table)
                              : study::curved_problem(q, geometry, d, drop_table.get());
  }
};

const Setup& setup() {
  static const Setup s = [] {
    Setup v;
    if (const char* d = std::getenv("FSQ_BENCH_DEPTH")) v.d = std::atof(d);
    return v;
  }();
  return s;
}

void run_fsq(benchmark::State& state, Quantity q, double tol) {
  const Setup& s = setup();
  const auto x = s.point();
  const fsq::Scene scene =
      fsq::parse_scene(study::scene_json({x}, {study::scene_quantity(q)}, tol, s.geometry));
  const fsq::Oracle oracle(scene);
  fsq::PointResult r;
  for (auto _ : state) {
    r = oracle.evaluate(x);
    benchmark::DoNotOptimize(r);
  }
  double estimate = 0;
  const auto p = s.problem(q);
  state.counters["error"] = fsq::bench::true_error(study::fsq_value(r, q, &estimate),
                                                   s.reference.at(x, q), p.components(), p.scale());
  state.counters["evaluations"] = r.evaluations;
}

void run_baseline(benchmark::State& state, const fsq::bench::MethodInfo& m, Quantity q,
                  double setting) {
  const Setup& s = setup();
  const auto p = s.problem(q);
  if (m.prepare) m.prepare(p, setting);  // untimed, as in `fsq bench`
  fsq::bench::Estimate e;
  for (auto _ : state) {
    e = m.run(p, setting);
    benchmark::DoNotOptimize(e);
  }
  state.counters["error"] =
      fsq::bench::true_error(e.value, s.reference.at(s.point(), q), p.components(), p.scale());
  state.counters["evaluations"] = static_cast<double>(e.evaluations);
}

void register_all() {
  for (Quantity q : fsq::bench::kQuantities) {
    if (!study::has_quantity(setup().geometry, q)) continue;
    const std::string qn = fsq::bench::quantity_name(q);
    for (double tol : {1e-5, 1e-9, 1e-13})
      benchmark::RegisterBenchmark(("fsq/" + qn + "/" + fsq::format_number("%g", tol)).c_str(),
                                   [q, tol](benchmark::State& st) { run_fsq(st, q, tol); });
    for (const auto& m : fsq::bench::all_baselines()) {
      if (m.c_forms_only && !fsq::bench::needs_gamma_star(q)) continue;
      for (double setting : study::settings(m, setup().geometry, q, false))
        benchmark::RegisterBenchmark(
            (m.name + "/" + qn + "/" + fsq::format_number("%g", setting)).c_str(),
            [m, q, setting](benchmark::State& st) { run_baseline(st, m, q, setting); })
            ->Unit(benchmark::kMicrosecond);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
