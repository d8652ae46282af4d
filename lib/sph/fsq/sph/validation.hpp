// The validation cases of fsq-sph as functions: each runs a scene and measures it against its
// reference (closed form, ODE, linear theory, experiment). Shared by the tests (tests/sph, at CI
// size) and by fsq-sph-validate (bigger runs, the plot data of plots/sph_*.gp and the Table II
// drift file reference_data/sph/table2_drift.*). docs/solver.md quotes the measured numbers.
#pragma once

#include <array>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fsq/sph/solver.hpp"

namespace fsq::sph {

/// A scene file with fields replaced (JSON merge patch), e.g. scene_file(path, {{"dx", 0.05}}).
Scene scene_file(const std::string& path, const nlohmann::json& patch = nlohmann::json::object());

/// Diagnostics recorded by run_recorded: at t = 0 and after every step (every = 0), or at the
/// multiples of `every` (the steps are shortened to hit them).
struct Recording {
  std::vector<Diagnostics> series;
  std::optional<std::string> failure;  ///< why the run stopped early (NaN, blow-up)

  std::vector<double> column(double Diagnostics::*field) const;
};
/// Runs the solver to t_end; each_step(solver) is called after every step. Stops early with the
/// reason in failure on a NaN or density blow-up (Solver::failure) or an error inside a step.
Recording run_recorded(Solver& solver, double t_end, double every = 0,
                       const std::function<void(Solver&)>& each_step = {});

// ---- fits --------------------------------------------------------------------------------------

/// Least-squares fit y ~ mean [+ slope t] + sum_k (s_k sin(w_k t) + c_k cos(w_k t)) (Eigen, QR).
struct HarmonicFit {
  double mean = 0, slope = 0;  ///< slope: only with trend = true
  std::vector<double> s, c;
  double rms = 0;  ///< rms residual
};
HarmonicFit fit_harmonics(const std::vector<double>& t, const std::vector<double>& y,
                          const std::vector<double>& omegas, bool trend = false);
/// The frequency w in [w0, w1] whose fit_harmonics(t, y, fixed + {w}) has the least residual
/// (a grid of 200, then Brent's minimisation, Boost.Math).
double fitted_frequency(const std::vector<double>& t, const std::vector<double>& y, double w0,
                        double w1, const std::vector<double>& fixed = {}, bool trend = false);

// ---- elliptical drop
// -----------------------------------------------------------------------------

/// Semi-axes of the SPH drop as the least-squares linear map x -> alpha x0, y -> beta y0 of the
/// particles (the exact flow is linear, so every material point obeys it).
std::array<double, 2> fitted_semi_axes(const State& s0, const State& s);

struct DropHistory {
  std::vector<double> t, a, b;  ///< SPH semi-axes at the requested times
  std::vector<double> a_ode;    ///< elliptical_drop.hpp at the same times
  double error = 0;             ///< max(|a - a_ode| / a_ode, |b - 1/a_ode| a_ode) at the last time
  long particles = 0;
  std::optional<std::string> failure;
};
/// Runs the drop scene and samples the semi-axes at `times` (increasing, > 0).
DropHistory drop_history(const Scene& scene, const std::vector<double>& times);

// ---- Table II --------------------------------------------------------------------------------

/// One row of Table II (docs/paper.md#table-ii): the paper's forms and columns, and the fsq-sph
/// pair that runs it (nullptr: refused, it needs the free-surface integral).
struct TableIIRow {
  const char* div;
  const char* grad;
  const char* consistent;
  const char* pvw;
  const char* momenta;
  const char* no_surface_terms;
  const char* pair;
};
const std::array<TableIIRow, 9>& table_ii();

/// Drifts over the elliptical-drop run relative to sum m|u|, sum m|x||u| (t = 0) and E(0).
struct Drift {
  double momentum = 0, angular = 0, energy = 0;
  double t = 0;  ///< time reached (the scene's end unless the run failed)
  long steps = 0, particles = 0;
  std::optional<std::string> failure;
};
/// The drop scene with positions jittered by up to `jitter` dx (deterministic RNG, seed 3), so
/// that lattice symmetry cannot cancel a non-conservative form.
Drift drop_drift(const Scene& scene, double jitter = 0.1);

/// What the drifts of one pair show, from a run at the scene's cfl (d) and one at half of it
/// (half): the thresholds are in validation.cpp with their reasons.
struct DriftVerdict {
  bool momenta = false;  ///< linear momentum to round-off, angular to the RK4 error
  bool energy = false;   ///< total energy to the time-integration error (falls with dt)
};
DriftVerdict drift_verdict(const Drift& d, const Drift& half);

// ---- hydrostatic tank
// ----------------------------------------------------------------------------

struct HydrostaticResult {
  double rms_pressure_error = 0;  ///< rms |p - rho0 g (H - y)| / (rho0 g H) over the particles, end
  double spurious_speed = 0;      ///< max|u| / sqrt(g H) at the end
  double bottom_force = 0;        ///< -wall_fy / weight at the end
  std::vector<double> probe_p;    ///< at the end
  Recording recording;
  Cloud final_cloud;
  double H = 0;
};
/// A tank of one rectangular block at rest (initial hydrostatic), run to the scene's end.
HydrostaticResult hydrostatic(const Scene& scene, double every = 0);

// ---- standing wave and sloshing
// ------------------------------------------------------------------

/// Period of the standing-wave scene from the zero crossings of the horizontal momentum px (the
/// mode's px is proportional to cos(omega t)); 0 if fewer than three crossings.
double standing_wave_period(const Recording& r);

/// The forced-sway case (a scene with a continuous tank_motion; the tank is its one rectangular
/// block, walls at its sides). Observables, each fitted over [t_fit, end] by
///   mean + slope t + s sin(w t) + c cos(w t) + (free oscillation at a fitted w' near the mode)
/// (the slope takes the slow settling of the surface particles, the free term whatever the start
/// excites), the forced part (s, c) against the linear steady state of linear_sloshing.hpp (c = 0):
///  - mode1, mode3: the modal amplitudes of the surface, estimated from the N particles of the top
///    row (rest positions (x_i, H - dx/2), vertical displacements zeta_i) as
///    P_n = (2/N) sum_i zeta_i cos(k_n x_i), against Ahat_n of eq. 4 (the surface's; the top row
///    sits dx/2 below it, an O(dx) part of the discretisation error);
///  - wall: zeta of the top particle of the wall column against eta(0, t) of eq. 4 (the
///    particle sits dx/2 from the wall and dx/2 below the surface: O(dx), and the corner where
///    the linear solution is least regular);
///  - force: the horizontal force of the fluid on the walls, wall_fx, against eq. 6; its part
///    that depends on the flow is force - rigid, rigid = rho L H X w^2 (the force on a frozen
///    fluid), which is the better-conditioned comparison when the two nearly cancel (w > w_1).
struct Response {
  double theory = 0;                ///< linear steady state: theory sin(w t)
  double s = 0, c = 0;              ///< SPH forced part
  double free = 0, free_omega = 0;  ///< amplitude and frequency of the fitted free part
  double error() const { return s / theory - 1; }
};
struct ForcedSwayResult {
  double X = 0, omega = 0, omega1 = 0;
  Response mode1, mode3, wall, force;
  double force_rigid = 0;  ///< the rigid-body part of force.theory, rho L H X w^2 (eq. 6)
  /// (force.s - rigid) / (force.theory - rigid) - 1
  double sloshing_force_error() const {
    return (force.s - force_rigid) / (force.theory - force_rigid) - 1;
  }
  /// after every step: time, P_1, P_3, wall-particle zeta (the force is in recording)
  std::vector<double> t, p1, p3, zeta_wall;
  Recording recording;
};
ForcedSwayResult forced_sway(const Scene& scene, double t_fit);

}  // namespace fsq::sph
