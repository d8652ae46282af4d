// Google Benchmark of the flat-surface oracle at b = 3 and full accuracy (the goals:
// Gamma and gradGamma <= 1 us per point; std, B, S of quadratic fields <= 3 us; C and D <= 30 us
// after a set-up of <= 5 ms). Points sweep the layer 0 <= |y| <= delta. Times are reported,
// never asserted.
#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

#include "fsq/moments/flat_moments.hpp"
#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"

namespace {

fsq::Scene scene(const std::string& kernel, const nlohmann::json& quantities) {
  nlohmann::json k{{"type", kernel}, {"h", 0.05}};
  if (kernel == "gaussian") k["b"] = 3;
  nlohmann::json j{
      {"kernel", k},
      {"sweep", {{"x", 0.0}, {"y", {-0.1, 0.0}}, {"n", 64}}},  // inside the layer for every kernel
      {"p", "-y*(1 + x + y)"},
      {"u", {"x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"}}};
  if (!quantities.is_null()) j["quantities"] = quantities;  // null: every quantity
  return fsq::parse_scene(j);
}

void run(benchmark::State& state, const fsq::Scene& s) {
  const fsq::Oracle oracle(s);
  std::size_t i = 0;
  for (auto _ : state) {
    auto r = oracle.evaluate(s.point(i++ % s.point_count()));
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Gamma(benchmark::State& st) { run(st, scene("gaussian", {"Gamma"})); }
void BM_GradGammaVolume(benchmark::State& st) { run(st, scene("gaussian", {"gradGamma_volume"})); }
void BM_GradGammaSurface(benchmark::State& st) {
  run(st, scene("gaussian", {"gradGamma_surface"}));
}
void BM_GammaAndGradGamma(benchmark::State& st) {
  run(st, scene("gaussian", {"Gamma", "gradGamma"}));
}
void BM_GradpStdBS(benchmark::State& st) { run(st, scene("gaussian", {"gradp:std,B,S"})); }
void BM_DivuFullB(benchmark::State& st) { run(st, scene("gaussian", {"divu:full,B"})); }
void BM_GradpCD(benchmark::State& st) { run(st, scene("gaussian", {"gradp:C,D"})); }
void BM_DivuC(benchmark::State& st) { run(st, scene("gaussian", {"divu:C"})); }
void BM_Everything(benchmark::State& st) { run(st, scene("gaussian", nullptr)); }
void BM_EverythingWendland(benchmark::State& st) { run(st, scene("wendland_c2", nullptr)); }
void BM_EverythingCubicSpline(benchmark::State& st) { run(st, scene("cubic_spline", nullptr)); }

void BM_GammaTableSetup(benchmark::State& state) {
  const fsq::AnyKernel k = fsq::GaussianKernel(0.05, 3.0);
  for (auto _ : state) {
    fsq::FlatGammaTable t(k);
    benchmark::DoNotOptimize(t);
  }
}

// Where the time of BM_Gamma goes (the goal: Gamma at full accuracy <= 1 us): the moment
// computation alone (no scene, no result assembly), and the Gamma(x*) table lookup that the C and
// D forms use (accurate to its error(), ~1e-16, and a function of the depth only).
void BM_GammaMomentsOnly(benchmark::State& state) {
  const fsq::AnyKernel k = fsq::GaussianKernel(0.05, 3.0);
  std::size_t i = 0;
  for (auto _ : state) {
    const double depth = 0.15 * static_cast<double>(i++ % 64) / 63.0;
    auto m = fsq::flat_moments(k, depth, {0, -1, -1}, 1e-14);
    benchmark::DoNotOptimize(m);
  }
}
void BM_GammaTableLookup(benchmark::State& state) {
  const fsq::AnyKernel k = fsq::GaussianKernel(0.05, 3.0);
  const fsq::FlatGammaTable t(k);
  std::size_t i = 0;
  for (auto _ : state) {
    const double g = t.gamma(0.15 * static_cast<double>(i++ % 64) / 63.0);
    benchmark::DoNotOptimize(g);
  }
  state.counters["table_error"] = t.error();
}

BENCHMARK(BM_Gamma);
BENCHMARK(BM_GammaMomentsOnly);
BENCHMARK(BM_GammaTableLookup);
BENCHMARK(BM_GradGammaVolume);
BENCHMARK(BM_GradGammaSurface);
BENCHMARK(BM_GammaAndGradGamma);
BENCHMARK(BM_GradpStdBS);
BENCHMARK(BM_DivuFullB);
BENCHMARK(BM_GradpCD);
BENCHMARK(BM_DivuC);
BENCHMARK(BM_Everything);
BENCHMARK(BM_EverythingWendland);
BENCHMARK(BM_EverythingCubicSpline);
BENCHMARK(BM_GammaTableSetup)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
