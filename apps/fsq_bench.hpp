// `fsq bench`: the work-precision study. Time per evaluation against the true error
// (against the float128 reference reference_data/bench_gaussian_h1_b3.csv) of fsq and of the
// generic baselines of bench/baselines/, all in the same run, for Gamma, gradGamma, gradp B and
// C, div u full and C at d/h in {0, 0.5, 1, 2, 2.99} (Gaussian h = 1, b = 3, x0 = 0.3 h,
// quadratic fields), the same for a drop and a wave point (Gaussian h = 0.1,
// b = 3; reference_data/bench_curved_gaussian_h0.1_b3.csv; bench/baselines/study.hpp); then the
// cost growth of sweeps (figure quantities, C/D sharing one Gamma(x*) table, the set-up separately)
// with 1 and 2 OpenMP threads.
//
//   fsq bench --quick --json         CI smoke run (seconds): one setting per method, the baselines
//                                    at d/h 1 and 2.99 (flat) and 1 (drop, wave; fsq's wave C too)
//   fsq bench --out-dir plots        the full study: plots/work_precision.{json,csv,md,gp,png,svg}
//                                    and plots/cost_growth.{gp,png,svg}
// Without --json a summary table (markdown) goes to standard output; progress to standard error.
// Every row carries its "geometry" (flat, drop, wave); --geometries, --methods and --quantities
// select (--quantities also skips the cost growth); --merge DIR keeps an earlier run's other cells:
//   fsq bench --geometries wave --quantities gradp_C,divu_C --merge plots --out-dir plots
#pragma once

#include <string>
#include <vector>

namespace fsq_app {

struct BenchOptions {
  bool quick = false;
  bool json = false;
  bool render = true;   ///< run gnuplot when out_dir is given
  std::string out_dir;  ///< empty: write no files
  std::string reference = "reference_data/bench_gaussian_h1_b3.csv";
  /// The drop and wave reference; empty: bench_curved_gaussian_h0.1_b3.csv in the folder of
  /// `reference`.
  std::string curved_reference;
  std::vector<std::string> geometries;  ///< empty: flat, drop and wave
  std::vector<std::string> methods;     ///< empty: fsq and every baseline
  std::vector<std::string>
      quantities;  ///< empty: all six; otherwise only these, and no cost growth
  /// A folder of an earlier full run (its work_precision.csv and cost_growth.dat): its rows for the
  /// (geometry, method, quantity) cells this run does not measure are kept, and its sweeps when
  /// this run has none, so that a part of the study can be re-measured (empty: no merge).
  std::string merge;
};

/// 0 on success, 1 on bad input (missing reference, unknown method), 3 when gnuplot failed.
int run_bench(const BenchOptions& opt);

}  // namespace fsq_app
