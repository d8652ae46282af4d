// The measurements of `fsq bench` (apps/fsq_bench.cpp) and their reports
// (apps/fsq_bench_report.cpp): JSON, CSV, the markdown summary (stall points, goal ratios) and the
// gnuplot scripts.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fsq_app::bench_report {

/// One (method, setting, quantity, depth) measurement.
struct Row {
  std::string method, quantity, setting_name, gamma_star;  ///< gamma_star: none / fsq_table / own
  std::string geometry = "flat";                           ///< flat / drop / wave
  double d_over_h = 0, setting = 0;
  double error = 0;             ///< true error: max_c |v_c - ref_c| / max(|ref|_inf, natural scale)
  double seconds_per_eval = 0;  ///< best of the repeats (the machine is shared: noise is upwards)
  double error_estimate = 0;
  long evaluations = 0;
  bool converged = true;
};

/// Time of a sweep of `points` points (cost growth).
struct ScalingRow {
  std::string kind;  ///< "figure" (no C/D) or "CD" (C and D forms, one Gamma(x*) table)
  long points = 0;
  int threads = 1;
  double setup_seconds = 0, sweep_seconds = 0;
};

struct SetupRow {
  std::string what;
  double seconds = 0;
};

struct Study {
  bool quick = false;
  std::vector<Row> rows;
  std::vector<ScalingRow> scaling;
  std::vector<SetupRow> setup;
  std::vector<std::string> methods;                   ///< in plotting order
  std::vector<double> depths;                         ///< d/h
  std::vector<std::string> geometries;                ///< flat, drop, wave (those run)
  std::string machine;                                ///< load average etc., for the record
  std::string command = "fsq bench --out-dir plots";  ///< how it was made, for the record
};

nlohmann::json to_json(const Study& s);
std::string to_csv(const Study& s);
/// The inverses, for `fsq bench --merge`: the rows of a to_csv() text (its header line's
/// machine note into *machine), and the sweeps of a cost_growth_data() text. Throw
/// std::runtime_error on a malformed line.
std::vector<Row> rows_from_csv(const std::string& text, std::string* machine);
std::vector<ScalingRow> scaling_from_data(const std::string& text);
/// The summary: where each method stalls, the goal ratios, the cost growth.
std::string to_markdown(const Study& s);
/// gnuplot script drawing work_precision.{png,svg} from work_precision.dat (written alongside).
std::string work_precision_data(const Study& s);
std::string work_precision_gnuplot(const Study& s);
std::string cost_growth_data(const Study& s);
std::string cost_growth_gnuplot(const Study& s);

}  // namespace fsq_app::bench_report
