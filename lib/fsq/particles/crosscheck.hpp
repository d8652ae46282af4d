// The oracle against particles: for every particle of a snapshot, the continuous value
// of each requested form (Oracle::evaluate), its particle-summation value (particle_sum.hpp) and
// the code's own value when the snapshot has one, with the error split
//   smoothing error      = continuous - exact   (exact: the analytic field's derivative;
//                                                Gamma -> 1 and grad Gamma -> 0 in the interior)
//   discretisation error = particle - continuous
// so that particle - exact = smoothing + discretisation, and a summary by depth bands under the
// surface (distance to the surface in units of h: [0, 0.5), [0.5, 1), ..., [.., delta), beyond).
//
// Column names: Gamma, gradGamma_x/_y, p (the smoothed <p>), gradp_<form>_x/_y, divu_<form>.
// grad full, div full and div S are not particle sums (a particle code has no free-surface
// integral): their particle value is the particle volume part plus the oracle's surface part,
//   gradp_full = gradp_std(particles) + int p* W n* dS*,   divu_full = divu_B(particles) +
//   int (u* - u).n* W dS*,   divu_S = divu_full / Gamma(particles),
// so their discretisation error is that of the volume part. div raw and gradGamma_surface are
// not compared (continuously raw = full, eq. 16); the notes say so.
//
// The convergence study evaluates the same columns at fixed points inside a square lattice of
// spacing dx filling the fluid (volumes dx^2, fields sampled from the scene's p and u), h fixed,
// h/dx = 1.33 ... 16: the continuous value is the limit, and the order is the least-squares
// slope of log error against log dx.
#pragma once

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"
#include "fsq/particles/particle_sum.hpp"
#include "fsq/particles/snapshot.hpp"

namespace fsq {

struct ColumnSpec {
  enum class Kind { gamma, grad_gamma, p_mean, gradp, divu } kind;
  int component = 0;
  GradientForm gradient = GradientForm::std;
  DivergenceForm divergence = DivergenceForm::B;
  std::string name;
};

/// The columns of a request, in a fixed order; what is not compared goes to notes.
std::vector<ColumnSpec> columns_for(const Request& request, std::vector<std::string>* notes);
/// The request the oracle needs for them (adds the surface parts of full and S).
Request oracle_request(const Request& request);
/// The request the particle sums need for them (adds std and B under full and S).
Request particle_request(const Request& request);

double continuous_value(const ColumnSpec& c, const PointResult& r);
double continuous_error(const ColumnSpec& c, const PointResult& r);  ///< the oracle's estimate
double exact_value(const ColumnSpec& c, const PointResult& r);
double particle_value(const ColumnSpec& c, const ParticleValues& pv, const PointResult& r);

struct CrosscheckColumn {
  ColumnSpec spec;
  std::vector<double> continuous, continuous_error, particle, exact;
  std::vector<double> code;  ///< the code's own value, empty when the snapshot has none
};

struct Crosscheck {
  std::string source;
  double h = 0, delta = 0;
  std::vector<double> x, y, depth;  ///< depth: distance to the free surface
  std::vector<CrosscheckColumn> columns;
  std::vector<std::string> notes;
  bool converged = true;  ///< every oracle value met its tolerance
};

/// Builds the scene for a snapshot: `scene_text` is a scene (scene.hpp) whose points and sweep
/// may be left out (the particles are the points). Throws SceneError, or SnapshotError for a
/// particle outside the fluid.
Scene crosscheck_scene(const std::string& scene_text, const Snapshot& snapshot);
Crosscheck run_crosscheck(const Snapshot& snapshot, const Scene& scene);

struct BandStats {
  double lo = 0, hi = 0;  ///< depth band in units of h (hi = inf: beyond delta)
  std::size_t count = 0;
  double smoothing_max = 0, smoothing_rms = 0, discretisation_max = 0, discretisation_rms = 0;
  double code_max = 0;  ///< max |code - continuous| (when the code's value is present)
};
struct ColumnSummary {
  std::string name;
  bool has_code = false;
  std::vector<BandStats> bands;
};
/// The particles a summary reports (all of them still enter every sum), e.g. those whose
/// supports see no wall of the code's tank: x0 <= x <= x1, y0 <= y <= y1.
struct Region {
  double x0, x1, y0, y1;
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};
/// By depth band; with a region, over its particles only (Crosscheck::notes should say so).
std::vector<ColumnSummary> summarise(const Crosscheck& c, const std::optional<Region>& region = {});
/// Moves every particle by (dx, dy): a code's surface onto the scene's (y = 0 for "flat").
void shift_snapshot(Snapshot& s, double dx, double dy);
std::string summary_markdown(const Crosscheck& c, const std::vector<ColumnSummary>& s);
nlohmann::json summary_json(const Crosscheck& c, const std::vector<ColumnSummary>& s);
/// One column of the per-particle table: its name and its value at particle i.
struct TableColumn {
  std::string name;
  std::function<double(std::size_t)> value;
};
/// The per-particle table after x and y: depth_h, then per column NAME_continuous,
/// NAME_particle, NAME_exact, NAME_smoothing, NAME_discretisation[, NAME_code].
std::vector<TableColumn> per_particle_columns(const Crosscheck& c);
/// x, y and per_particle_columns, one row a particle.
void write_crosscheck_csv(std::ostream& out, const Crosscheck& c);
/// Blocks (gnuplot index k, one per column): depth_h, |smoothing|, |discretisation|.
void write_error_blocks(std::ostream& out, const Crosscheck& c,
                        const std::optional<Region>& region = {});

// ---- convergence study ------------------------------------------------------------------------

struct StudyRow {
  double h_over_dx = 0;
  std::size_t particles = 0;
  std::vector<double> error;  ///< per column: max over the probes of |particle - continuous|
};
struct StudyResult {
  std::string name;
  std::vector<std::string> columns;
  std::vector<double> limit;  ///< the continuous value at the first probe, per column
  std::vector<StudyRow> rows;
  std::vector<double> order;  ///< least-squares slope of log error vs log(dx/h), per column
};

/// Square lattice (dx i, dx (j + 1/2)) of the scene's fluid around the probes; error at probes.
StudyResult convergence_study(const std::string& name, const Scene& scene,
                              const std::vector<Vec2d>& probes,
                              const std::vector<double>& h_over_dx);
/// Least-squares slope of log |e| against log dx/h over the rows with e above `floor`.
double fitted_order(const std::vector<StudyRow>& rows, std::size_t column, double floor);
nlohmann::json to_json(const StudyResult& r);
std::string study_markdown(const std::vector<StudyResult>& results);

}  // namespace fsq
