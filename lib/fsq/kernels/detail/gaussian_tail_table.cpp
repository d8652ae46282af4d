#include "fsq/kernels/detail/gaussian_tail_table.hpp"

#include <algorithm>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include "fsq/numerics/chebyshev_series.hpp"

namespace fsq {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr int kMaxFunctions = 2 * (kMaxRadialOrder + 1) + 1;
constexpr int kMaxDegree = 40;  // (the largest D tried)

}  // namespace

/// The scaled functions F at the gaps gs (any order), to ~1e-18 relative: the tails as sums of
/// positive (W) or negative (W'/r) terms in long double, by the 20-point Gauss-Legendre rule on the
/// intervals between consecutive gaps (each much shorter than h, where the entire integrand is a
/// polynomial to far below that precision), accumulated from the edge g = 0 inwards. W is the
/// kernel's own, c e^{-b^2} expm1((delta - r)(delta + r)/h^2) with its double constants.
std::vector<long double> GaussianTailTable::exact(const GaussianKernel& k,
                                                  std::vector<double> gs) const {
  using G = boost::math::quadrature::gauss<long double, 20>;
  const auto F = std::size_t(functions_);
  std::vector<std::size_t> order(gs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return gs[a] < gs[b]; });
  const long double delta = delta_, h2 = (long double)(h_)*h_, c = k.normalisation(),
                    tail = k.tail();
  const long double cw = c * tail, cg = -2 * c * tail / h2;
  std::vector<long double> acc(F, 0.0L);
  std::vector<long double> out(gs.size() * F);
  long double at = 0.0L;
  auto add = [&](long double u, long double w) {  // a node at distance u from the edge
    const long double r = delta - u, E = std::expm1((u * (delta + r)) / h2);
    long double tv = w * r * cw * E, tg = w * r * cg * (1 + E);
    for (int n = 0; n <= n_value_; ++n, tv *= r) acc[std::size_t(n)] += tv;
    for (int n = 0; n <= n_gradient_; ++n, tg *= r) acc[std::size_t(n_value_ + 1 + n)] += tg;
  };
  for (std::size_t i : order) {
    const long double g = gs[i];
    if (g > at) {
      const long double mid = 0.5L * (at + g), half = 0.5L * (g - at);
      for (std::size_t j = 0; j < G::abscissa().size(); ++j) {  // (20 nodes: 10 +- pairs)
        add(mid - half * G::abscissa()[j], half * G::weights()[j]);
        add(mid + half * G::abscissa()[j], half * G::weights()[j]);
      }
      at = g;
    }
    for (int n = 0; n <= n_value_; ++n) out[i * F + std::size_t(n)] = acc[std::size_t(n)] / (g * g);
    for (int n = 0; n <= n_gradient_; ++n) {
      const std::size_t q = std::size_t(n_value_ + 1 + n);
      out[i * F + q] = acc[q] / g;
    }
    if (weight_) {  // W itself at this gap, as W_gap forms it
      const long double r = delta - g;
      out[i * F + F - 1] = cw * std::expm1((g * (delta + r)) / h2) / g;
    }
  }
  return out;
}

GaussianTailTable::GaussianTailTable(const GaussianKernel& k, int n_value, int n_gradient,
                                     bool weight)
    : h_(k.h()),
      b_(k.b()),
      delta_(k.support()),
      n_value_(n_value),
      n_gradient_(n_gradient),
      weight_(weight),
      functions_(std::max(n_value, -1) + 1 + std::max(n_gradient, -1) + 1 + int(weight)) {
  if (functions_ == 0 || n_value > kMaxRadialOrder || n_gradient > kMaxRadialOrder) return;
  // the exponent (delta^2 - r^2)/h^2 moves by at most 2 b^2 / P across a panel
  panels_ = std::max(4, int(std::ceil(2 * b_ * b_ / 1.5)));
  width_ = delta_ / panels_;
  inv_width_ = panels_ / delta_;
  const auto F = std::size_t(functions_);
  for (int D = 16; D <= 40; D += 8) {
    const auto uD = std::size_t(D);
    degree_ = D;  // (the checks below evaluate the table being built)
    coef_.assign(std::size_t(panels_) * uD * F, 0.0);
    // every node and check point of every panel, sampled in one pass
    std::vector<double> gs;
    for (int p = 0; p < panels_; ++p) {
      for (int j = 0; j < D; ++j)
        gs.push_back(p * width_ + 0.5 * width_ * (1 + std::cos(std::numbers::pi * (j + 0.5) / D)));
      for (int j = 0; j < 2 * D; ++j) gs.push_back(p * width_ + width_ * (j + 0.37) / (2 * D));
    }
    const std::vector<long double> f = exact(k, gs);  // [point][function]
    const std::size_t per_panel = 3 * uD;
    double worst_deviation = 0.0, bound = 0.0;
    for (int p = 0; p < panels_; ++p) {
      const std::size_t base = std::size_t(p) * per_panel;
      double* c = &coef_[std::size_t(p) * uD * F];
      // in long double: each coefficient then rounds to its own size (double sums would leave
      // every coefficient an absolute error ~eps max|f|, ~1e-15 summed over D of them)
      std::vector<long double> cl(uD * F, 0.0L);
      for (int m = 0; m < D; ++m)
        for (int j = 0; j < D; ++j) {
          const long double w = (m == 0 ? 1.0L : 2.0L) / D *
                                std::cos(m * std::numbers::pi_v<long double> * (j + 0.5L) / D);
          for (std::size_t q = 0; q < F; ++q)
            cl[std::size_t(m) * F + q] += w * f[(base + std::size_t(j)) * F + q];
        }
      for (std::size_t i = 0; i < cl.size(); ++i) c[i] = double(cl[i]);
      std::vector<double> smallest(F, HUGE_VAL), deviation(F, 0.0);
      for (std::size_t j = 0; j < per_panel; ++j) {
        const double g = gs[base + j];
        double v[kMaxRadialOrder + 1], d[kMaxRadialOrder + 1], w = 0.0;
        tails(g, v, d, &w);
        for (std::size_t q = 0; q < F; ++q) {
          const double exact_q = double(f[(base + j) * F + q]);
          const int n = int(q) - (n_value_ + 1);
          const double approx = weight_ && q + 1 == F ? w / g : n < 0 ? v[q] / (g * g) : d[n] / g;
          smallest[q] = std::min(smallest[q], std::abs(exact_q));
          if (j >= uD)
            deviation[q] = std::max(deviation[q], std::abs(approx - exact_q) / std::abs(exact_q));
        }
      }
      for (std::size_t q = 0; q < F; ++q) {
        // rounding: the sum's 8 eps of sum |c_m|, and T_m's own, eps sum m^2 |c_m|
        // (chebyshev_by_doubling)
        double tail = 0.0, total = 0.0, powers = 0.0;
        for (int m = 0; m < D; ++m) {
          const double a = std::abs(c[std::size_t(m) * F + q]);
          total += a;
          powers += double(m) * m * a;
          if (m >= 3 * D / 4) tail += a;
        }
        worst_deviation = std::max(worst_deviation, deviation[q]);
        bound = std::max(bound,
                         2 * deviation[q] + (2 * tail + kEps * (8 * total + powers)) / smallest[q]);
      }
    }
    relative_error_ = bound;
    if (worst_deviation <= 4 * kEps) {
      ok_ = relative_error_ <= 1e-14;
      return;
    }
  }
  ok_ = relative_error_ <= 1e-15;
}

void GaussianTailTable::tails(double gap, double* value, double* gradient, double* weight) const {
  gap = std::min(gap, delta_);
  if (!(gap > 0)) {
    for (int n = 0; n <= n_value_; ++n) value[n] = 0.0;
    for (int n = 0; n <= n_gradient_; ++n) gradient[n] = 0.0;
    if (weight_ && weight != nullptr) *weight = 0.0;
    return;
  }
  const int p = std::min(int(gap * inv_width_), panels_ - 1);
  const double t = 2 * (gap - p * width_) * inv_width_ - 1;
  const int F = functions_;
  const double* c = &coef_[std::size_t(p) * std::size_t(degree_) * std::size_t(F)];
  // T_m(t) by doubling (chebyshev_series.hpp; Clenshaw's latency would make this the integrand's
  // dearest part), then sum_m c_m T_m for all functions at once, even and odd m in separate
  // accumulators
  double T[kMaxDegree];
  chebyshev_by_doubling(t, std::size_t(degree_), T);
  double even[kMaxFunctions], odd[kMaxFunctions];
  for (int q = 0; q < F; ++q) {
    even[q] = c[q];
    odd[q] = t * c[F + q];
  }
  for (int m = 2; m + 1 < degree_; m += 2) {
    const double *ce = c + m * F, *co = ce + F;
    for (int q = 0; q < F; ++q) {
      even[q] += T[m] * ce[q];
      odd[q] += T[m + 1] * co[q];
    }
  }
  // (D even: the loop took every term)
  const double g2 = gap * gap;
  for (int n = 0; n <= n_value_; ++n) value[n] = g2 * (even[n] + odd[n]);
  for (int n = 0; n <= n_gradient_; ++n) {
    const int q = n_value_ + 1 + n;
    gradient[n] = gap * (even[q] + odd[q]);
  }
  if (weight_ && weight != nullptr) *weight = gap * (even[F - 1] + odd[F - 1]);
}

const GaussianTailTable& GaussianTailTable::of(const GaussianKernel& k, int n_value, int n_gradient,
                                               bool weight) {
  static thread_local std::vector<std::unique_ptr<GaussianTailTable>> cache;
  for (const auto& t : cache)
    if (t->matches(k, n_value, n_gradient, weight)) return *t;
  if (cache.size() >= 8) cache.erase(cache.begin());
  cache.push_back(std::make_unique<GaussianTailTable>(k, n_value, n_gradient, weight));
  return *cache.back();
}

}  // namespace fsq
