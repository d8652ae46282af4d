#include "fsq/moments/flat_moments.hpp"

#include <array>
#include <boost/math/special_functions/beta.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "fsq/moments/chord_moments.hpp"
#include "fsq/numerics/chebyshev_series.hpp"
#include "fsq/numerics/gauss_kronrod.hpp"

namespace fsq {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kHalfPi = std::numbers::pi / 2;

struct Component {
  bool gradient;  // W'/r table rather than W
  int i, j;
};

/// The list of (table, i, j) with even i, for the cap integrands.
std::vector<Component> components(FlatMomentOrders orders) {
  std::vector<Component> comps;
  for (int g = 0; g < 2; ++g) {
    const int order = g == 0 ? orders.W : orders.dW;
    for (int i = 0; i <= order; i += 2)
      for (int j = 0; i + j <= order; ++j) comps.push_back({g == 1, i, j});
  }
  return comps;
}

/// Cap {eta > d} of the disc for the Gaussian, by Cartesian strips: cap_ij = int_d^delta eta^j
/// I_i(eta) d(eta) with the closed-form chord moments I_i; eta = d + (delta - d) v (2 - v), i.e.
/// delta - eta = (delta - d) u^2 with u = 1 - v, removes the square-root end of c(eta) =
/// sqrt(delta^2 - eta^2) (c = u sqrt((delta - d)(delta + eta))). eta is formed as a sum of
/// nonnegative terms, so it is known to 1.5 ulps relative (five roundings of half an ulp): its
/// rounding moves the chord's Gaussian factor by ~3 (eta/h)^2 eps, where delta - span u^2 (to
/// ~eps delta absolute) would move it by ~4 b (eta/h) eps.
///
/// Error: the quadrature's, plus the rounding of every node's values integrated over the rule
/// (each value's relative bound r_q: the chord's, gaussian_chord_moments, and 2 + j ulps for the
/// Jacobian and eta^j), as int r_q |f_q| (the weighted rule): where the L1 norm times the largest
/// r_q anywhere would charge every node with the rounding of the short chords at the top of the
/// disc.
VectorIntegral gaussian_cap(const GaussianKernel& k, double d, FlatMomentOrders orders,
                            const std::vector<Component>& comps, double rel_tol,
                            bool high_order = false) {
  const double delta = k.support(), span = delta - d;
  const double cuts[] = {0.0, 1.0};
  const std::size_t m = comps.size();
  auto integrand = [&](double v, double* f) {
    const double u = 1 - v, eta = d + span * v * (2 - v), c = u * std::sqrt(span * (delta + eta));
    double iw[kMaxChordOrder + 1], id[kMaxChordOrder + 1];
    GaussianChordBounds bounds;
    // c^2 = span u^2 (delta + eta) while delta^2 - eta^2 = (span u^2 + (delta - d - span))
    // (delta + eta): the rounding of span is a relative u_round / u^2 of c^2 near the top
    const ChordInputErrors inputs{1.5 * kEps * eta, 2.5 * kEps + 0.25 * kEps / (u * u)};
    gaussian_chord_moments(k, eta, c, orders.W, orders.dW, iw, id, &bounds, inputs);
    const double jac = 2 * span * u;
    for (std::size_t q = 0; q < m; ++q) {
      const auto& cp = comps[q];
      f[q] = jac * ipow(eta, cp.j) * (cp.gradient ? id : iw)[cp.i];
      f[m + q] = (cp.gradient ? bounds.dw : bounds.w)[cp.i / 2] + (2 + cp.j) * kEps;
    }
  };
  // The integrand is entire in v but varies like e^{-eta^2/h^2} over the span delta - d: over a
  // span above 1.5 h one G20-K41 panel usually suffices where G10-K21 needs 3-5; below, one
  // G10-K21 panel does (high_order: G20-K41 for a tolerance near the rounding, where G10 would
  // need bisections to agree with K21).
  auto r = high_order || span > 1.5 * k.h()
               ? integrate_gauss_kronrod<41, true>(integrand, cuts, m, rel_tol)
               : integrate_gauss_kronrod<21, true>(integrand, cuts, m, rel_tol);
  for (std::size_t q = 0; q < m; ++q) r.error[q] += r.weighted_l1[q];
  return r;
}

/// Gamma's cap for the Gaussian (mu^W_00 of {eta > d}) as a Chebyshev series in
/// s = sqrt((delta - d)/delta) on [0, 1] (chebyshev_series.hpp), built once per (h, b) from
/// gaussian_cap at 1e-16: the Gamma-only request (orders W = 0, no dW, the figure and Table-I
/// workhorse) then costs one series sum instead of an adaptive Gauss-Kronrod pass over erf and
/// exp. The cap is odd and analytic in s (eta = delta (1 - sigma^2) turns its integrand into an
/// even entire function of sigma), so the series converges geometrically; (delta - d)^{5/2} at
/// d -> delta is just s^5. The series' bound is returned as the estimate of every value; a
/// request tighter than the table serves (GaussianCapTable::serves) keeps the adaptive path.
/// The bound is dominated by the samples' own pessimistic rounding estimate.
class GaussianCapTable {
 public:
  explicit GaussianCapTable(const GaussianKernel& k) : h_(k.h()), b_(k.b()), delta_(k.support()) {
    FlatMomentOrders orders{0, -1, -1};
    const std::vector<Component> comps{{false, 0, 0}};
    series_ = ChebyshevSeries([&](double s, double* err) {
      const double d = delta_ * (1 - s * s);
      if (!(d < delta_)) {
        *err = 0.0;
        return 0.0;
      }
      const auto r = gaussian_cap(k, d, orders, comps, 1e-16);
      *err = r.error[0];
      return r.value[0];
    });
    // d = 0: the largest cap (the integrand is positive: value = L1)
    if (series_.ok()) cap_max_ = series_(1.0);
    double full_W0 = 0.0;
    k.radial_moments(RadialWeight::value, 0.0, delta_, 0, &full_W0);
    full_ = full_circle_trig_moment(0, 0) * full_W0;
  }
  /// The whole disc's Gamma, int_{B_delta} W (a constant of the kernel; the same product that
  /// the general path forms at every call).
  double full() const { return full_; }
  bool ok() const { return series_.ok(); }
  bool matches(const GaussianKernel& k) const {
    return k.h() == h_ && k.b() == b_ && k.support() == delta_;
  }
  double error() const { return series_.error(); }
  /// Whether the series is as good as gaussian_cap at this tolerance would promise at its worst
  /// (rel_tol x the largest L1 norm + the samples' rounding estimate, which gaussian_cap adds too).
  bool serves(double rel_tol) const {
    return series_.ok() && series_.error() <= rel_tol * cap_max_ + series_.sample_error();
  }
  /// The cap at depth d in [0, delta).
  double at_depth(double d) const { return series_(std::sqrt((delta_ - d) / delta_)); }

 private:
  double h_, b_, delta_;
  ChebyshevSeries series_;
  double cap_max_ = 0.0, full_ = 0.0;
};

/// The table of this kernel (built on first use; one cache per thread, so that no lock is taken
/// and every thread builds the same table from the same samples: results do not depend on the
/// thread count).
const GaussianCapTable& gaussian_cap_table(const GaussianKernel& k) {
  static thread_local std::vector<std::unique_ptr<GaussianCapTable>> cache;
  for (const auto& t : cache)
    if (t->matches(k)) return *t;
  if (cache.size() >= 8) cache.erase(cache.begin());
  cache.push_back(std::make_unique<GaussianCapTable>(k));
  return *cache.back();
}

/// Cap for a polynomial kernel, in polar coordinates about the kernel centre (its radial moments
/// are exact): theta = theta0 + tau, r from d/sin(theta) to delta; the gap delta - d/sin(theta) =
/// 2 delta cos(theta0 + tau/2) sin(tau/2) / sin(theta) is formed without cancellation.
VectorIntegral polar_cap(const PiecewisePolynomialKernel& k, double d, FlatMomentOrders orders,
                         const std::vector<Component>& comps, double rel_tol) {
  const double delta = k.support(), a = std::sqrt((delta - d) * (delta + d));
  // theta0 and pi/2 - theta0 from atan2 of the accurate half-chord a: asin(d/delta) and
  // pi/2 - theta0 would both lose digits when the support barely touches the surface.
  const double theta0 = std::atan2(d, a), tau_max = std::atan2(a, d);
  const double sin0 = d / delta, cos0 = a / delta;
  std::vector<double> cuts{0.0};
  // The integrand is singular at theta = 0, a distance theta0 below tau = 0: grade towards it.
  if (theta0 > 0 && theta0 < kHalfPi / 8)
    for (double t = 4 * theta0; t < kHalfPi / 4; t *= 4) cuts.push_back(t - theta0);
  for (double r : k.breakpoints())
    if (r > d) cuts.push_back(std::asin(d / r) - theta0);
  cuts.push_back(tau_max);
  std::sort(cuts.begin(), cuts.end());
  auto integrand = [&](double tau, double* f) {
    // sin, cos of theta0 + tau by the addition theorem: accurate when theta is near pi/2
    const double st = std::sin(tau), ct = std::cos(tau), sh = std::sin(tau / 2),
                 ch = std::cos(tau / 2);
    const double s = sin0 * ct + cos0 * st, c = cos0 * ct - sin0 * st;
    const double gap = 2 * delta * (cos0 * ch - sin0 * sh) * sh / s;
    double rw[kMaxRadialOrder + 1], rd[kMaxRadialOrder + 1];
    if (orders.W >= 0) k.radial_moments_to_edge(RadialWeight::value, gap, orders.W, rw);
    if (orders.dW >= 0) k.radial_moments_to_edge(RadialWeight::gradient, gap, orders.dW, rd);
    for (std::size_t q = 0; q < comps.size(); ++q) {
      const auto& cp = comps[q];
      // factor 2: theta and pi - theta give the same contribution for even i
      f[q] = 2.0 * ipow(c, cp.i) * ipow(s, cp.j) * (cp.gradient ? rd : rw)[cp.i + cp.j];
    }
  };
  return integrate_gauss_kronrod(integrand, cuts, comps.size(), rel_tol);
}

template <RadialKernel K>
FlatMoments flat_moments_for(const K& k, double d, FlatMomentOrders orders, double rel_tol,
                             bool use_series) {
  if (!(d >= 0.0) || !std::isfinite(d))
    throw std::invalid_argument("depth must be >= 0 and finite");
  const double delta = k.support();
  FlatMoments out;
  out.depth = d;
  out.W = MomentTable(orders.W);
  out.dW = MomentTable(orders.dW);
  if (std::max(orders.W, orders.dW) > std::min(kMaxRadialOrder, kMaxChordOrder))
    throw std::invalid_argument("moment order too high");

  if constexpr (std::is_same_v<K, GaussianKernel>) {
    // Gamma only: the cap from its series (GaussianCapTable), without the general bookkeeping
    if (orders.W == 0 && orders.dW < 0 && orders.chord < 0 && use_series) {
      const GaussianCapTable& table = gaussian_cap_table(k);
      if (table.serves(rel_tol)) {
        const double full = table.full();
        const double cap = d < delta ? table.at_depth(d) : 0.0;
        const double e =
            (d < delta ? table.error() : 0.0) + 4 * kEps * (std::abs(full) + std::abs(cap));
        out.W.set(0, 0, full - cap, e);
        out.evaluations = 1;
        return out;
      }
    }
  }
  // Full-disc moments: angular beta integral times the radial moment over (0, delta).
  double full_W[kMaxRadialOrder + 1] = {}, full_dW[kMaxRadialOrder + 1] = {};
  if (orders.W >= 0) k.radial_moments(RadialWeight::value, 0.0, delta, orders.W, full_W);
  if (orders.dW >= 0) k.radial_moments(RadialWeight::gradient, 0.0, delta, orders.dW, full_dW);

  const auto comps = components(orders);
  std::vector<double> cap(comps.size(), 0.0), cap_err(comps.size(), 0.0);
  if (d < delta && !comps.empty()) {
    VectorIntegral r;
    if constexpr (std::is_same_v<K, GaussianKernel>)
      r = gaussian_cap(k, d, orders, comps, rel_tol);
    else
      r = polar_cap(k, d, orders, comps, rel_tol);
    cap = r.value;
    cap_err = r.error;
    out.evaluations += r.evaluations;
    out.converged = out.converged && r.converged;
  }
  for (std::size_t q = 0; q < comps.size(); ++q) {
    const auto& cp = comps[q];
    const double full =
        full_circle_trig_moment(cp.i, cp.j) * (cp.gradient ? full_dW : full_W)[cp.i + cp.j];
    const double v = full - cap[q];
    const double e = cap_err[q] + 4 * kEps * (std::abs(full) + std::abs(cap[q]));
    (cp.gradient ? out.dW : out.W).set(cp.i, cp.j, v, e);
  }

  // The free-surface piece: the chord at eta = d.
  out.chord.assign(std::max(orders.chord + 1, 0), 0.0);
  out.chord_error.assign(out.chord.size(), 0.0);
  if (d < delta && orders.chord >= 0) {
    const double a = std::sqrt((delta - d) * (delta + d));
    out.evaluations += chord_moments(k, RadialWeight::value, d, a, orders.chord, out.chord.data(),
                                     out.chord_error.data());
  }
  return out;
}

}  // namespace

MomentTable::MomentTable(int order)
    : order_(order),
      value_(std::size_t((order + 1) * (order + 1)), 0.0),
      error_(std::size_t((order + 1) * (order + 1)), 0.0) {}

double full_circle_trig_moment(int i, int j) {
  if (i % 2 != 0 || j % 2 != 0) return 0.0;
  // int_0^{2pi} cos^i sin^j = 2 B((i+1)/2, (j+1)/2), tabulated once
  constexpr int kN = kMaxRadialOrder + 1;
  static const auto table = [] {
    std::array<std::array<double, kN>, kN> t{};
    for (int a = 0; a < kN; a += 2)
      for (int b = 0; b < kN; b += 2)
        t[a][b] = 2.0 * boost::math::beta((a + 1) / 2.0, (b + 1) / 2.0);
    return t;
  }();
  if (i < kN && j < kN) return table[i][j];
  return 2.0 * boost::math::beta((i + 1) / 2.0, (j + 1) / 2.0);
}

double gaussian_gamma_cap_integrand(const GaussianKernel& k, double depth, double u) {
  const double delta = k.support(), span = delta - depth;
  const double eta = depth + span * (1 - u) * (1 + u), c = u * std::sqrt(span * (delta + eta));
  double iw[1], e[1];
  chord_moments(k, RadialWeight::value, eta, c, 0, iw, e);
  return 2 * span * u * iw[0];
}

std::pair<double, double> flat_gamma_complement(const AnyKernel& kernel, double depth) {
  if (!(depth >= 0.0) || !std::isfinite(depth))
    throw std::invalid_argument("depth must be >= 0 and finite");
  const double delta = std::visit([](const auto& k) { return k.support(); }, kernel);
  if (depth >= delta) return {0.0, 0.0};
  const std::vector<Component> comps{{false, 0, 0}};
  const FlatMomentOrders orders{0, -1, -1};
  // The cap's integrand is positive: its estimate is relative to the cap itself. 1e-15: the
  // rule's estimate |K - G| (the Gauss rule's error) cannot fall much below that on its rounding.
  const VectorIntegral r = std::visit(
      [&](const auto& k) {
        if constexpr (std::is_same_v<std::decay_t<decltype(k)>, GaussianKernel>)
          return gaussian_cap(k, depth, orders, comps, 1e-15, true);
        else
          return polar_cap(k, depth, orders, comps, 1e-15);
      },
      kernel);
  return {r.value[0], r.error[0]};
}

FlatMoments flat_moments(const AnyKernel& kernel, double depth, FlatMomentOrders orders,
                         double rel_tol) {
  return std::visit(
      [&](const auto& k) { return flat_moments_for(k, depth, orders, rel_tol, true); }, kernel);
}

FlatMoments flat_moments(const AnyKernel& kernel, double depth, FlatMomentOrders orders) {
  return std::visit([&](const auto& k) { return flat_moments_for(k, depth, orders, 1e-14, false); },
                    kernel);
}

}  // namespace fsq
