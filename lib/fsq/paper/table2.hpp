// Table II of Colagrossi, Antuono & Le Touzé (2009) as measured numbers (docs/paper.md#table-ii):
// for the paper's nine (div u, grad p) pairs, on a disc and on a rectangle whose whole boundary is
// free surface, with a pressure p that vanishes on the boundary and is not symmetric and a
// non-symmetric polynomial virtual displacement dw:
//
//   PVW residual (eq. 28)   |int p <div dw> dV + int dw.<grad p> dV| / (|int p <div dw>| + |int
//   dw.<grad p>|) linear momentum         |int <grad p> dV| / int |<grad p>| dV angular momentum
//   |int (x - xc) x <grad p> dV| / int |x - xc| |<grad p>| dV, xc the centre surface terms |the
//   pair's surface integrals' share of the two PVW terms| (eqs. 15, 23:
//                           the grad-p one carries p* on the free surface, so it vanishes by the
//                           DFSBC)
//
// every integral over Omega by domain_integral.hpp of the oracle's forms (oracle.hpp), with error
// estimates. A property counts as satisfied when residual + estimate <= 1e-10 and as violated when
// residual - estimate >= 1e-4; in between it is undecided (no verdict: the tests fail on it).
// Consistency is Table I's (reference_data/table1.json when it exists, else the paper's Table I,
// labelled). Rows whose forms the oracle refuses on a surface are "pending" with the oracle's
// reason: no number is made up for them.
#pragma once

#include <array>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

namespace fsq {

struct Table2Config {
  double h = 0.1, b = 3.0;            ///< the paper's Gaussian (delta = b h = 0.3)
  double radius = 1.0;                ///< the disc, centred at the origin
  double length = 1.2, height = 0.9;  ///< the rectangle [0, length] x [0, height]
  /// p's asymmetry: p = p0(x, y) (1 + a x + b_y y + c_xy x y), p0 vanishing on the boundary. The
  /// x y term matters: with a linear factor only, the rectangle's symmetries make the angular
  /// momentum of the std-based forms vanish at first order (on the disc it vanishes for any p:
  /// x x grad W(x - x*) = x* x grad W, and the integral over the other point is radial).
  double a = 0.5, b_y = -0.3, c_xy = 1.0;
  std::array<std::string, 2> dw{"0.3 + x - 0.5*y + x*y", "-0.2 + 0.4*x + y - x^2"};
  int kronrod = 61;         ///< points of the Kronrod rule per direction (21, 41 or 61)
  int angles = 64;          ///< trapezoid points in the disc's angle
  std::string table1_json;  ///< Table I's measured verdicts, if this file exists
  int threads = 0;          ///< OpenMP threads (0: its default); results do not depend on it
  /// C and D nested (the oracle's forms at every node) on the polygon too, and checked there
  /// against the exchanged order: slow, a Gamma(x*) at every radial node near the corners
  bool nested_polygon = false;
  /// told the nodes done of each integral over a domain (domain_integral.hpp), if set
  std::function<void(const std::string& integral, std::size_t done, std::size_t total)> progress;
};

/// The paper's Table II verdicts of one pair.
struct Table2Paper {
  bool consistent = false, pvw = false, momenta = false, no_surface_terms = false;
};

/// A measured ratio with its error estimate.
struct Measured {
  double value = 0.0, error = 0.0;
};

struct Table2Row {
  std::string div, grad, domain;
  bool pending = false;
  std::string pending_reason;  ///< the oracle's refusal, when pending
  bool consistent = false;
  std::string consistency_source;        ///< "paper Table I" or "table1.json (<geometry>)"
  Measured pvw_div_term, pvw_grad_term;  ///< int p <div dw> dV and int dw.<grad p> dV
  Measured pvw_residual, momentum_linear, momentum_angular, surface_terms;
  std::optional<bool> pvw, momenta;             ///< empty when pending or undecided
  bool surface_integral_in_definition = false;  ///< eq. 15 (grad full), 23 (div full), 38 (div S)
  std::optional<bool>
      no_surface_terms;  ///< measured: the pair's surface integrals vanish (<= 1e-10)
  /// "pointwise" (no Gamma(x*)), "nested" (the oracle's C/D at each node) or "exchanged" (the C/D
  /// integrals with the order of integration exchanged: exchanged_forms.hpp)
  std::string method;
  /// the momenta's denominators are lower bounds of int |<grad p>| (exchanged C/D: the norm is
  /// not linear in the form), so the ratios printed are upper bounds
  bool momentum_scale_lower_bound = false;
  Table2Paper paper;
};

/// The nested C/D integrals against the exchanged ones on a domain where both are computed.
struct ExchangeCheck {
  double ratio = 0.0;     ///< the largest |nested - exchanged| / (their summed estimates)
  double relative = 0.0;  ///< the largest |nested - exchanged| / (the integrand's L1 norm)
  std::string worst;      ///< the integral where the ratio is largest
};

struct Table2Domain {
  std::string name, description, p;
  std::size_t nodes = 0;
  std::string cd_method;                        ///< "nested" or "exchanged" (Table2Row::method)
  std::optional<ExchangeCheck> exchange_check;  ///< where both are computed (nested domains)
};

struct Table2 {
  Table2Config config;
  std::vector<Table2Domain> domains;
  std::vector<Table2Row> rows;
};

/// The nine pairs (div, grad) of the paper's Table II, in its order, with its verdicts.
struct Table2Pair {
  const char* div;
  const char* grad;
  Table2Paper paper;
};
const std::vector<Table2Pair>& table2_pairs();

/// The thresholds of the verdicts.
inline constexpr double kSatisfiedBelow = 1e-10, kViolatedAbove = 1e-4;
/// satisfied (true), violated (false) or undecided (empty), by the thresholds above.
std::optional<bool> verdict(const Measured& m);

Table2 compute_table2(const Table2Config& config = {});

nlohmann::json to_json(const Table2& t);
std::string to_markdown(const Table2& t);

}  // namespace fsq
