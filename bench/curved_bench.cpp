// Google Benchmark of curved and composite surfaces against the flat surface in the same run
// (the goal: a curved or polygon point at full accuracy costs at most 5x a flat one). The
// same 64 points across the layer as flat_bench.cpp, relative to each surface: under a drop of
// radius 1, a cavity, a block's side and corner, and a steep wave (A k = 0.4). Times are
// reported, never asserted; compare the rows of one run (or count instructions with callgrind).
// Quantities: Gamma, gradGamma, gradp B, std+B+S, everything but C/D, and gradp C (its Gamma(x*)
// table built outside the timed loop; the polygon's C is its slow path, and the wave's the band
// integral with an adaptive Gamma(x*) a node: here delta A k^2 = 0.6, the sharp-crested bench
// wave (1.2) being in fsq_work_precision_bench, FSQ_BENCH_GEOMETRY=wave).
#include <benchmark/benchmark.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"

namespace {

using nlohmann::json;

/// 64 points from 0.001 to 0.149 below the surface point s0 along the inward normal n.
fsq::Scene scene(const json& surface, std::array<double, 2> s0, std::array<double, 2> n,
                 const json& quantities) {
  json j{{"kernel", {{"type", "gaussian"}, {"h", 0.05}, {"b", 3}}},
         {"surface", surface},
         {"sweep",
          {{"from", {s0[0] + 0.001 * n[0], s0[1] + 0.001 * n[1]}},
           {"to", {s0[0] + 0.149 * n[0], s0[1] + 0.149 * n[1]}},
           {"n", 64}}},
         {"p", "-y*(1 + x + y)"},
         {"u", {"x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"}},
         {"quantities", quantities}};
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

const json kAll = {"Gamma", "gradGamma",          "gradGamma_surface",
                   "p",     "gradp:full,std,B,S", "divu:raw,full,B,S,D"};
const double c = std::cos(0.7), s = std::sin(0.7);

const json flat = {{"type", "flat"}};
const json drop = {{"type", "disc"}, {"center", {0, 0}}, {"radius", 1}, {"fluid", "inside"}};
const json cavity = {{"type", "disc"}, {"center", {0, 0}}, {"radius", 1}, {"fluid", "outside"}};
const json block = {{"type", "polygon"}, {"vertices", {{-1, -1}, {1, -1}, {1, 0}, {-1, 0}}}};
const json wave = {{"type", "wave"}, {"amplitude", 0.04}, {"wavenumber", 10}, {"phase", 0.3}};
const double wave_y = 0.04 * std::sin(0.3);

#define FSQ_SURFACE_BENCHMARKS(Quantity, q)                                                        \
  void BM_##Quantity##_Flat(benchmark::State& st) { run(st, scene(flat, {0.01, 0}, {0, -1}, q)); } \
  void BM_##Quantity##_Drop(benchmark::State& st) { run(st, scene(drop, {c, s}, {-c, -s}, q)); }   \
  void BM_##Quantity##_Cavity(benchmark::State& st) { run(st, scene(cavity, {c, s}, {c, s}, q)); } \
  void BM_##Quantity##_BlockSide(benchmark::State& st) {                                           \
    run(st, scene(block, {0.01, 0}, {0, -1}, q));                                                  \
  }                                                                                                \
  void BM_##Quantity##_BlockCorner(benchmark::State& st) {                                         \
    run(st, scene(block, {1, 0}, {-M_SQRT1_2, -M_SQRT1_2}, q));                                    \
  }                                                                                                \
  void BM_##Quantity##_Wave(benchmark::State& st) {                                                \
    run(st, scene(wave, {0, wave_y}, {0, -1}, q));                                                 \
  }                                                                                                \
  BENCHMARK(BM_##Quantity##_Flat);                                                                 \
  BENCHMARK(BM_##Quantity##_Drop);                                                                 \
  BENCHMARK(BM_##Quantity##_Cavity);                                                               \
  BENCHMARK(BM_##Quantity##_BlockSide);                                                            \
  BENCHMARK(BM_##Quantity##_BlockCorner);                                                          \
  BENCHMARK(BM_##Quantity##_Wave);

FSQ_SURFACE_BENCHMARKS(Gamma, json({"Gamma"}))
FSQ_SURFACE_BENCHMARKS(GradGamma, json({"gradGamma_volume"}))
FSQ_SURFACE_BENCHMARKS(GradpB, json({"gradp:B"}))
FSQ_SURFACE_BENCHMARKS(GradpStdBS, json({"gradp:std,B,S"}))
FSQ_SURFACE_BENCHMARKS(Everything, kAll)

// gradp C (eq. 39) on every surface
const json kGradpC = json({"gradp:C"});
void BM_GradpC_Flat(benchmark::State& st) { run(st, scene(flat, {0.01, 0}, {0, -1}, kGradpC)); }
void BM_GradpC_Drop(benchmark::State& st) { run(st, scene(drop, {c, s}, {-c, -s}, kGradpC)); }
void BM_GradpC_Cavity(benchmark::State& st) { run(st, scene(cavity, {c, s}, {c, s}, kGradpC)); }
void BM_GradpC_BlockSide(benchmark::State& st) {
  run(st, scene(block, {0.01, 0}, {0, -1}, kGradpC));
}
void BM_GradpC_BlockCorner(benchmark::State& st) {
  run(st, scene(block, {1, 0}, {-M_SQRT1_2, -M_SQRT1_2}, kGradpC));
}
BENCHMARK(BM_GradpC_Flat);
BENCHMARK(BM_GradpC_Drop);
BENCHMARK(BM_GradpC_Cavity);
BENCHMARK(BM_GradpC_BlockSide)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GradpC_BlockCorner)->Unit(benchmark::kMillisecond);
void BM_GradpC_Wave(benchmark::State& st) { run(st, scene(wave, {0, wave_y}, {0, -1}, kGradpC)); }
BENCHMARK(BM_GradpC_Wave)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
