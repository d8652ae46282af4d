// fsq-sph-validate: the validation runs of fsq-sph at documented (bigger than CI) sizes, the data
// of the plots plots/sph_*.gp and the Table II drift file (docs/solver.md).
//   fsq-sph-validate table2 [--dx 0.1] [--out reference_data/sph]
//       -> table2_drift.{md,csv,json}: drifts of linear and angular momentum and energy on the
//          elliptical drop for the nine pairs of Table II, beside the table's columns
//   fsq-sph-validate forced-sway [--dx 0.025] [--ratio 0.7] [--amplitude 0.005] [--periods 6]
//                                [--from-rest] [--c0 C] [--csv FILE]
//       -> the forced response at the wall against linear theory (printed)
//   fsq-sph-validate data [--out reference_data/sph] [--case NAME]...
//       -> the CSVs of the plots (hydrostatic, elliptical drop, standing wave, forced sway, dam
//          break, sloshing burst); scenes/sph/plots.sh runs this and gnuplot
// Run from the repository root (scenes are read from scenes/sph/, or --scenes DIR).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>

#include "fsq/numerics/format.hpp"
#include "fsq/sph/elliptical_drop.hpp"
#include "fsq/sph/linear_sloshing.hpp"
#include "fsq/sph/validation.hpp"

namespace {

using namespace fsq::sph;
using json = nlohmann::json;

std::string scenes_dir = "scenes/sph";

Scene scene(const std::string& file, const json& patch) {
  return scene_file(scenes_dir + "/" + file, patch);
}

std::ofstream open_csv(const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
  out.precision(10);
  std::fprintf(stderr, "fsq-sph-validate: writing %s\n", path.string().c_str());
  return out;
}

// ---- forced sway
// ---------------------------------------------------------------------------------

/// The forced-sway scene: the 1 x 0.5 m tank of sloshing.json swayed continuously at
/// ratio * omega_1, started on the linear steady state (or from rest), periods forcing periods.
Scene sway_scene(double dx, double ratio, double X, double periods, bool from_rest, double c0 = 0) {
  const double w1 = RectangularTank{1.0, 0.5, 9.81}.omega(1), w = ratio * w1;
  json patch = {{"dx", dx},
                {"fluid", {{"initial", {{"type", from_rest ? "hydrostatic" : "forced_sway"}}}}},
                {"tank_motion", {{"amplitude", X}, {"omega", w}}},
                {"time", {{"end", periods * 2 * std::numbers::pi / w}}},
                {"output", {{"probes", json::array()}}}};
  if (c0 > 0) patch["fluid"]["eos"] = {{"c0", c0}};
  return scene("sloshing.json", patch);
}

/// t, then SPH and linear steady state of: mode-1 and mode-3 amplitudes, wall particle, wall
/// force; the first step at or after every multiple of 5 ms (the fits use every step).
void write_sway_csv(const std::string& path, const ForcedSwayResult& r) {
  auto out = open_csv(path);
  out << "t,mode1_sph,mode1_linear,mode3_sph,mode3_linear,wall_sph,wall_linear,force_sph,"
         "force_linear\n";
  const double every = 0.005;
  double next = 0;
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    if (r.t[k] < next) continue;
    while (next <= r.t[k]) next += every;
    const double t = r.t[k], sn = std::sin(r.omega * t);
    out << t << ',' << r.p1[k] << ',' << r.mode1.theory * sn << ',' << r.p3[k] << ','
        << r.mode3.theory * sn << ',' << r.zeta_wall[k] << ',' << r.wall.theory * sn << ','
        << r.recording.series[k].wall_fx << ',' << r.force.theory * sn << '\n';
  }
}

void print_response(const char* name, const Response& r, const char* unit) {
  std::printf(
      "  %-18s SPH %+.6e sin %+.2e cos, linear %+.6e sin %s (error %+.3e); free part "
      "%.2e at %.4f rad/s\n",
      name, r.s, r.c, r.theory, unit, r.error(), r.free, r.free_omega);
}

void print_sway(const Scene& sc, const ForcedSwayResult& r) {
  std::printf("forced sway dx = %g, omega = %.4f omega_1 = %.5f rad/s, X = %g m:\n", sc.dx,
              r.omega / r.omega1, r.omega, r.X);
  print_response("mode 1 amplitude", r.mode1, "m");
  print_response("mode 3 amplitude", r.mode3, "m");
  print_response("wall elevation", r.wall, "m");
  print_response("wall force", r.force, "N/m");
  std::printf(
      "  wall force minus its rigid part rho L H X w^2 = %.4e N/m: SPH %+.6e, linear "
      "%+.6e, error %+.3e\n",
      r.force_rigid, r.force.s - r.force_rigid, r.force.theory - r.force_rigid,
      r.sloshing_force_error());
}

int forced_sway_command(double dx, double ratio, double X, double periods, bool from_rest,
                        double c0, const std::string& csv) {
  const Scene sc = sway_scene(dx, ratio, X, periods, from_rest, c0);
  const double T = 2 * std::numbers::pi / sc.tank.omega;
  const ForcedSwayResult r = forced_sway(sc, from_rest ? 0.0 : T);
  if (r.recording.failure) {
    std::fprintf(stderr, "fsq-sph-validate: run stopped: %s\n", r.recording.failure->c_str());
    return 3;
  }
  print_sway(sc, r);
  if (!csv.empty()) write_sway_csv(csv, r);
  return 0;
}

// ---- Table II
// ------------------------------------------------------------------------------------

struct Table2Entry {
  const TableIIRow* row;
  Drift d, half;  ///< at the scene's cfl (0.5) and at half of it
  DriftVerdict verdict;
};

using fsq::format_number;
constexpr const char* kSci = "%.2e";  // a drift, a time or a spacing: three significant digits

std::string status(const Drift& d) {
  std::string s = d.failure ? "blew up at t = " : "ran to t = ";
  return s.append(format_number(kSci, d.t)).append(" s");
}

const char* yes_no(bool b) { return b ? "Yes" : "No"; }

void write_table2(const std::vector<Table2Entry>& rows, double dx, const Scene& sc,
                  const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::string setup = "elliptical drop (scenes/sph/elliptical_drop.json): R = 1, A0 = 100 1/s, ";
  setup.append("c0 = 1400, dx = ").append(format_number(kSci, dx)).append(" (");
  setup.append(std::to_string(rows.back().d.particles));
  setup.append(" particles), positions jittered by 0.1 dx, alpha = 0, RK4, t_end = ");
  setup.append(format_number(kSci, sc.t_end)).append(" s, cfl 0.5 and 0.25");
  {
    auto md = open_csv(dir / "table2_drift.md");
    md << "# Table II on the elliptical drop: drifts of the invariants (fsq-sph)\n\n"
       << "Written by `fsq-sph-validate table2 --dx " << dx << " --out " << dir.string()
       << "` (lib/sph/README.md).\n"
       << "Setup: " << setup << ".\n"
       << "Drifts over the run, relative to sum m|u|, sum m|x||u| (t = 0) and E(0); "
       << "\"dt/2\": the same run at cfl 0.25.\n\n"
       << "| div | grad | paper: consistent | paper: PVW | paper: momenta | paper: no surface "
          "terms | fsq-sph | run | d momentum | d angular | d angular (dt/2) | d energy | "
          "d energy (dt/2) | measured: momenta conserved | measured: energy conserved |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Table2Entry& e : rows) {
      const TableIIRow& r = *e.row;
      md << "| " << r.div << " | " << r.grad << " | " << r.consistent << " | " << r.pvw << " | "
         << r.momenta << " | " << r.no_surface_terms << " | ";
      if (!r.pair) {
        md << "refused (needs the free-surface integral) | - | - | - | - | - | - | - | - |\n";
        continue;
      }
      md << '`' << r.pair << "` | " << status(e.d) << " | " << format_number(kSci, e.d.momentum)
         << " | " << format_number(kSci, e.d.angular) << " | "
         << format_number(kSci, e.half.angular) << " | " << format_number(kSci, e.d.energy) << " | "
         << format_number(kSci, e.half.energy) << " | " << yes_no(e.verdict.momenta) << " | "
         << yes_no(e.verdict.energy) << " |\n";
    }
    md << "\nVerdicts (fsq::sph::drift_verdict): momenta conserved = linear momentum below 1e-13 "
          "(round-off) and angular momentum below 1e-8 falling at least 2x with dt/2 (the RK4 "
          "error of a quadratic invariant); energy conserved = |d energy| below 1e-4 falling at "
          "least 4x with dt/2 (the time integrator's error only). A run that blows up conserves "
          "nothing. The paper's \"momenta\" column is to be compared with the measured momenta "
          "verdict, its PVW column with the measured energy verdict (a discrete PVW pair "
          "conserves energy in the semi-discrete system).\n";
  }
  {
    auto csv = open_csv(dir / "table2_drift.csv");
    csv << "div,grad,paper_consistent,paper_pvw,paper_momenta,paper_no_surface_terms,pair,"
           "blew_up,t_reached,d_momentum,d_angular,d_angular_half_dt,d_energy,d_energy_half_dt,"
           "measured_momenta,measured_energy\n";
    for (const Table2Entry& e : rows) {
      const TableIIRow& r = *e.row;
      csv << r.div << ',' << r.grad << ',' << r.consistent << ',' << r.pvw << ',' << r.momenta
          << ',' << r.no_surface_terms << ',';
      if (!r.pair) {
        csv << "refused,,,,,,,,,\n";
        continue;
      }
      csv << '"' << r.pair << "\"," << (e.d.failure ? 1 : 0) << ',' << e.d.t << ',' << e.d.momentum
          << ',' << e.d.angular << ',' << e.half.angular << ',' << e.d.energy << ','
          << e.half.energy << ',' << yes_no(e.verdict.momenta) << ',' << yes_no(e.verdict.energy)
          << '\n';
    }
  }
  json j = {{"setup", setup}, {"rows", json::array()}};
  for (const Table2Entry& e : rows) {
    const TableIIRow& r = *e.row;
    json row = {{"div", r.div},
                {"grad", r.grad},
                {"paper",
                 {{"consistent", r.consistent},
                  {"pvw", r.pvw},
                  {"momenta", r.momenta},
                  {"no_surface_terms", r.no_surface_terms}}}};
    if (!r.pair) {
      row["pair"] = nullptr;
      row["refused"] = "needs the free-surface integral";
    } else {
      auto drift = [](const Drift& d) {
        return json{
            {"momentum", d.momentum}, {"angular", d.angular},
            {"energy", d.energy},     {"t_reached", d.t},
            {"steps", d.steps},       {"failure", d.failure ? json(*d.failure) : json(nullptr)}};
      };
      row["pair"] = r.pair;
      row["drift"] = drift(e.d);
      row["drift_half_dt"] = drift(e.half);
      row["measured"] = {{"momenta", yes_no(e.verdict.momenta)},
                         {"energy", yes_no(e.verdict.energy)}};
    }
    j["rows"].push_back(row);
  }
  auto out = open_csv(dir / "table2_drift.json");
  out << j.dump(2) << '\n';
}

int table2_command(double dx, const std::string& out) {
  std::vector<Table2Entry> rows;
  Scene base;
  for (const TableIIRow& r : table_ii()) {
    Table2Entry e{&r, {}, {}, {}};
    if (r.pair) {
      const Scene sc = scene("elliptical_drop.json", {{"dx", dx}, {"formulation", r.pair}});
      base = sc;
      Scene half = sc;
      half.cfl = sc.cfl / 2;
      e.d = drop_drift(sc);
      e.half = drop_drift(half);
      e.verdict = drift_verdict(e.d, e.half);
      std::printf(
          "%-6s momentum %.2e angular %.2e (dt/2 %.2e) energy %+.2e (dt/2 %+.2e)  %s  "
          "measured: momenta %s energy %s | Table II: momenta %s PVW %s\n",
          r.pair, e.d.momentum, e.d.angular, e.half.angular, e.d.energy, e.half.energy,
          status(e.d).c_str(), yes_no(e.verdict.momenta), yes_no(e.verdict.energy), r.momenta,
          r.pvw);
    }
    rows.push_back(e);
  }
  write_table2(rows, dx, base, out);
  return 0;
}

// ---- plot data
// -----------------------------------------------------------------------------------

/// Columns sampled on a common time grid, written as one CSV.
struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
  void add(const std::string& name, std::vector<double> c) {
    names.push_back(name);
    cols.push_back(std::move(c));
  }
  void write(const std::filesystem::path& path) const {
    auto out = open_csv(path);
    for (std::size_t c = 0; c < names.size(); ++c) out << (c ? "," : "") << names[c];
    out << '\n';
    std::size_t rows = 0;
    for (const auto& c : cols) rows = std::max(rows, c.size());
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t c = 0; c < cols.size(); ++c) {
        if (c) out << ',';
        if (r < cols[c].size())
          out << cols[c][r];
        else
          out << "NaN";
      }
      out << '\n';
    }
  }
};

void require_ok(const Recording& r, const std::string& what) {
  if (r.failure) throw std::runtime_error(what + ": run stopped: " + *r.failure);
}

/// Hydrostatic 1 x 1 m tank (the test's) at H/20 and H/40 for 2 s: the pressure of every particle
/// at the end against rho g (H - y) (H/40), and the spurious speed over time (both).
void data_hydrostatic(const std::filesystem::path& dir) {
  Table series;
  for (double dx : {0.05, 0.025}) {
    const Scene sc = scene(
        "hydrostatic.json",
        {{"dx", dx},
         {"walls", {{"right", 1.0}}},
         {"fluid", {{"blocks", {{{"shape", "rectangle"}, {"min", {0, 0}}, {"max", {1, 1}}}}}}},
         {"output", {{"probes", json::array()}}}});
    const HydrostaticResult r = hydrostatic(sc, 0.01);
    require_ok(r.recording, "hydrostatic");
    std::printf(
        "hydrostatic dx = %g: rms |p - rho g (H - y)| / (rho g H) = %.3e, max|u| / sqrt(gH) "
        "= %.3e, bottom force / weight = %.5f\n",
        dx, r.rms_pressure_error, r.spurious_speed, r.bottom_force);
    if (series.names.empty()) series.add("t", r.recording.column(&Diagnostics::t));
    std::vector<double> speed = r.recording.column(&Diagnostics::max_speed);
    for (double& v : speed) v /= std::sqrt(9.81 * r.H);
    series.add("speed_" + std::string(dx == 0.05 ? "h20" : "h40"), speed);
    if (dx == 0.025) {
      auto out = open_csv(dir / "hydrostatic_pressure.csv");
      out << "x,y,depth,p,p_hydrostatic\n";
      const Cloud& c = r.final_cloud;
      for (Eigen::Index i = 0; i < c.n_fluid; ++i)
        out << c.x[i] << ',' << c.y[i] << ',' << r.H - c.y[i] << ',' << c.p[i] << ','
            << sc.eos.rho0 * 9.81 * (r.H - c.y[i]) << '\n';
    }
  }
  series.write(dir / "hydrostatic_series.csv");
}

/// Elliptical drop: semi-axes every 0.0002 s for dx = 0.1, 0.05, 0.025 at h/dx = 1.33 and 2.
void data_drop(const std::filesystem::path& dir) {
  std::vector<double> times;
  for (int k = 1; k <= 38; ++k) times.push_back(0.0002 * k);
  Table t;
  std::vector<double> tt{0}, a{1}, b{1};
  for (double x : times) {
    tt.push_back(x);
    a.push_back(elliptical_drop(100, x).a);
    b.push_back(1 / a.back());
  }
  t.add("t", tt);
  t.add("a_ode", a);
  t.add("b_ode", b);
  for (double hdx : {1.33, 2.0})
    for (double dx : {0.1, 0.05, 0.025}) {
      const Scene sc =
          scene("elliptical_drop.json", {{"dx", dx}, {"kernel", {{"h_over_dx", hdx}}}});
      const DropHistory h = drop_history(sc, times);
      if (h.failure) throw std::runtime_error("elliptical drop: " + *h.failure);
      std::printf(
          "elliptical drop dx = %g h/dx = %g (%ld particles): a = %.6f (ODE %.6f), "
          "b = %.6f, error %.3e at t = %.4f s\n",
          dx, hdx, h.particles, h.a.back(), h.a_ode.back(), h.b.back(), h.error, h.t.back());
      char name[48];
      std::snprintf(name, sizeof name, "h%g_dx%g", hdx, dx);
      std::vector<double> sa{1}, sb{1};
      sa.insert(sa.end(), h.a.begin(), h.a.end());
      sb.insert(sb.end(), h.b.begin(), h.b.end());
      t.add(std::string("a_").append(name), sa);
      t.add(std::string("b_").append(name), sb);
    }
  t.write(dir / "elliptical_drop.csv");
}

/// Standing wave, mode 1 of the 1 x 0.5 m tank, 1 cm: wall elevation at H/10 and H/20 over 3 s.
void data_standing_wave(const std::filesystem::path& dir) {
  Table t;
  for (double dx : {0.05, 0.025}) {
    Solver s(scene("standing_wave.json", {{"dx", dx}}));
    const Recording r = run_recorded(s, 3.0, 0.005);
    require_ok(r, "standing wave");
    const double T = standing_wave_period(r);
    std::printf("standing wave dx = %g: period %.5f s (linear %.5f s, error %+.3e)\n", dx, T,
                2 * std::numbers::pi / RectangularTank{1.0, 0.5, 9.81}.omega(1),
                T * RectangularTank{1.0, 0.5, 9.81}.omega(1) / (2 * std::numbers::pi) - 1);
    if (t.names.empty()) t.add("t", r.column(&Diagnostics::t));
    std::vector<double> eta = r.column(&Diagnostics::eta_left);
    for (double& e : eta) e -= 0.5;
    t.add(dx == 0.05 ? "eta_h10" : "eta_h20", eta);
  }
  t.write(dir / "standing_wave.csv");
}

/// Forced sway at H/20: the time series at 0.7 and 1.3 omega_1, and the response at several
/// frequencies with the linear response curve.
void data_forced_sway(const std::filesystem::path& dir) {
  const RectangularTank tank{1.0, 0.5, 9.81};
  const double X = 0.005, w1 = tank.omega(1);
  auto points = open_csv(dir / "forced_sway_points.csv");
  points << "ratio,dx,mode1_sph,mode1_linear,mode3_sph,mode3_linear,wall_sph,wall_linear,"
            "force_sph,force_linear\n";
  for (double ratio : {0.5, 0.7, 1.3, 1.6}) {
    const Scene sc = sway_scene(0.025, ratio, X, ratio < 1 ? 4 : 6, false);
    const ForcedSwayResult r = forced_sway(sc, 2 * std::numbers::pi / sc.tank.omega);
    require_ok(r.recording, "forced sway");
    print_sway(sc, r);
    char name[40];
    std::snprintf(name, sizeof name, "forced_sway_%g.csv", ratio);
    write_sway_csv((dir / name).string(), r);
    points << ratio << ',' << sc.dx << ',' << r.mode1.s << ',' << r.mode1.theory << ',' << r.mode3.s
           << ',' << r.mode3.theory << ',' << r.wall.s << ',' << r.wall.theory << ',' << r.force.s
           << ',' << r.force.theory << '\n';
  }
  auto curve = open_csv(dir / "forced_sway_response.csv");
  curve << "ratio,mode1_over_X,eta_wall_over_X,force_over_rho_L_H_X_w1sq\n";
  for (int k = 1; k <= 440; ++k) {
    const double ratio = 0.005 * k;
    if (std::abs(ratio - 1) < 0.004 || std::abs(ratio * w1 - tank.omega(3)) < 0.004 * w1) continue;
    const LinearSway s(tank, X, ratio * w1);
    curve << ratio << ',' << s.modal_amplitude(1) / X << ',' << s.eta_amplitude(0) / X << ','
          << s.force_amplitude(1000) / (1000 * tank.L * tank.H * X * w1 * w1) << '\n';
  }
}

/// Dam break at dx = a/20 to t = 0.8 s: the front Z = x_front / a against T = t sqrt(2 g / a).
void data_dam_break(const std::filesystem::path& dir) {
  Solver s(scene("dam_break.json", {{"output", {{"probes", json::array()}}}}));
  const Recording r = run_recorded(s, 0.8, 0.005);
  require_ok(r, "dam break");
  auto out = open_csv(dir / "dam_break.csv");
  out << "t,T,Z\n";
  for (const Diagnostics& d : r.series)
    out << d.t << ',' << d.t * std::sqrt(2 * 9.81) << ',' << d.x_front << '\n';
}

/// Free sloshing after a burst (scenes/sph/sloshing_burst.json, H/20, 6 s): wall elevation.
void data_sloshing_burst(const std::filesystem::path& dir) {
  Solver s(scene("sloshing_burst.json", json::object()));
  const Recording r = run_recorded(s, s.scene().t_end, 0.01);
  require_ok(r, "sloshing burst");
  std::vector<double> t, eta;
  for (const Diagnostics& d : r.series)
    if (d.t > s.scene().tank.duration + 0.02 && d.t < 3.7)
      t.push_back(d.t), eta.push_back(d.eta_left);
  const double w = fitted_frequency(t, eta, 0.7 * 5.31655, 1.3 * 5.31655);
  std::printf(
      "sloshing burst dx = %g: wall elevation frequency over %.2f..%.2f s %.5f rad/s "
      "(omega_1 = %.5f, error %+.3e)\n",
      s.scene().dx, t.front(), t.back(), w, RectangularTank{1.0, 0.5, 9.81}.omega(1),
      w / RectangularTank{1.0, 0.5, 9.81}.omega(1) - 1);
  auto out = open_csv(dir / "sloshing_burst.csv");
  out << "t,eta_left\n";
  for (const Diagnostics& d : r.series) out << d.t << ',' << d.eta_left << '\n';
}

int data_command(const std::filesystem::path& dir, std::vector<std::string> cases) {
  std::filesystem::create_directories(dir);
  const std::vector<std::pair<std::string, void (*)(const std::filesystem::path&)>> all = {
      {"hydrostatic", data_hydrostatic},     {"drop", data_drop},
      {"standing_wave", data_standing_wave}, {"forced_sway", data_forced_sway},
      {"dam_break", data_dam_break},         {"sloshing_burst", data_sloshing_burst}};
  if (cases.empty())
    for (const auto& c : all) cases.push_back(c.first);
  for (const std::string& name : cases) {
    auto it = std::find_if(all.begin(), all.end(), [&](const auto& c) { return c.first == name; });
    if (it == all.end()) throw std::invalid_argument("unknown case '" + name + "'");
    it->second(dir);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // results appear as they are measured
  CLI::App app{"fsq-sph-validate: validation runs, plot data and the Table II drift file"};
  app.add_option("--scenes", scenes_dir, "directory of the sph scenes")->capture_default_str();
  app.require_subcommand(1);

  auto* sway = app.add_subcommand("forced-sway", "forced response against linear theory");
  double dx = 0.025, ratio = 0.7, X = 0.005, periods = 6;
  bool from_rest = false;
  std::string csv;
  sway->add_option("--dx", dx, "particle spacing (H = 0.5 m)")->capture_default_str();
  sway->add_option("--ratio", ratio, "forcing frequency / omega_1")->capture_default_str();
  sway->add_option("--amplitude", X, "sway amplitude X (m)")->capture_default_str();
  sway->add_option("--periods", periods, "forcing periods to run")->capture_default_str();
  sway->add_flag("--from-rest", from_rest, "start from rest instead of the linear steady state");
  sway->add_option("--csv", csv, "write the SPH and linear time series to this file");
  double c0 = 0;
  sway->add_option("--c0", c0, "speed of sound (default the scene's, 10 sqrt(g H) = 22.1 m/s)");

  auto* table2 = app.add_subcommand("table2", "Table II drift table on the elliptical drop");
  double t2_dx = 0.1;
  std::string t2_out = "reference_data/sph";
  table2->add_option("--dx", t2_dx, "particle spacing of the drop (R = 1)")->capture_default_str();
  table2->add_option("--out", t2_out, "directory for table2_drift.{md,csv,json}")
      ->capture_default_str();

  auto* data = app.add_subcommand("data", "the CSVs of the plots plots/sph_*.gp");
  std::string data_out = "reference_data/sph";
  std::vector<std::string> cases;
  data->add_option("--out", data_out, "directory of the CSVs")->capture_default_str();
  data->add_option("--case", cases,
                   "only these: hydrostatic, drop, standing_wave, forced_sway, dam_break, "
                   "sloshing_burst (default: all)");

  CLI11_PARSE(app, argc, argv);
  try {
    if (*sway) return forced_sway_command(dx, ratio, X, periods, from_rest, c0, csv);
    if (*table2) return table2_command(t2_dx, t2_out);
    if (*data) return data_command(data_out, cases);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsq-sph-validate: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
