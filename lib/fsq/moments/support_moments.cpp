#include "fsq/moments/support_moments.hpp"

#include <algorithm>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <type_traits>

#include "fsq/kernels/detail/gaussian_tail_table.hpp"
#include "fsq/moments/detail/curved_gamma.hpp"
#include "fsq/numerics/gauss_kronrod.hpp"

namespace fsq {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

int triangle_size(int n) { return n < 0 ? 0 : (n + 1) * (n + 2) / 2; }

/// Position of (i, j) in a triangular block of order n, i + j <= n, ordered by i then j.
struct TriangleIndex {
  int n;
  int operator()(int i, int j) const { return i * (n + 1) - i * (i - 1) / 2 + j; }
};

/// Where a node's radial values change source, as a fraction of delta: at a gap delta - rho below
/// kEdgeGap delta the tails come from the table or from radial_tails, and the direct form takes
/// R_n(rho) = R_n(delta) - Rbar_n(rho), at least R_n((1 - kEdgeGap) delta): no cancellation.
/// Towards the centre the tails must meet the kernel's full-disc moments exactly, which
/// radial_tails' closed forms do (a point in a thin wedge subtracts tails of nearly the full size
/// from them, to which the series is not accurate enough), and the direct form takes R_n(rho)
/// from its own closed forms, accurate where it is small (R_n(delta) - Rbar_n(rho) would carry
/// eps R_n(delta)).
constexpr double kEdgeGap = 0.5;

/// The integrand of (*) and of the surface moments at one parameter value, for all requested
/// orders: [W tail | dW tail | surface x | surface y], each a triangle in (i, j).
template <RadialKernel K>
struct PieceIntegrand {
  const K& kernel;
  const CurvePiece& piece;
  MomentOrders orders;
  double delta;
  const GaussianTailTable* table;  ///< the Gaussian's tails by series, or nullptr
  /// The direct form (R_n(rho) at the nodes, not the tails): the full disc's R_n(delta) of each
  /// weight; nullptr for the complement form.
  const double* full_W = nullptr;
  const double* full_dW = nullptr;
  void operator()(double t, double* out) const { eval(t, 1.0, out); }
  /// The integrand at t times dt/du = jacobian (a substitution's factor, folded into the two
  /// scalars that every component carries).
  void eval(double t, double jacobian, double* out) const {
    const CurvePoint p = piece.at(t);
    const double da = piece.anchor_distance;
    const double rho2 = da * da + p.q, rho = std::sqrt(rho2);
    // delta - rho from delta^2 - rho^2 = (delta - da)(delta + da) - q: no cancellation where
    // the piece runs close to the support circle
    const double gap = std::max(((delta - da) * (delta + da) - p.q) / (delta + rho), 0.0);
    // at rho = 0 (x on the piece, at this very point) det = 0: the tails vanish
    const double c = rho > 0 ? p.v[0] / rho : 0.0, s = rho > 0 ? p.v[1] / rho : 0.0;
    const double theta_prime = rho > 0 ? jacobian * piece.orientation * p.det / rho2 : 0.0;
    double tail_W[kMaxRadialOrder + 1], tail_dW[kMaxRadialOrder + 1];
    double W = 0.0;  // at the node, for the surface moments (the table's, or W_gap below)
    const bool from_table = radial_values(rho, gap, tail_W, tail_dW, W);
    double* o = out;
    emit_tail(tail_W, orders.W, c, s, theta_prime, o);
    emit_tail(tail_dW, orders.dW, c, s, theta_prime, o);
    if (orders.surface >= 0) {
      if (!(from_table && table->has_weight())) W = kernel.W_gap(rho, gap);
      emit_surface(p, W * piece.orientation * jacobian, o);
    }
  }
  /// The tails Rbar_n(rho) of each weight at a node, or in the direct form R_n(rho) (kEdgeGap);
  /// W at the node when the table gives it. Returns whether the tails came from the table.
  bool radial_values(double rho, double gap, double* tail_W, double* tail_dW, double& W) const {
    const int nW = orders.W, nd = orders.dW;
    const bool from_table = table != nullptr && gap < kEdgeGap * delta;
    if (full_W != nullptr && gap >= kEdgeGap * delta) {
      if (nW >= 0) kernel.radial_moments(RadialWeight::value, 0.0, rho, nW, tail_W);
      if (nd >= 0) kernel.radial_moments(RadialWeight::gradient, 0.0, rho, nd, tail_dW);
    } else if (from_table) {
      table->tails(gap, tail_W, tail_dW, &W);
    } else {
      kernel.radial_tails(gap, nW, nd, tail_W, tail_dW);
    }
    if (full_W != nullptr && gap < kEdgeGap * delta) {
      for (int k = 0; k <= nW; ++k) tail_W[k] = full_W[k] - tail_W[k];
      for (int k = 0; k <= nd; ++k) tail_dW[k] = full_dW[k] - tail_dW[k];
    }
    return from_table;
  }
  /// cos^i sin^j tail_{i+j} theta' for i + j <= n, appended at o.
  static void emit_tail(const double* tail, int n, double c, double s, double theta_prime,
                        double*& o) {
    if (n < 0) return;
    double scaled[kMaxRadialOrder + 1];  // (theta' = 0 at rho = 0, where the tails are finite)
    for (int k = 0; k <= n; ++k) scaled[k] = tail[k] * theta_prime;
    double ci = 1.0;
    for (int i = 0; i <= n; ++i, ci *= c) {
      double sj = ci;
      for (int j = 0; i + j <= n; ++j, sj *= s) *o++ = sj * scaled[i + j];
    }
  }
  /// v_x^i v_y^j w n dS for the surface moments, x then y, at o; w = W orientation dt/du.
  void emit_surface(const CurvePoint& p, double w, double* o) const {
    const int ns = orders.surface;
    const double nx = w * p.tangent[1],
                 ny = -w * p.tangent[0];  // n dS = (gamma'_y, -gamma'_x) dt
    double* ox = o;
    double* oy = o + triangle_size(ns);
    double vi = 1.0;
    for (int i = 0; i <= ns; ++i, vi *= p.v[0]) {
      double vj = 1.0;
      for (int j = 0; i + j <= ns; ++j, vj *= p.v[1]) {
        *ox++ = vi * vj * nx;
        *oy++ = vi * vj * ny;
      }
    }
  }
};

/// |gamma'| near a parameter (to turn a distance into a parameter length).
double speed(const CurvePiece& piece, double t) {
  const Vec2 g = piece.at(t).tangent;
  return std::hypot(g[0], g[1]);
}

/// How one inside interval [a, b] of a piece is integrated: its breakpoints (kernel break
/// radii, the points nearest x) and, when the point nearest x is much closer than the interval
/// is long, the substitution t = t_min + w sinh(u), w = rho_min / |gamma'|. Near a centre at
/// distance w from the surface the angle swept, theta'(t) ~ w / (w^2 + (t - t_min)^2), has a
/// peak of width w; in u it becomes ~ 1/cosh(u), analytic in a strip, and the whole interval
/// spans only ~2 ln(2 L / w) in u: Gauss-Kronrod converges exponentially without grading.
///
/// A straight side whose foot (at distance c) is not that close (w = c >= (b - a) / kSinhRatio) is
/// integrated in its angle instead, t = t_min + c tan(u): then rho = c / cos(u) and theta' = 1,
/// and the integrand, trigonometric powers times Rbar_n(c / cos u), is analytic up to
/// u = +-pi/2, far beyond the support's crossings at |u| = acos(c / delta); in t its branch
/// points at t_min +- i c would sit beside the foot, which would then have to be a break.
struct IntervalPlan {
  std::vector<double> breaks;  ///< in t, or in u when w > 0
  double t_min = 0.0, w = 0.0;
  bool angle = false;  ///< u is the side's angle (tan), not the sinh variable
  /// t(u) and dt/du, from one transcendental: sin and cos of the angle (tan = sin / cos), or
  /// E = expm1(|u|) for sinh |u| = (E + E / (1 + E)) / 2 and cosh u = (1 + E + 1 / (1 + E)) / 2,
  /// each to a few ulp (|u| keeps 1 + E = e^|u| >= 1 exact to an ulp).
  std::pair<double, double> map(double u) const {
    if (angle) {
      const double sn = std::sin(u), c = std::cos(u);
      return {t_min + w * (sn / c), w / (c * c)};
    }
    const double E = std::expm1(std::abs(u)), e = 1.0 + E;
    const double sh = 0.5 * (E + E / e), ch = 0.5 * (e + 1.0 / e);
    return {t_min + w * std::copysign(sh, u), w * ch};
  }
};

/// The longest first panel in the sinh variable: a close centre's interval spans ~2 ln(2 L / w)
/// in u, and G20-K41 on a panel much longer than ~2.5 fails and is bisected (its 41 nodes
/// wasted). 2.5 takes the fewest nodes over the points of bench/curved_bench.cpp (shorter and
/// longer caps, or none, take more).
constexpr double kMaxSinhPanel = 2.5;
/// The sinh map is taken when the interval is longer than kSinhRatio peak widths w: below, one
/// panel resolves the peak as it is (chosen with kMaxSinhPanel on the same points).
constexpr double kSinhRatio = 3;
/// A floor on |gamma'| that keeps the peak width r_min / |gamma'| finite where a piece's speed
/// vanishes.
constexpr double kMinSpeed = 1e-300;

/// Splits every interval of the sorted breaks br longer than `longest` into equal parts.
void split_long_panels(std::vector<double>& br, double longest) {
  std::vector<double> out{br.front()};
  for (std::size_t k = 0; k + 1 < br.size(); ++k) {
    const double a = br[k], b = br[k + 1];
    const int n = int(std::ceil((b - a) / longest));
    for (int i = 1; i < n; ++i) out.push_back(a + (b - a) * i / n);
    out.push_back(b);
  }
  br = std::move(out);
}

IntervalPlan plan_interval(const CurvePiece& piece, double a, double b,
                           std::span<const double> radii) {
  std::vector<double> br{a, b};
  for (double r : radii)
    for (double t : crossings(piece, r))
      if (t > a && t < b) br.push_back(t);
  // the point of [a, b] nearest x
  double t_min = piece.rho(a) < piece.rho(b) ? a : b;
  double r_min = piece.rho(t_min);
  for (double t : piece.nearest) {
    if (t > a && t < b) {
      br.push_back(t);
      const double r = piece.rho(t);
      if (r < r_min) r_min = r, t_min = t;
    }
  }
  std::sort(br.begin(), br.end());
  br.erase(std::unique(br.begin(), br.end()), br.end());
  IntervalPlan plan;
  plan.t_min = t_min;
  // (x on the piece: rho -> 0 at t_min, where the integrand is only piecewise smooth; the
  // breakpoint suffices)
  const double width = r_min / std::max(speed(piece, t_min), kMinSpeed);
  if (r_min > 0 && width < (b - a) / kSinhRatio) {
    plan.w = width;
    for (double& t : br) t = std::asinh((t - t_min) / width);
    br.front() = std::asinh((a - t_min) / width);  // ends exactly where the interval ends
    br.back() = std::asinh((b - t_min) / width);
    split_long_panels(br, kMaxSinhPanel);
  } else if (r_min > 0 && std::holds_alternative<SegmentPiece>(piece.shape)) {
    // in the angle when the ends stay clear of +-pi/2: at 1.7 half-lengths from the centre
    // (Bernstein ellipse rho > 3, so that G20 on one panel reaches ~rho^-40 < 1e-19)
    const double ua = std::atan((a - t_min) / width), ub = std::atan((b - t_min) / width);
    const double centre = 0.5 * (ua + ub), half = 0.5 * (ub - ua);
    if (std::numbers::pi / 2 - std::abs(centre) > 1.7 * half) {
      plan.w = width;
      plan.angle = true;
      if (t_min > a && t_min < b) br.erase(std::find(br.begin(), br.end(), t_min));
      for (double& t : br) t = std::atan((t - t_min) / width);
      br.front() = ua;
      br.back() = ub;
    }
  }
  plan.breaks = std::move(br);
  return plan;
}

/// What each inside interval's tails may err by, absolutely, beside rel_tol of their own L1 norm:
/// rel_tol times a lower bound on the moment's L1 norm, shared among the intervals. The disc of
/// radius d (the distance to the surface) about x lies in Omega*, so
///   int_{Omega*} |xi^i eta^j K| dA >= int_0^d r^{n+1} |K| dr * int_0^{2 pi} |cos^i sin^j| dtheta,
/// the angular factor 2 B((i + 1)/2, (j + 1)/2); every kernel here has W >= 0 and W' <= 0, so
/// |int r^{n+1} K dr| is that radial factor. Without it, a support that barely reaches the surface
/// (a cap of depth 1e-10 delta below a crest) would have its tails chased to 1e-14 of their own
/// size, below the rounding of the gap delta - rho that they depend on, for a change far below
/// the moment's accuracy, and would not converge. The surface moments keep their own tolerance.
template <RadialKernel K>
std::vector<double> tail_allowance(const K& kernel, const Location& where, MomentOrders orders,
                                   double rel_tol, std::size_t intervals, std::size_t m) {
  std::vector<double> allowance(m, 0.0);
  const double d = std::min(where.distance, kernel.support());
  if (where.kind != Location::Kind::inside || !(d > 0) || intervals == 0) return allowance;
  std::size_t c = 0;
  for (const auto& [weight, n] :
       {std::pair{RadialWeight::value, orders.W}, std::pair{RadialWeight::gradient, orders.dW}}) {
    if (n < 0) continue;
    double radial[kMaxRadialOrder + 1];
    kernel.radial_moments(weight, 0.0, d, n, radial);
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j)
        allowance[c++] = rel_tol * std::abs(radial[i + j]) * 2 *
                         std::beta(0.5 * (i + 1), 0.5 * (j + 1)) / double(intervals);
  }
  return allowance;
}

/// An inside interval [a, b] of a piece (between its crossings of the support circle), and
/// whether each end lies on the circle.
struct Interval {
  const CurvePiece* piece;
  double a, b;
  bool a_on_circle, b_on_circle;
};

std::vector<Interval> inside_intervals(const std::vector<CurvePiece>& pieces, double delta) {
  std::vector<Interval> out;
  for (const auto& piece : pieces) {
    const std::vector<double> crossing = crossings(piece, delta);
    std::vector<double> cuts{piece.t0};
    cuts.insert(cuts.end(), crossing.begin(), crossing.end());
    cuts.push_back(piece.t1);
    // a piece's own end on the circle (a vertex on it, a wave's window edge) counts as a crossing
    auto on_circle = [&](std::size_t k) {
      return (k > 0 && k + 1 < cuts.size()) || !(piece.rho(cuts[k]) < delta * (1 - 1e-12));
    };
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      const double a = cuts[k], b = cuts[k + 1];
      if (b > a && piece.rho(0.5 * (a + b)) < delta)
        out.push_back({&piece, a, b, on_circle(k), on_circle(k + 1)});
    }
  }
  return out;
}

/// The arcs of the support circle on the boundary of Omega*, as the angular integrals
/// int cos^i sin^j dtheta over them, i + j <= n: each runs counter-clockwise from a point where
/// the surface leaves the disc to the next where it enters (the fluid lies on the left of the
/// surface and inside the circle). Nothing when the crossings do not alternate (a tangency the
/// rounding has split): the complement form does without arcs. `closed_inside`: with no
/// crossing, whether the circle lies in the fluid (a cavity within the support).
std::optional<MomentTable> support_arcs(const std::vector<Interval>& intervals, int n,
                                        bool closed_inside) {
  struct End {
    Vec2 direction;
    double angle;
    bool entry;
  };
  std::vector<End> ends;
  for (const Interval& iv : intervals) {
    const bool forward = iv.piece->orientation > 0;  // traversed with t, or against it
    auto add = [&](double t, bool entry) {
      const Vec2 v = iv.piece->at(t).v;
      const double r = norm(v);
      ends.push_back({{v[0] / r, v[1] / r}, std::atan2(v[1], v[0]), entry});
    };
    if (iv.a_on_circle) add(iv.a, forward);
    if (iv.b_on_circle) add(iv.b, !forward);
  }
  MomentTable arcs(n);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j)
      arcs.set(i, j, closed_inside && ends.empty() ? full_circle_trig_moment(i, j) : 0.0, 0.0);
  if (ends.empty()) return arcs;
  // (at one angle an exit first: the surface touching the circle from inside leaves no arc)
  std::sort(ends.begin(), ends.end(), [](const End& p, const End& q) {
    return p.angle < q.angle || (p.angle == q.angle && !p.entry && q.entry);
  });
  const std::size_t count = ends.size();
  for (std::size_t k = 0; k < count; ++k) {
    const End& from = ends[k];
    if (from.entry) continue;
    const End& to = ends[(k + 1) % count];
    if (!to.entry) return std::nullopt;
    double alpha = to.angle - from.angle;
    if (alpha < 0) alpha += 2 * std::numbers::pi;
    if (!(alpha > 0)) continue;
    const MomentTable arc = sector_trig_moments(n, from.direction, to.direction, alpha);
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j)
        arcs.set(i, j, arcs.value(i, j) + arc.value(i, j), arcs.error(i, j) + arc.error(i, j));
  }
  return arcs;
}

/// A_ij, the angular integral of the whole boundary of Omega* around x: the full circle inside
/// the fluid, the sector into it on the surface, nothing just outside it (winding number 0).
MomentTable angular_part(const Location& where, int n) {
  MomentTable angular(n);
  const bool outside = where.resolved_outside;
  if (where.kind == Location::Kind::boundary && !outside)
    return sector_trig_moments(n, where.sector_from, where.sector_to, where.sector_angle);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j)
      angular.set(i, j, outside ? 0.0 : full_circle_trig_moment(i, j), 0.0);
  return angular;
}

/// The two forms of the cone decomposition (*). The complement form subtracts the tails from
/// the full disc's moments; where Omega* is a small part of the disc (x in a thin wedge or slab,
/// a drop inside the support) the tails nearly cancel the disc, and the direct form adds the
/// pieces' own radial moments R_n(rho) to the arcs' R_n(delta) times their angular integrals:
///   mu_ij = R_n(delta) arcs_ij + sum_pieces orientation int cos^i sin^j R_n(rho(t)) theta'(t) dt.
/// It needs the arcs; it is taken when they cover less than kDirectArcs of the directions into
/// the fluid (the complement form then loses about log2 of the inverse) and the geometry's
/// rounding is relative to the distance from x (segments and circles). A 90 degree corner keeps
/// the complement form (two bits), a 30 degree one takes the direct form.
constexpr double kDirectArcs = 0.2;
struct Form {
  bool direct = false;
  MomentTable angular;  ///< A_ij (complement) or the arcs (direct)
};

Form choose_form(const Location& where, const std::vector<CurvePiece>& pieces,
                 const std::vector<Interval>& intervals, int n) {
  Form form{false, angular_part(where, n)};
  if (pieces.empty() || where.resolved_outside) return form;
  bool closed_cavity = false;
  for (const CurvePiece& p : pieces) {
    if (std::holds_alternative<WavePiece>(p.shape)) return form;
    closed_cavity =
        closed_cavity || (std::holds_alternative<ArcPiece>(p.shape) && p.orientation < 0);
  }
  const std::optional<MomentTable> arcs = support_arcs(intervals, n, closed_cavity);
  if (arcs && arcs->value(0, 0) < kDirectArcs * form.angular.value(0, 0)) form = {true, *arcs};
  return form;
}

/// R_n(r) of each weight, n up to the orders asked (entries beyond them are 0).
struct RadialMoments {
  double W[kMaxRadialOrder + 1] = {}, dW[kMaxRadialOrder + 1] = {};
};

template <RadialKernel K>
RadialMoments radial_moments_to(const K& kernel, double r, MomentOrders orders) {
  RadialMoments out;
  if (orders.W >= 0) kernel.radial_moments(RadialWeight::value, 0.0, r, orders.W, out.W);
  if (orders.dW >= 0) kernel.radial_moments(RadialWeight::gradient, 0.0, r, orders.dW, out.dW);
  return out;
}

/// The Gaussian's radial tails from their series when it is built (gaussian_tail_table.hpp);
/// nullptr for the other kernels, or when no piece needs tails.
template <RadialKernel K>
const GaussianTailTable* tail_table_for([[maybe_unused]] const K& kernel,
                                        [[maybe_unused]] const std::vector<CurvePiece>& pieces,
                                        [[maybe_unused]] MomentOrders orders) {
  if constexpr (std::is_same_v<K, GaussianKernel>) {
    if (!pieces.empty() && std::max(orders.W, orders.dW) >= 0) {
      const GaussianTailTable& t =
          GaussianTailTable::of(kernel, orders.W, orders.dW, orders.surface >= 0);
      if (t.ok()) return &t;
    }
  }
  return nullptr;
}

/// The sums of the inside intervals' integrals, per component: values, estimates, L1 norms.
struct IntervalSums {
  std::vector<double> sum, err, l1;
  explicit IntervalSums(std::size_t m) : sum(m, 0.0), err(m, 0.0), l1(m, 0.0) {}
};

/// The panel cap of each inside interval's rule: a node costs a few closed-form tails, and an
/// interval of a wave that winds through the support, or a tangency's narrow peak, may need many
/// panels before it converges; beyond the cap the interval reports converged = false.
constexpr int kIntervalMaxPanels = 2000;

/// The cone decomposition at one located centre: what its steps share.
template <RadialKernel K>
struct ConeDecomposition {
  const K& kernel;
  MomentOrders orders;
  double delta;
  const GaussianTailTable* tail_table;
  Form form;
  RadialMoments full;  ///< R_n(delta), the full disc's

  /// Integrates (*) over every inside interval; adds the rules' counts to out.
  IntervalSums integrate_intervals(const std::vector<Interval>& intervals,
                                   const std::vector<double>& allowance, std::size_t m,
                                   double rel_tol, SupportMoments& out) const {
    IntervalSums sums(m);
    for (const auto& iv : intervals) {
      const CurvePiece& piece = *iv.piece;
      const PieceIntegrand<K> integrand{kernel,
                                        piece,
                                        orders,
                                        delta,
                                        tail_table,
                                        form.direct ? full.W : nullptr,
                                        form.direct ? full.dW : nullptr};
      const IntervalPlan plan = plan_interval(piece, iv.a, iv.b, kernel.breakpoints());
      auto in_u = [&](double u, double* o) {  // the integrand after t = t_min + w sinh(u)
        const auto [t, dt] = plan.map(u);
        integrand.eval(t, dt, o);
      };
      const VectorIntegral r = plan.w > 0
                                   ? integrate_gauss_kronrod<41>(in_u, plan.breaks, m, rel_tol,
                                                                 kIntervalMaxPanels, allowance)
                                   : integrate_gauss_kronrod<41>(integrand, plan.breaks, m, rel_tol,
                                                                 kIntervalMaxPanels, allowance);
      out.evaluations += r.evaluations;
      out.converged = out.converged && r.converged;
      for (std::size_t c = 0; c < m; ++c) {
        sums.sum[c] += r.value[c];
        sums.err[c] += r.error[c];
        sums.l1[c] += r.l1[c];
      }
    }
    return sums;
  }

  /// The nodes' own rounding, relative to the L1 norms: each radial value from its closed form
  /// (kernel.hpp's bounds) or from the tail table (its a posteriori bound), whichever it came
  /// from; in the direct form the nodes near the edge take R_n(delta) - Rbar_n(rho): the tail's
  /// error relative to R_n(rho) >= R_n((1 - kEdgeGap) delta) is at most (g - 1) times its own,
  /// g = R_n(delta) / R_n((1 - kEdgeGap) delta), and the difference rounds by eps g.
  double node_rounding(double table_error) const {
    const double rounding = std::max(kernel.tail_rounding(), table_error);
    if (!form.direct) return rounding;
    const RadialMoments edge = radial_moments_to(kernel, (1 - kEdgeGap) * delta, orders);
    double growth = 1.0;
    for (int k = 0; k <= orders.W; ++k) growth = std::max(growth, std::abs(full.W[k] / edge.W[k]));
    for (int k = 0; k <= orders.dW; ++k)
      growth = std::max(growth, std::abs(full.dW[k] / edge.dW[k]));
    return std::max(kernel.inner_rounding(), rounding * (growth - 1) + kEps * growth);
  }
};

/// What a moment's error adds to its quadrature estimate and the rounding of its sum.
struct ErrorTerms {
  double delta, b;
  bool direct;
  double node_rounding;  ///< relative to the L1 norm
  double snap;           ///< the distance of a centre snapped onto the surface, or 0
  /// Near d = delta a tail scales like (delta - d)^p, p <= 4, so that an error in the geometry
  /// moves it by up to 4 (error / (delta - d_min)) of its size (its L1 norm bounds the size). In
  /// the direct form a point's offset errs by a few eps of its distance rho from x (geometry is
  /// 4 eps delta for segments and circles), which moves R_n(rho) by at most (n + 2) times that
  /// relative error (|K| decreasing: rho^{n+2} |K(rho)| <= (n + 2) |R_n(rho)|).
  double geometry, geometry_factor;
  /// A support that only grazes the surface (its distance within `geometry` of delta, or none
  /// of its pieces found inside): the part cut off, or not, lies in the annulus
  /// delta - g < r < delta, g = delta + geometry - distance, of area <= 2 pi delta g; the
  /// surface inside it is shorter than 2 pi delta (a drop filling the annulus). Each bounds the
  /// moments it may have missed by its weight's largest value there times delta^(i+j).
  double graze, W_graze, dW_graze;

  double geometry_of(int n) const { return direct ? (n + 2) * geometry / delta : geometry_factor; }
  double graze_bound(double weight_max, bool area) const {
    if (!(graze > 0)) return 0.0;
    return (area ? 2 * std::numbers::pi * delta * graze : 2 * std::numbers::pi * delta) *
           weight_max;
  }
};

template <RadialKernel K>
ErrorTerms error_terms(const ConeDecomposition<K>& cone, const Location& where,
                       const std::vector<CurvePiece>& pieces, double geometry, double table_error) {
  const K& kernel = cone.kernel;
  const double delta = cone.delta;
  const bool on_surface = where.kind == Location::Kind::boundary && !where.resolved_outside;
  ErrorTerms e{};
  e.delta = delta;
  e.b = delta / kernel.h();
  e.direct = cone.form.direct;
  e.node_rounding = cone.node_rounding(table_error);
  // a centre snapped onto the surface: its distance times a bound on the moments' gradient
  e.snap = on_surface ? where.distance : 0.0;
  double d_min = delta;
  for (const auto& piece : pieces) d_min = std::min(d_min, piece.anchor_distance);
  e.geometry = geometry;
  e.geometry_factor = 4 * geometry / std::max(delta - d_min, geometry);
  e.graze = pieces.empty() && !on_surface ? std::max(0.0, delta + geometry - where.distance) : 0.0;
  const double r_graze = std::max(delta - e.graze, 0.0);
  e.W_graze = std::max(std::abs(kernel.W(r_graze)), std::abs(kernel.W(delta)));
  e.dW_graze = std::max(std::abs(kernel.dW_over_r(r_graze)), std::abs(kernel.dW_over_r(delta)));
  return e;
}

/// mu_ij of one weight from the sums at components offset + (i, j): the full disc's R_n(delta)
/// times A_ij (complement form: less the tails) or times the arcs (direct form: plus the pieces').
void fill_volume(MomentTable& table, RadialWeight weight, int n, std::size_t offset,
                 const double* full, const MomentTable& angular, const IntervalSums& sums,
                 const ErrorTerms& e) {
  if (n < 0) return;
  table = MomentTable(n);
  const double delta = e.delta, b = e.b;
  const TriangleIndex idx{n};
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; i + j <= n; ++j) {
      const std::size_t c = offset + std::size_t(idx(i, j));
      const double disc = full[i + j] * angular.value(i, j);
      const double value = e.direct ? disc + sums.sum[c] : disc - sums.sum[c];
      const double magnitude = std::abs(disc) + sums.l1[c];
      table.set(i, j, value,
                sums.err[c] + 4 * kEps * magnitude + std::abs(full[i + j]) * angular.error(i, j) +
                    (e.node_rounding + e.geometry_of(i + j)) * sums.l1[c] +
                    e.snap * (i + j + 2 * b * b + 2) / delta * magnitude +
                    e.graze_bound(weight == RadialWeight::value ? e.W_graze : e.dW_graze, true) *
                        std::pow(delta, i + j));
    }
  }
}

/// s^x_ij, s^y_ij from the sums at components offset + (i, j) and offset + size + (i, j).
void fill_surface(SupportMoments& out, int ns, std::size_t offset, std::size_t size,
                  const IntervalSums& sums, const ErrorTerms& e) {
  if (ns < 0) return;
  const double delta = e.delta, b = e.b;
  out.surface_x = MomentTable(ns);
  out.surface_y = MomentTable(ns);
  const TriangleIndex idx{ns};
  for (int i = 0; i <= ns; ++i) {
    for (int j = 0; i + j <= ns; ++j) {
      const std::size_t cx = offset + std::size_t(idx(i, j)), cy = cx + size;
      const double fx =
          e.snap * (i + j + 2 * b * b + 2) / delta + e.node_rounding + e.geometry_factor;
      const double missed = e.graze_bound(e.W_graze, false) * std::pow(delta, i + j);
      out.surface_x.set(i, j, sums.sum[cx], sums.err[cx] + fx * sums.l1[cx] + missed);
      out.surface_y.set(i, j, sums.sum[cy], sums.err[cy] + fx * sums.l1[cy] + missed);
    }
  }
}

/// The moments at a located centre from the boundary pieces near it; `geometry` bounds the
/// rounding of the pieces' offsets from the centre.
template <RadialKernel K>
SupportMoments integrate(const K& kernel, Location where, const std::vector<CurvePiece>& pieces,
                         MomentOrders orders, double rel_tol, double geometry) {
  const double delta = kernel.support();
  SupportMoments out;
  out.location = std::move(where);
  const std::size_t size_W = triangle_size(orders.W), size_d = triangle_size(orders.dW),
                    size_s = triangle_size(orders.surface);
  const std::size_t m = size_W + size_d + 2 * size_s;
  const GaussianTailTable* tail_table = tail_table_for(kernel, pieces, orders);
  const double table_error = tail_table != nullptr ? tail_table->relative_error() : 0.0;
  const std::vector<Interval> intervals = inside_intervals(pieces, delta);
  const int n_max = std::max(orders.W, orders.dW);
  const ConeDecomposition<K> cone{kernel,
                                  orders,
                                  delta,
                                  tail_table,
                                  choose_form(out.location, pieces, intervals, std::max(n_max, 0)),
                                  radial_moments_to(kernel, delta, orders)};
  const std::vector<double> allowance =
      tail_allowance(kernel, out.location, orders, rel_tol, intervals.size(), m);
  const IntervalSums sums = cone.integrate_intervals(intervals, allowance, m, rel_tol, out);
  const ErrorTerms e = error_terms(cone, out.location, pieces, geometry, table_error);
  fill_volume(out.W, RadialWeight::value, orders.W, 0, cone.full.W, cone.form.angular, sums, e);
  fill_volume(out.dW, RadialWeight::gradient, orders.dW, size_W, cone.full.dW, cone.form.angular,
              sums, e);
  fill_surface(out, orders.surface, size_W + size_d, size_s, sums, e);
  return out;
}

/// Gamma alone for the Gaussian at a centre into out, by a series or a closed form
/// (curved_gamma.hpp), when one applies; false otherwise.
template <RadialKernel K>
bool fast_gamma(const K& kernel, const LocalSurface& local, const Location& where,
                MomentOrders orders, double rel_tol, SupportMoments& out) {
  if constexpr (std::is_same_v<K, GaussianKernel>) {
    if (orders.W == 0 && orders.dW < 0 && orders.surface < 0) {
      if (const auto gamma = curved_gamma(kernel, local.surface(), where, rel_tol)) {
        out.location = where;
        out.W = MomentTable(0);
        out.W.set(0, 0, gamma->first, gamma->second);
        out.evaluations = 1;
        return true;
      }
    }
  }
  return false;
}

template <RadialKernel K>
SupportMoments compute(const K& kernel, const LocalSurface& local, Vec2 p, MomentOrders orders,
                       double rel_tol) {
  if (kernel.support() != local.support())
    throw std::invalid_argument("support_moments: the surface is seen for another support");
  Location where = local.locate(p);
  if (where.kind == Location::Kind::outside)
    throw std::domain_error("the point is outside the fluid");
  // the fast paths serve a centre; a band's x* near it integrates
  if (SupportMoments out;
      p[0] == 0.0 && p[1] == 0.0 && fast_gamma(kernel, local, where, orders, rel_tol, out))
    return out;
  const auto pieces = local.pieces(p, where);
  return integrate(kernel, std::move(where), pieces, orders, rel_tol, local.rounding(p));
}

void check_orders(MomentOrders orders) {
  if (std::max({orders.W, orders.dW, orders.surface}) > kMaxRadialOrder)
    throw std::invalid_argument("moment order above kMaxRadialOrder");
}

}  // namespace

MomentTable sector_trig_moments(int n, Vec2 from, Vec2 to, double alpha) {
  MomentTable t(n);
  if (alpha < 0.5) {
    // a thin sector (a sharp corner): the recurrences' endpoint differences would cancel; the
    // 20-point Gauss rule errs by ~ (n alpha / 2)^40 / 40! < 1e-16 relative for n <= 24. Its
    // nodes are `from` turned by phi in [0, alpha], each direction correct to ~2 eps, so that a
    // power i + j errs by (i + j + 2) eps relative, summed as |terms|.
    const auto& x = boost::math::quadrature::gauss<double, 20>::abscissa();
    const auto& w = boost::math::quadrature::gauss<double, 20>::weights();
    const double half = 0.5 * alpha;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        double sum = 0, size = 0;
        for (std::size_t k = 0; k < x.size(); ++k)
          for (double sign : {-1.0, 1.0}) {
            const double phi = half + sign * half * x[k], c = std::cos(phi), s = std::sin(phi);
            const double term =
                w[k] * ipow(c * from[0] - s * from[1], i) * ipow(s * from[0] + c * from[1], j);
            sum += term;
            size += std::abs(term);
          }
        t.set(i, j, half * sum, (i + j + 4) * kEps * half * size);
      }
    return t;
  }
  const double ca = from[0], sa = from[1], cb = to[0], sb = to[1];
  auto bracket = [&](int p, int q) {  // [cos^p sin^q]_a^b
    return ipow(cb, p) * ipow(sb, q) - ipow(ca, p) * ipow(sa, q);
  };
  // exact endpoints are not needed for a full turn: 2 pi and the periodic parts cancel
  for (int total = 0; total <= n; ++total) {
    for (int i = 0; i <= total; ++i) {
      const int j = total - i;
      double v;
      if (total == 0)
        v = alpha;
      else if (i == 1 && j == 0)
        v = sb - sa;
      else if (i == 0 && j == 1)
        v = ca - cb;
      else if (i == 1 && j == 1)
        v = 0.5 * (sb * sb - sa * sa);
      else if (j >= 2)
        v = (-bracket(i + 1, j - 1) + (j - 1) * t.value(i, j - 2)) / total;
      else
        v = (bracket(i - 1, j + 1) + (i - 1) * t.value(i - 2, j)) / total;
      // each bracket is a difference of two products of i + j unit-vector components, each
      // correct to ~eps: (i + j + 2) eps apiece, divided by total, plus the carried error of
      // the lower order times (total - 1) / total <= 1
      const double carried = total < 2 ? 0.0
                             : j >= 2  ? t.error(i, j - 2)
                             : i >= 2  ? t.error(i - 2, j)
                                       : 0.0;
      t.set(i, j, v, total == 0 ? 2 * kEps * alpha : 2 * (total + 2) * kEps / total + carried);
    }
  }
  return t;
}

SupportMoments support_moments(const AnyKernel& kernel, const Surface& surface, Vec2 x,
                               MomentOrders orders, double rel_tol) {
  check_orders(orders);
  return std::visit(
      [&](const auto& k) {
        return with_view(surface, x, k.support(), [&](const LocalSurface& local) {
          return compute(k, local, {0.0, 0.0}, orders, rel_tol);
        });
      },
      kernel);
}

SupportMoments support_moments(const AnyKernel& kernel, const LocalSurface& local, Vec2 p,
                               MomentOrders orders, double rel_tol) {
  check_orders(orders);
  return std::visit([&](const auto& k) { return compute(k, local, p, orders, rel_tol); }, kernel);
}

}  // namespace fsq
