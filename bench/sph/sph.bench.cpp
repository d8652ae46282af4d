// Pair interactions per second: the neighbour search with kernel evaluation (build_pairs), the
// force loop alone (formulation B,C with viscosity and delta-SPH), and a whole RK4 step, on a
// square block of 10^4 and 10^5 particles in a tank. Rates are per CPU second of the main
// thread: run with OMP_NUM_THREADS=1 for per-core figures (a busy machine then still measures
// the work, not the wait): OMP_NUM_THREADS=1 fsq_sph_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cmath>

#include "fsq/sph/solver.hpp"

namespace {

using namespace fsq::sph;

Scene block_scene(long n) {
  const double side = std::sqrt(double(n)), dx = 1.0 / side;
  nlohmann::json j = {{"dx", dx},
                      {"fluid",
                       {{"blocks", {{{"shape", "rectangle"}, {"min", {0, 0}}, {"max", {1, 1}}}}},
                        {"initial", {{"type", "hydrostatic"}}}}},
                      {"walls", {{"left", 0}, {"right", 2}, {"bottom", 0}}},
                      {"viscosity", {{"alpha", 0.02}}},
                      {"density_diffusion", {{"delta", 0.1}}}};
  return parse_scene(j);
}

void BM_EvaluateRates(benchmark::State& st) {
  Solver solver(block_scene(st.range(0)));
  std::int64_t pairs = 0;
  for (auto _ : st) {
    Evaluation ev = solver.evaluate(solver.state(), 0.0);
    pairs += ev.pairs;
    benchmark::DoNotOptimize(ev.rates.u.data());
  }
  st.counters["particles"] = double(solver.state().size());
  st.counters["pairs_per_s"] = benchmark::Counter(double(pairs), benchmark::Counter::kIsRate);
  st.counters["particle_evals_per_s"] = benchmark::Counter(
      double(st.iterations()) * double(solver.state().size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EvaluateRates)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_BuildPairs(benchmark::State& st) {
  Solver solver(block_scene(st.range(0)));
  const Cloud c = solver.cloud_now();
  const fsq::AnyKernel k = solver.scene().kernel();
  std::int64_t pairs = 0;
  for (auto _ : st) {
    PairList pl = build_pairs(c, k);
    pairs += pl.pairs();
    benchmark::DoNotOptimize(pl.F.data());
  }
  st.counters["pairs_per_s"] = benchmark::Counter(double(pairs), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BuildPairs)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_ForceLoop(benchmark::State& st) {
  Solver solver(block_scene(st.range(0)));
  const Cloud c = solver.cloud_now();
  const PairList pl = build_pairs(c, solver.scene().kernel());
  std::int64_t pairs = 0;
  for (auto _ : st) {
    Evaluation ev = solver.forces(pl, c, 0.0);
    pairs += pl.pairs();
    benchmark::DoNotOptimize(ev.rates.u.data());
  }
  st.counters["pairs_per_s"] = benchmark::Counter(double(pairs), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ForceLoop)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

/// One whole RK4 step (four right-hand sides and the CFL step): particle-steps per second.
void BM_Rk4Step(benchmark::State& st) {
  Solver solver(block_scene(st.range(0)));
  const std::int64_t pairs0 = solver.pair_interactions();
  for (auto _ : st) benchmark::DoNotOptimize(solver.step(1.0));
  st.counters["particle_steps_per_s"] = benchmark::Counter(
      double(st.iterations()) * double(solver.state().size()), benchmark::Counter::kIsRate);
  st.counters["pairs_per_s"] =
      benchmark::Counter(double(solver.pair_interactions() - pairs0), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Rk4Step)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
