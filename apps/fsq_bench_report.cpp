// Reports of `fsq bench`: JSON, CSV, the markdown summary and the gnuplot scripts.
//
// Summary statistics, per method, quantity and setting: the error is the worst over the depths
// (a method is as good as its worst point), the time the mean over the depths.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "fsq/numerics/format.hpp"
#include "fsq_bench_rows.hpp"

namespace fsq_app::bench_report {
namespace {

using fsq::format_number;

/// "1.2 us", "35 ms", ...
std::string duration(double s) {
  if (s < 1e-6) return format_number("%.3g", s * 1e9) + " ns";
  if (s < 1e-3) return format_number("%.3g", s * 1e6) + " us";
  if (s < 1.0) return format_number("%.3g", s * 1e3) + " ms";
  return format_number("%.3g", s) + " s";
}

const std::vector<std::string> kQuantityOrder = {"Gamma",   "gradGamma", "gradp_B",
                                                 "gradp_C", "divu_full", "divu_C"};

struct Point {  // one (method, quantity, setting) over the depths
  double setting = 0, worst_error = 0, mean_seconds = 0;
  int depths = 0;
  bool converged = true;
};

/// (method, quantity) -> points by setting, in the order run (loosest first).
std::map<std::pair<std::string, std::string>, std::vector<Point>> aggregate(const Study& s) {
  std::map<std::pair<std::string, std::string>, std::vector<Point>> out;
  for (const Row& r : s.rows) {
    auto& v = out[{r.method, r.quantity}];
    auto it =
        std::find_if(v.begin(), v.end(), [&](const Point& p) { return p.setting == r.setting; });
    if (it == v.end()) {
      v.push_back({r.setting, 0, 0, 0, true});
      it = v.end() - 1;
    }
    it->worst_error = std::max(it->worst_error, r.error);
    it->mean_seconds += r.seconds_per_eval;
    it->converged = it->converged && r.converged;
    ++it->depths;
  }
  for (auto& [k, v] : out)
    for (auto& p : v) p.mean_seconds /= p.depths;
  return out;
}

const Row* fastest_within(const Study& s, const std::string& method, const std::string& q, double d,
                          double target) {
  const Row* best = nullptr;
  for (const Row& r : s.rows)
    if (r.method == method && r.quantity == q && r.d_over_h == d && r.error <= target &&
        (!best || r.seconds_per_eval < best->seconds_per_eval))
      best = &r;
  return best;
}

/// Whether the method ran q at depth d (--quick runs the baselines at some depths only).
bool ran(const Study& s, const std::string& method, const std::string& q, double d) {
  for (const Row& r : s.rows)
    if (r.method == method && r.quantity == q && r.d_over_h == d) return true;
  return false;
}

double best_error(const Study& s, const std::string& method, const std::string& q, double d) {
  double e = 1e300;
  for (const Row& r : s.rows)
    if (r.method == method && r.quantity == q && r.d_over_h == d) e = std::min(e, r.error);
  return e;
}

/// | method | Gamma | ... | and the separator line.
void quantity_header(std::ostringstream& o) {
  o << "| method |";
  for (const auto& q : kQuantityOrder) o << ' ' << q << " |";
  o << "\n|---|";
  for (std::size_t i = 0; i < kQuantityOrder.size(); ++i) o << "---|";
  o << '\n';
}

}  // namespace

static bool has_wave_c(const Study& s) {
  return std::any_of(s.rows.begin(), s.rows.end(), [](const Row& r) {
    return r.geometry == "wave" && (r.quantity == "gradp_C" || r.quantity == "divu_C");
  });
}

nlohmann::json to_json(const Study& s) {
  using nlohmann::json;
  json j;
  j["what"] = "fsq work-precision study: time per evaluation against the true error";
  j["configuration"] = {
      {"kernel", "gaussian"},
      {"h", 1.0},
      {"b", 3.0},
      {"x0", 0.3},
      {"p", "-y*(1 + x + y)"},
      {"u", {"x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"}},
      {"surface", "flat"},
      {"curved",
       {{"h", 0.1},
        {"geometries",
         {"drop: disc centre (0.1, -0.2), R = 1, fluid inside, points "
          "on the ray at angle 0.7 at radius R - d",
          "wave: y = 0.04 sin(10 x + 0.3), fluid below, points at x = 0.2 "
          "a vertical distance d below it"}},
        {"reference", "reference_data/bench_curved_gaussian_h0.1_b3.csv (float128)"},
        {"quantities", has_wave_c(s)
                           ? "C forms on both (their baselines take Gamma(x*) from fsq: the disc "
                             "table on the drop, support_moments on the wave, where they are "
                             "capped: bench/baselines/study.hpp)"
                           : "C forms on the drop (their baselines take Gamma(x*) from fsq's disc "
                             "table), none on the wave (study::kWaveCForms off)"}}},
      {"error", "max_c |value_c - reference_c| / max(|reference|_inf, natural scale)"},
      {"reference", "reference_data/bench_gaussian_h1_b3.csv (float128)"}};
  j["quick"] = s.quick;
  j["machine"] = s.machine;
  j["rows"] = json::array();
  for (const Row& r : s.rows)
    j["rows"].push_back({{"method", r.method},
                         {"quantity", r.quantity},
                         {"geometry", r.geometry},
                         {"d_over_h", r.d_over_h},
                         {"setting_name", r.setting_name},
                         {"setting", r.setting},
                         {"error", r.error},
                         {"seconds_per_eval", r.seconds_per_eval},
                         {"error_estimate", r.error_estimate},
                         {"evaluations", r.evaluations},
                         {"converged", r.converged},
                         {"gamma_star", r.gamma_star}});
  j["scaling"] = json::array();
  for (const ScalingRow& r : s.scaling)
    j["scaling"].push_back({{"kind", r.kind},
                            {"points", r.points},
                            {"threads", r.threads},
                            {"setup_seconds", r.setup_seconds},
                            {"sweep_seconds", r.sweep_seconds}});
  j["setup"] = json::array();
  for (const SetupRow& r : s.setup)
    j["setup"].push_back({{"what", r.what}, {"seconds", r.seconds}});
  return j;
}

std::string to_csv(const Study& s) {
  std::ostringstream o;
  o << "# fsq bench" << (s.quick ? " --quick" : "") << ": work-precision rows (" << s.machine
    << ")\n";
  o << "geometry,method,quantity,d_over_h,setting_name,setting,error,seconds_per_eval,error_"
       "estimate,evaluations,converged,gamma_star\n";
  for (const Row& r : s.rows)
    o << r.geometry << ',' << r.method << ',' << r.quantity << ','
      << format_number("%.17g", r.d_over_h) << ',' << r.setting_name << ','
      << format_number("%.17g", r.setting) << ',' << format_number("%.6e", r.error) << ','
      << format_number("%.6e", r.seconds_per_eval) << ',' << format_number("%.3e", r.error_estimate)
      << ',' << r.evaluations << ',' << (r.converged ? 1 : 0) << ',' << r.gamma_star << '\n';
  return o.str();
}

std::vector<Row> rows_from_csv(const std::string& text, std::string* machine) {
  std::vector<Row> rows;
  std::istringstream in(text);
  std::string line;
  const std::string header_prefix = "# fsq bench";
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      const auto open = line.find('('), close = line.rfind(')');
      if (machine && line.rfind(header_prefix, 0) == 0 && open != std::string::npos && close > open)
        *machine = line.substr(open + 1, close - open - 1);
      continue;
    }
    if (line.rfind("geometry,", 0) == 0) continue;  // the column names
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string item; std::getline(fields, item, ',');) f.push_back(item);
    if (f.size() != 12)
      throw std::runtime_error("work-precision CSV: 12 fields expected in '" + line + "'");
    try {
      Row r;
      r.geometry = f[0];
      r.method = f[1];
      r.quantity = f[2];
      r.d_over_h = std::stod(f[3]);
      r.setting_name = f[4];
      r.setting = std::stod(f[5]);
      r.error = std::stod(f[6]);
      r.seconds_per_eval = std::stod(f[7]);
      r.error_estimate = std::stod(f[8]);
      r.evaluations = std::stol(f[9]);
      r.converged = f[10] == "1";
      r.gamma_star = f[11];
      rows.push_back(r);
    } catch (const std::logic_error&) {
      throw std::runtime_error("work-precision CSV: a number expected in '" + line + "'");
    }
  }
  return rows;
}

std::vector<ScalingRow> scaling_from_data(const std::string& text) {
  std::vector<ScalingRow> rows;
  std::istringstream in(text);
  std::string line, kind;
  int threads = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {  // "# figure 1 thread(s)" opens a block
      std::istringstream h(line.substr(1));
      std::string k;
      int t = 0;
      if ((h >> k >> t) && (k == "figure" || k == "CD")) kind = k, threads = t;
      continue;
    }
    std::istringstream v(line);
    ScalingRow r;
    if (kind.empty() || !(v >> r.points >> r.sweep_seconds >> r.setup_seconds))
      throw std::runtime_error("cost-growth data: malformed line '" + line + "'");
    r.kind = kind;
    r.threads = threads;
    rows.push_back(r);
  }
  return rows;
}

namespace {
/// The rows of one geometry.
Study only(const Study& all, const std::string& g) {
  Study s = all;
  s.rows.clear();
  for (const Row& r : all.rows)
    if (r.geometry == g) s.rows.push_back(r);
  return s;
}
}  // namespace

/// The quantities of the study present in s.
std::vector<std::string> quantities_in(const Study& s) {
  std::vector<std::string> out;
  for (const auto& q : kQuantityOrder)
    for (const Row& r : s.rows)
      if (r.quantity == q) {
        out.push_back(q);
        break;
      }
  return out;
}

/// The study's goals (docs/performance.md) as measured ratios of this run, met or not (s filtered
/// to one geometry).
void goal_statements(std::ostringstream& o, const Study& s,
                     const std::map<std::pair<std::string, std::string>, std::vector<Point>>& agg) {
  const auto qs = quantities_in(s);
  o << "\n**Goals, as measured in this run:**\n\n";
  // (a) Gamma at full accuracy <= 1 us
  double mean = 0, hi = 0, err = 0;
  int n = 0;
  for (const Row& r : s.rows)
    if (r.method == "fsq" && r.quantity == "Gamma" && r.setting == 1e-13) {
      mean += r.seconds_per_eval;
      hi = std::max(hi, r.seconds_per_eval);
      err = std::max(err, r.error);
      ++n;
    }
  if (n > 0)
    o << "- Gamma at full accuracy (tolerance 1e-13, worst error " << format_number("%.1e", err)
      << ") <= 1 us: mean " << duration(mean / n) << ", slowest depth " << duration(hi) << ": "
      << (hi <= 1e-6 ? "met at every depth"
                     : (mean / n <= 1e-6 ? "met on the mean, not at every depth" : "not met"))
      << ".\n";
  // (b) at equal accuracy 1e-10, fsq >= 1000x faster than hcubature on the same integral
  for (const std::string hc : {"hcubature_box", "hcubature_split"}) {
    if (std::find(s.methods.begin(), s.methods.end(), hc) == s.methods.end()) continue;
    o << "- At equal accuracy 1e-10, fsq >= 1000x faster than " << hc
      << " (smallest ratio over the depths):";
    std::vector<std::string> met, missed, unreached, not_run;
    for (const auto& q : qs) {
      double lo = 1e300, worst_best = 0;
      bool reached = true, compared = false;
      for (double d : s.depths) {
        const Row* f = fastest_within(s, "fsq", q, d, 1e-10);
        const Row* b = fastest_within(s, hc, q, d, 1e-10);
        if (!f || !ran(s, hc, q, d)) continue;
        if (!b) {
          reached = false;
          worst_best = std::max(worst_best, best_error(s, hc, q, d));
          continue;
        }
        lo = std::min(lo, b->seconds_per_eval / f->seconds_per_eval);
        compared = true;
      }
      // a quantity the baseline never ran on (hcubature_box skips the wave's C forms) is no ratio
      if (!reached)
        unreached.push_back(q + " (best " + format_number("%.0e", worst_best) + ")");
      else if (!compared)
        not_run.push_back(q);
      else if (lo >= 1000)
        met.push_back(q + " " + format_number("%.3g", lo) + "x");
      else
        missed.push_back(q + " " + format_number("%.3g", lo) + "x");
    }
    auto list = [&](const char* what, const std::vector<std::string>& v) {
      if (v.empty()) return;
      o << ' ' << what << ": ";
      for (std::size_t i = 0; i < v.size(); ++i) o << (i ? ", " : "") << v[i];
      o << ';';
    };
    list("met", met);
    list("not met", missed);
    list("not measurable, hcubature does not reach 1e-10 at some depth", unreached);
    list("not run", not_run);
    o << '\n';
  }
  // (c) fsq reaches <= 1e-13 where the baselines stall
  o << "- fsq reaches <= 1e-13 on";
  for (const auto& q : qs) {
    double e = 1e300;
    const auto it = agg.find({"fsq", q});
    if (it != agg.end())
      for (const Point& p : it->second) e = std::min(e, p.worst_error);
    o << ' ' << q << " (" << format_number("%.0e", e) << ")";
  }
  o << ". Where each baseline stalls: its best error over its settings (worst over the depths; a "
       "method stops at "
       "its tightest setting, or when an evaluation takes more than the budget; `*`: it reported "
       "not meeting its "
       "target there; `reaches`: it gets to 1e-13 too):\n";
  for (const auto& m : s.methods) {
    if (m == "fsq") continue;
    bool any = false;
    for (const auto& q : qs) any = any || agg.count({m, q});
    if (!any) continue;
    o << "  - " << m << ":";
    for (const auto& q : qs) {
      const auto it = agg.find({m, q});
      if (it == agg.end()) continue;
      const Point* best = &it->second.front();
      for (const Point& p : it->second)
        if (p.worst_error < best->worst_error) best = &p;
      o << ' ' << q << ' ' << (best->worst_error <= 1e-13 ? "reaches (" : "stalls at ")
        << format_number("%.0e", best->worst_error) << (best->worst_error <= 1e-13 ? ")" : "")
        << (best->converged ? "" : "*") << ';';
    }
    o << '\n';
  }
}

/// Sections 1-3 of the summary for the rows of one geometry (s already filtered).
void geometry_sections(std::ostringstream& o, const Study& s) {
  const auto agg = aggregate(s);
  // 1. where each method stalls
  o << "**Best error each method reached** (worst over the depths) and its time per evaluation; "
       "`*`: the method reported that it did not meet its target (stalled or hit its cap).\n\n";
  quantity_header(o);
  for (const auto& m : s.methods) {
    o << "| " << m << " |";
    for (const auto& q : kQuantityOrder) {
      const auto it = agg.find({m, q});
      if (it == agg.end()) {
        o << " - |";
        continue;
      }
      const Point* best = &it->second.front();
      for (const Point& p : it->second)
        if (p.worst_error < best->worst_error) best = &p;
      o << ' ' << format_number("%.1e", best->worst_error) << " in " << duration(best->mean_seconds)
        << (best->converged ? "" : "*") << " |";
    }
    o << '\n';
  }

  // 2. goal ratios at equal accuracy
  for (const double target : {1e-6, 1e-10}) {
    o << "\n**Time ratio at equal accuracy " << format_number("%.0e", target)
      << "**: the fastest setting of each method with error <= the target, divided by fsq's; "
         "minimum and maximum over the depths (`n/r`: never reached at some depth, with the best "
         "error reached).\n\n";
    quantity_header(o);
    for (const auto& m : s.methods) {
      if (m == "fsq") continue;
      o << "| " << m << " |";
      for (const auto& q : kQuantityOrder) {
        if (agg.find({m, q}) == agg.end()) {
          o << " - |";
          continue;
        }
        double lo = 1e300, hi = 0, worst_best = 0;
        bool reached = true;
        for (double d : s.depths) {
          if (!ran(s, m, q, d)) continue;
          const Row* f = fastest_within(s, "fsq", q, d, target);
          const Row* b = fastest_within(s, m, q, d, target);
          if (!b || !f) {
            reached = false;
            worst_best = std::max(worst_best, best_error(s, m, q, d));
            continue;
          }
          const double ratio = b->seconds_per_eval / f->seconds_per_eval;
          lo = std::min(lo, ratio);
          hi = std::max(hi, ratio);
        }
        if (reached && hi > 0)
          o << ' ' << format_number("%.3g", lo) << " - " << format_number("%.3g", hi) << " |";
        else
          o << " n/r (" << format_number("%.0e", worst_best) << ") |";
      }
      o << '\n';
    }
  }

  goal_statements(o, s, agg);

  // 3. fsq itself
  o << "\n**fsq at full accuracy** (its default tolerance 1e-13): worst true error over the "
       "depths, and time per "
       "evaluation (mean; min - max over the depths).\n\n| quantity | worst error | time per "
       "evaluation |\n|---|---|---|\n";
  for (const auto& q : kQuantityOrder) {
    double tight = 1e-13;
    bool has_default = false;
    for (const Row& r : s.rows)
      has_default = has_default || (r.method == "fsq" && r.quantity == q && r.setting == 1e-13);
    if (!has_default) tight = 1e300;
    if (!has_default)
      for (const Row& r : s.rows)
        if (r.method == "fsq" && r.quantity == q) tight = std::min(tight, r.setting);
    double err = 0, mean = 0, lo = 1e300, hi = 0;
    int n = 0;
    for (const Row& r : s.rows)
      if (r.method == "fsq" && r.quantity == q && r.setting == tight) {
        err = std::max(err, r.error);
        mean += r.seconds_per_eval;
        lo = std::min(lo, r.seconds_per_eval);
        hi = std::max(hi, r.seconds_per_eval);
        ++n;
      }
    if (n == 0) continue;
    o << "| " << q << " (tolerance " << format_number("%.0e", tight) << ") | "
      << format_number("%.1e", err) << " | " << duration(mean / n) << " (" << duration(lo) << " - "
      << duration(hi) << ") |\n";
  }

}  // geometry_sections

std::string to_markdown(const Study& all) {
  std::ostringstream o;
  o << "Command: `" << all.command << "` (" << all.machine << "). "
    << "Gaussian b = 3, quadratic fields, d/h in {";
  for (std::size_t i = 0; i < all.depths.size(); ++i)
    o << (i ? ", " : "") << format_number("%g", all.depths[i]);
  o << "}. Error: the largest component error over max(|reference|, natural scale), worst over the "
       "depths; "
       "time: per evaluation (thread CPU time), best of the repeats, mean over the depths. "
       "Geometries: "
       "**flat** (h = 1, x0 = 0.3 h, surface y = 0; reference "
       "reference_data/bench_gaussian_h1_b3.csv), "
       "**drop** (h = 0.1, delta = 0.3; disc centre (0.1, -0.2), R = 1, fluid inside; the point on "
       "the ray at angle 0.7 "
       "at radius R - d) and **wave** (h = 0.1; y = 0.04 sin(10 x + 0.3), fluid below; the point "
       "at x = 0.2, a vertical "
       "distance d below the wave), both against reference_data/bench_curved_gaussian_h0.1_b3.csv "
       "(float128, "
       "tools/reference/fsq_curved_reference --group bench). The drop has C forms (the reference's "
       "Gamma(x*) a float128 "
       "radial integral at every node; the baselines' Gamma(x*) fsq's disc table, not split at its "
       "kink circle "
       "|x* - c| = R - delta: the generic codes know no circles)"
    << (has_wave_c(all)
            ? ", and so has the wave (the reference's Gamma(x*) by erf vertical lines at every "
              "node, split on "
              "the offset curve where it is not smooth; the baselines' Gamma(x*) fsq's "
              "support_moments at "
              "~20-250 us a node, so their settings there are capped and hcubature_box and "
              "hcubature_split_nested skipped)"
            : ", the wave none in this run (study::kWaveCForms off)")
    << ". On the curved geometries "
       "hcubature_split is hcubature on the strip pieces of Omega* (each mapped to the unit "
       "square), the flat one's polar "
       "sectors being specific to the flat surface; the drop is cut into horizontal strips, the "
       "wave into vertical ones.\n";
  for (const auto& g : all.geometries) {
    const Study s = only(all, g);
    if (s.rows.empty()) continue;
    o << "\n## " << g << (g == "flat" ? " surface" : "") << "\n\n";
    geometry_sections(o, s);
  }
  const Study& s = all;

  // 4. cost growth
  if (!s.scaling.empty()) {
    o << "\n**Cost growth** (sweep at x = 0.3 h through |y| <= delta, tolerance 1e-13; `figure`: "
         "Gamma, gradGamma, "
         "<p>, gradp std/B/S, divu full/B/S; `CD`: gradp C/D and divu C/D sharing one Gamma(x*) "
         "table; the set-up, "
         "building the oracle and its table, is separate):\n\n"
         "| kind | points | set-up | sweep, 1 thread | per point | sweep, 2 threads | speed-up "
         "|\n|---|---|---|---|---|---|---|\n";
    for (const ScalingRow& r : s.scaling) {
      if (r.threads != 1) continue;
      const ScalingRow* two = nullptr;
      for (const ScalingRow& t : s.scaling)
        if (t.kind == r.kind && t.points == r.points && t.threads == 2) two = &t;
      o << "| " << r.kind << " | " << r.points << " | " << duration(r.setup_seconds) << " | "
        << duration(r.sweep_seconds) << " | "
        << duration(r.sweep_seconds / static_cast<double>(r.points)) << " | "
        << (two ? duration(two->sweep_seconds) : "-") << " | "
        << (two ? format_number("%.2f", r.sweep_seconds / two->sweep_seconds) : "-") << " |\n";
    }
  }
  for (const SetupRow& r : s.setup)
    o << "\nSet-up: " << r.what << ": " << duration(r.seconds) << ".\n";
  return o.str();
}

std::string work_precision_data(const Study& all) {
  // one gnuplot index block per (geometry, quantity, method): worst error, mean seconds, by setting
  std::ostringstream o;
  o << "# fsq bench: work-precision points (worst error over the depths, mean time); index = "
       "geometry x quantity x method\n";
  int block = 0;
  for (const auto& g : all.geometries) {
    const auto agg = aggregate(only(all, g));
    for (const auto& q : kQuantityOrder)
      for (const auto& m : all.methods) {
        o << "# block " << block++ << ": " << g << " " << q << " " << m << "\n";
        const auto it = agg.find({m, q});
        if (it != agg.end())
          for (const Point& p : it->second)
            o << format_number("%.6e", std::max(p.worst_error, 1e-17)) << ' '
              << format_number("%.6e", p.mean_seconds) << ' ' << format_number("%.6g", p.setting)
              << '\n';
        else
          o << "NaN NaN NaN\n";  // keeps the block (gnuplot skips the point)
        o << "\n\n";
      }
  }
  return o.str();
}

std::string work_precision_gnuplot(const Study& s) {
  std::ostringstream o;
  const std::vector<std::string> colours = {"#000000", "#1f77b4", "#2ca02c", "#17becf", "#ff7f0e",
                                            "#d62728", "#9467bd", "#8c564b", "#e377c2"};
  const std::size_t ng = std::max<std::size_t>(s.geometries.size(), 1), nq = kQuantityOrder.size();
  o << "# fsq bench: work-precision plot (run in the folder of work_precision.dat); rows: "
       "geometries, columns: quantities\n"
       "reset\n"
       "do for [fmt in 'png svg'] {\n"
       "  if (fmt eq 'png') { set terminal pngcairo size 2700,"
    << 480 * ng + 60
    << " enhanced font 'DejaVu Sans,12' }"
       " else { set terminal svg size 2700,"
    << 480 * ng + 60
    << " enhanced font 'DejaVu Sans,12' }\n"
       "  set output 'work_precision.'.fmt\n"
       "  set multiplot layout "
    << ng << "," << nq
    << " title 'Time per evaluation against the true error (worst over d/h = 0, 0.5, 1, 2, 2.99; "
       "Gaussian b = 3; rows: flat h = 1, drop and wave h = 0.1; errors < 1e-17 drawn at 1e-17)'\n"
       "  set logscale xy\n  set format x '10^{%L}'\n  set format y '10^{%L}'\n"
       "  set xlabel 'true error'\n  set ylabel 'seconds per evaluation'\n  set grid\n"
       "  set xrange [1e-17:10]\n  set yrange [1e-7:100]\n  set key top right font ',8'\n";
  const std::size_t nm = s.methods.size();
  for (std::size_t gi = 0; gi < s.geometries.size(); ++gi)
    for (std::size_t qi = 0; qi < nq; ++qi) {
      o << "  set title '" << s.geometries[gi] << ": " << kQuantityOrder[qi]
        << "' noenhanced\n  plot ";
      for (std::size_t mi = 0; mi < nm; ++mi) {
        o << (mi ? ", \\\n       " : "") << "'work_precision.dat' index "
          << (gi * nq + qi) * nm + mi << " using 1:2 with linespoints lw 2 pt " << (mi % 13) + 1
          << " lc rgb '" << colours[mi % colours.size()] << "' title '" << s.methods[mi]
          << "' noenhanced";
      }
      o << "\n";
    }
  o << "  unset multiplot\n  set output\n}\n";
  return o.str();
}

std::string cost_growth_data(const Study& s) {
  std::ostringstream o;
  o << "# fsq bench: cost growth; index 0..3 = figure 1 thread, figure 2 threads, CD 1 thread, CD "
       "2 threads\n"
       "# points sweep_seconds setup_seconds\n";
  for (const std::string kind : {"figure", "CD"})
    for (int threads : {1, 2}) {
      o << "# " << kind << " " << threads << " thread(s)\n";
      for (const ScalingRow& r : s.scaling)
        if (r.kind == kind && r.threads == threads)
          o << r.points << ' ' << format_number("%.6e", r.sweep_seconds) << ' '
            << format_number("%.6e", r.setup_seconds) << '\n';
      o << "\n\n";
    }
  return o.str();
}

std::string cost_growth_gnuplot(const Study&) {
  return "# fsq bench: cost growth of sweeps (run in the folder of cost_growth.dat)\n"
         "reset\n"
         "do for [fmt in 'png svg'] {\n"
         "  if (fmt eq 'png') { set terminal pngcairo size 900,650 enhanced font 'DejaVu Sans,12' }"
         " else { set terminal svg size 900,650 enhanced font 'DejaVu Sans,12' }\n"
         "  set output 'cost_growth.'.fmt\n"
         "  set title 'Sweep time against the number of points (tolerance 1e-13; set-up "
         "separate)'\n"
         "  set logscale xy\n  set format x '10^{%L}'\n  set format y '10^{%L}'\n  set grid\n"
         "  set xlabel 'points'\n  set ylabel 'seconds'\n  set key top left\n"
         "  plot 'cost_growth.dat' index 0 using 1:2 with linespoints lw 2 lc rgb '#1f77b4' title "
         "'figure quantities, 1 thread', \\\n"
         "       'cost_growth.dat' index 1 using 1:2 with linespoints lw 2 dt 2 lc rgb '#1f77b4' "
         "title 'figure quantities, 2 threads', \\\n"
         "       'cost_growth.dat' index 2 using 1:2 with linespoints lw 2 lc rgb '#d62728' title "
         "'C and D forms, 1 thread', \\\n"
         "       'cost_growth.dat' index 3 using 1:2 with linespoints lw 2 dt 2 lc rgb '#d62728' "
         "title 'C and D forms, 2 threads', \\\n"
         "       'cost_growth.dat' index 2 using 1:3 with lines lw 1 dt 3 lc rgb '#d62728' title "
         "'C/D set-up (oracle + Gamma(x*) table)', \\\n"
         "       'cost_growth.dat' index 0 using 1:3 with lines lw 1 dt 3 lc rgb '#1f77b4' title "
         "'figure set-up (oracle)'\n"
         "  set output\n}\n";
}

}  // namespace fsq_app::bench_report
