#include "fsq/flat_moments.hpp"

#include <boost/math/special_functions/beta.hpp>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "fsq/chebyshev_series.hpp"
#include "fsq/chord_moments.hpp"
#include "fsq/gauss_kronrod.hpp"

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
/// I_i(eta) d(eta) with the closed-form chord moments I_i; eta = delta - (delta - d) u^2 removes
/// the square-root end of c(eta) = sqrt(delta^2 - eta^2) (c = u sqrt((delta - d)(delta + eta))).
VectorIntegral gaussian_cap(const GaussianKernel& k, double d, FlatMomentOrders orders,
                            const std::vector<Component>& comps, double rel_tol) {
  const double delta = k.support(), span = delta - d;
  const double cuts[] = {0.0, 1.0};
  auto integrand = [&](double u, double* f) {
    const double eta = delta - span * u * u, c = u * std::sqrt(span * (delta + eta));
    double iw[kMaxChordOrder + 1], id[kMaxChordOrder + 1];
    gaussian_chord_moments(k, eta, c, orders.W, orders.dW, iw, id);
    const double jac = 2 * span * u;
    for (std::size_t q = 0; q < comps.size(); ++q) {
      const auto& cp = comps[q];
      f[q] = jac * ipow(eta, cp.j) * (cp.gradient ? id : iw)[cp.i];
    }
  };
  // The integrand is entire in u but varies like e^{-eta^2/h^2} over the span delta - d: over a
  // span above 1.5 h one G20-K41 panel usually suffices where G10-K21 needs 3-5; below, one
  // G10-K21 panel does.
  auto r = span > 1.5 * k.h() ? integrate_gauss_kronrod<41>(integrand, cuts, comps.size(), rel_tol)
                              : integrate_gauss_kronrod<21>(integrand, cuts, comps.size(), rel_tol);
  // The chord moments carry a relative error up to (8 (i/2 + 2) + 4 b^2) eps (the rounding of the
  // Gaussian's exponents, chord_moments.cpp): add it, over the L1 norm, to the quadrature's estimate.
  for (std::size_t q = 0; q < comps.size(); ++q)
    r.error[q] += (8.0 * (comps[q].i / 2 + 2) + 4 * k.b() * k.b()) * kEps * r.l1[q];
  return r;
}

/// The Gaussian's caps (mu^W_ij and mu^dW_ij of {eta > d}, every component of the orders) as
/// Chebyshev series in s = sqrt((delta - d)/delta) on [0, 1] (chebyshev_series.hpp), built once
/// per (b, orders) for the unit kernel h = 1 from gaussian_cap at 1e-15 and scaled to any h:
/// W(r; h) = W(r/h; 1)/h^2, so mu^W_ij(d; h) = h^{i+j} mu^W_ij(d/h; 1) and mu^dW_ij(d; h) =
/// h^{i+j-2} mu^dW_ij(d/h; 1). A request then costs one series sum per component instead of an
/// adaptive Gauss-Kronrod pass over erf and exp (the figures', Table I's and the study's
/// workhorse; Gamma alone was the first such table). Each cap is analytic in s: with
/// eta = delta (1 - s^2 u^2) the strip integrand is s^{i+3} times an entire function of s^2 and u
/// (for Gamma, (delta - d)^{5/2} at d -> delta is just s^5), so the series converge geometrically.
///
/// Scale: each series is of the cap over L_q, the moment's L1 norm over the lower half-disc (in
/// Omega* at every depth d >= 0, so L_q bounds the moment's L1 norm from below), so that all
/// are O(1) and meet the same noise floor. serves(rel_tol): every component's bound within
/// rel_tol L_q plus its samples' rounding estimate (what gaussian_cap at rel_tol would promise at
/// its worst, which adds that rounding too); a tighter request keeps the adaptive path. The
/// estimate of each value: the series' bound, the rounding of full - cap, of the scaling, and of
/// d/h (times a bound on the cap's slope in the depth, |d^j sigma_i| <= b^{i+j} 2 b max|K|).
/// Samples at 1e-15, not 1e-16: the same series (against the adaptive path at 1000 depths, orders
/// up to (6, 6), b = 2, 3, 4: within 5.3e-15 of the moment's scale, and within the two estimates)
/// and a table built in 1-20 ms instead of 0.1-2 s (at 1e-16 the dW caps bisect to the rule's floor).
/// A component whose series does not converge (b = 2 from orders 4) leaves its table unused.
class GaussianCapTable {
 public:
  GaussianCapTable(double b, FlatMomentOrders orders)
      : b_(b), orders_{orders.W, orders.dW, -1}, comps_(components(orders_)) {
    const GaussianKernel unit(1.0, b);
    const FlatMomentOrders cap_orders{orders.W, orders.dW, -1};
    double full_W[kMaxRadialOrder + 1] = {}, full_dW[kMaxRadialOrder + 1] = {};
    if (orders.W >= 0) unit.radial_moments(RadialWeight::value, 0.0, b, orders.W, full_W);
    if (orders.dW >= 0) unit.radial_moments(RadialWeight::gradient, 0.0, b, orders.dW, full_dW);
    // every component's caps from one gaussian_cap call a sample point (the series of all
    // components sample the same points while they converge alike)
    std::map<double, VectorIntegral> samples;
    auto sample = [&](double s) -> const VectorIntegral& {
      auto it = samples.find(s);
      if (it == samples.end()) {
        const double d = b * (1 - s * s);
        VectorIntegral r;
        if (d < b) {
          r = gaussian_cap(unit, d, cap_orders, comps_, 1e-15);
        } else {
          r.value.assign(comps_.size(), 0.0);
          r.error.assign(comps_.size(), 0.0);
        }
        it = samples.emplace(s, std::move(r)).first;
      }
      return it->second;
    };
    ok_ = !comps_.empty();
    for (std::size_t q = 0; q < comps_.size() && ok_; ++q) {
      const Component& cp = comps_[q];
      const double* radial = cp.gradient ? full_dW : full_W;
      // |K|'s radial moment is |K's| (W > 0, W'/r < 0 on [0, delta)); |cos^i sin^j| over the
      // circle is 2 B((i+1)/2, (j+1)/2) for every i, j; half of it for the lower half-disc
      const double L = 0.5 * 2.0 * boost::math::beta((cp.i + 1) / 2.0, (cp.j + 1) / 2.0) *
                       std::abs(radial[cp.i + cp.j]);
      const double k_max = cp.gradient ? std::abs(unit.dW_over_r(0.0)) : unit.W(0.0);
      Series e;
      e.scale = L;
      e.full = full_circle_trig_moment(cp.i, cp.j) * radial[cp.i + cp.j];
      e.slope = std::pow(b, cp.i + cp.j) * 2 * b * k_max;
      e.series = ChebyshevSeries([&](double s, double* err) {
        const VectorIntegral& r = sample(s);
        *err = r.error[q] / L;
        return r.value[q] / L;
      });
      ok_ = e.series.ok();
      min_tol_ = std::max(min_tol_, e.series.error() - e.series.sample_error());
      series_.push_back(std::move(e));
    }
  }
  bool matches(double b, FlatMomentOrders o) const { return b == b_ && o.W == orders_.W && o.dW == orders_.dW; }
  bool serves(double rel_tol) const { return ok_ && min_tol_ <= rel_tol; }
  /// The moments at depth d >= 0 for the kernel k (of this table's b) into W and dW.
  void fill(const GaussianKernel& k, double d, MomentTable& W, MomentTable& dW) const {
    const double h = k.h(), t = d / h;
    const double s = t < b_ ? std::sqrt((b_ - t) / b_) : 0.0;
    for (std::size_t q = 0; q < comps_.size(); ++q) {
      const Component& cp = comps_[q];
      const Series& e = series_[q];
      const double cap = t < b_ ? e.scale * e.series(s) : 0.0;
      const double cap_error = t < b_ ? e.scale * e.series.error() + kEps * t * e.slope : 0.0;
      const double v = e.full - cap;
      const double factor = ipow(h, cp.i + cp.j) / (cp.gradient ? h * h : 1.0);
      const double value = v * factor;
      const double error = (cap_error + 4 * kEps * (std::abs(e.full) + std::abs(cap))) * factor +
                           (cp.i + cp.j + 3) * kEps * std::abs(value);
      (cp.gradient ? dW : W).set(cp.i, cp.j, value, error);
    }
  }

 private:
  struct Series {
    ChebyshevSeries series;  ///< cap / scale in s
    double scale = 1.0, full = 0.0, slope = 0.0;
  };
  double b_;
  FlatMomentOrders orders_;
  std::vector<Component> comps_;
  std::vector<Series> series_;
  bool ok_ = false;
  double min_tol_ = 0.0;  ///< the smallest rel_tol served
};

/// The highest orders tabulated (a larger request keeps the adaptive path: its table would take
/// longer to build than most scenes take to evaluate).
constexpr int kMaxTableOrder = 6;

/// The table of this b and orders (built on first use; one cache per thread, so that no lock is
/// taken and every thread builds the same table from the same samples: results do not depend on
/// the thread count).
const GaussianCapTable& gaussian_cap_table(double b, FlatMomentOrders orders) {
  static thread_local std::vector<std::unique_ptr<GaussianCapTable>> cache;
  for (const auto& t : cache)
    if (t->matches(b, orders)) return *t;
  if (cache.size() >= 8) cache.erase(cache.begin());
  cache.push_back(std::make_unique<GaussianCapTable>(b, orders));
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
    const double st = std::sin(tau), ct = std::cos(tau), sh = std::sin(tau / 2), ch = std::cos(tau / 2);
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
FlatMoments flat_moments_for(const K& k, double d, FlatMomentOrders orders, double rel_tol, double table_tol) {
  if (!(d >= 0.0) || !std::isfinite(d)) throw std::invalid_argument("depth must be >= 0 and finite");
  const double delta = k.support();
  FlatMoments out;
  out.depth = d;
  out.W = MomentTable(orders.W);
  out.dW = MomentTable(orders.dW);
  if (std::max(orders.W, orders.dW) > std::min(kMaxRadialOrder, kMaxChordOrder))
    throw std::invalid_argument("moment order too high");

  bool tabulated = false;
  if constexpr (std::is_same_v<K, GaussianKernel>) {
    // the caps from their series (GaussianCapTable), when the table is as good as asked
    if (table_tol > 0 && std::max(orders.W, orders.dW) >= 0 && orders.W <= kMaxTableOrder &&
        orders.dW <= kMaxTableOrder) {
      const GaussianCapTable& table = gaussian_cap_table(k.b(), orders);
      if (table.serves(table_tol)) {
        table.fill(k, d, out.W, out.dW);
        out.evaluations = 1;
        out.tabulated = tabulated = true;
      }
    }
  }
  if (!tabulated) {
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
      for (int b = 0; b < kN; b += 2) t[a][b] = 2.0 * boost::math::beta((a + 1) / 2.0, (b + 1) / 2.0);
    return t;
  }();
  if (i < kN && j < kN) return table[i][j];
  return 2.0 * boost::math::beta((i + 1) / 2.0, (j + 1) / 2.0);
}

double gaussian_gamma_cap_integrand(const GaussianKernel& k, double depth, double u) {
  const double delta = k.support(), span = delta - depth;
  const double eta = delta - span * u * u, c = u * std::sqrt(span * (delta + eta));
  double iw[1], e[1];
  chord_moments(k, RadialWeight::value, eta, c, 0, iw, e);
  return 2 * span * u * iw[0];
}

FlatMoments flat_moments(const AnyKernel& kernel, double depth, FlatMomentOrders orders,
                         double rel_tol) {
  return flat_moments(kernel, depth, orders, rel_tol, rel_tol);
}

FlatMoments flat_moments(const AnyKernel& kernel, double depth, FlatMomentOrders orders, double rel_tol,
                         double table_tol) {
  return std::visit([&](const auto& k) { return flat_moments_for(k, depth, orders, rel_tol, table_tol); },
                    kernel);
}

FlatMoments flat_moments(const AnyKernel& kernel, double depth, FlatMomentOrders orders) {
  return std::visit([&](const auto& k) { return flat_moments_for(k, depth, orders, 1e-14, 0.0); }, kernel);
}

}  // namespace fsq
