// Globally adaptive Gauss-Kronrod (G10-K21 or G20-K41) quadrature of a vector-valued integrand on
// [a, b], starting from given breakpoints (where the caller knows the integrand is not smooth).
//
// Why not Boost's or GSL's driver: both integrate one scalar at a time, and fsq's integrands
// are 10-60 moments sharing one (expensive) geometry per node. Boost supplies the nodes and
// weights; this file only adds the vector bookkeeping.
//
// Estimate: per panel and component, |K21 - G10| (the error of the Gauss rule, so a bound that
// is pessimistic for the Kronrod value returned) plus a round-off floor 4 eps int |f| over the
// panel. The panel whose worst component is largest relative to its tolerance is bisected
// until every component's summed |K21 - G10| is at most rel_tol times its L1 norm int |f|
// (the tolerance of Boost's integrators: relative to the L1 norm, so a component that cancels
// to ~0 is not chased below round-off), or max_panels is reached (then converged = false).
// The round-off floor is reported in the error but not chased: bisection cannot lower it.
//
// Weighted (the second template argument true): the integrand writes m more values, weights
// w_c(t) >= 0 (bounds on the relative rounding of each component's value at the node), and the
// result holds weighted_l1[c] = sum_k wk_k w_c(t_k) |f_c(t_k)| over every panel kept: exactly the
// bound on what those roundings do to the Kronrod sum, at one multiply-add per component.
#pragma once

#include <algorithm>
#include <array>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace fsq {

/// The panel cap when the caller names none: 400 panels of 21 nodes, far more than a smooth
/// integrand split at its breakpoints needs; a rule that reaches it reports converged = false.
inline constexpr int kDefaultMaxPanels = 400;

/// The result of a vector integral: value, error estimate and L1 norm per component.
struct VectorIntegral {
  std::vector<double> value, error, l1;
  std::vector<double> weighted_l1;  ///< sum of w_c |f_c| by the rule (weighted rules only)
  int evaluations = 0;
  int panels = 0;
  bool converged = true;
};

namespace detail {

/// The (2n+1)-point Kronrod extension of the n-point Gauss rule, n even (10 or 20): nodes
/// x[0] = 0, ..., x[n]; the Gauss nodes are x[1], x[3], ..., x[n-1].
template <int N>
struct KronrodRule {
  static constexpr int kGauss = (N - 1) / 2;
  static constexpr int kHalf = kGauss + 1;  // nonnegative Kronrod nodes
  std::array<double, kHalf> x, wk, wg;
  KronrodRule() {
    using K = boost::math::quadrature::gauss_kronrod<double, N>;
    using G = boost::math::quadrature::gauss<double, kGauss>;
    for (int i = 0; i < kHalf; ++i) {
      x[i] = K::abscissa()[i];
      wk[i] = K::weights()[i];
      wg[i] = 0.0;
    }
    for (int i = 0; i < kGauss / 2; ++i) wg[2 * i + 1] = G::weights()[i];
  }
  static const KronrodRule& get() {
    static const KronrodRule rule;
    return rule;
  }
};

struct Panel {
  double a, b;
  std::vector<double> value, error, l1, weighted_l1;
  double badness;  // max over components of error / (rel_tol l1)
};

}  // namespace detail

/// Integrates f over [breaks.front(), breaks.back()], f(t, out) writing m components to out.
/// N = 21 (G10-K21, the default) or 41 (G20-K41, for very smooth integrands on long panels).
/// abs_tol (empty, or one per component): a component also counts as converged when its summed
/// estimate is at most abs_tol[c] (for a part of a sum whose other terms set the accuracy needed).
template <int N = 21, bool Weighted = false, class F>
VectorIntegral integrate_gauss_kronrod(F&& f, std::span<const double> breaks, std::size_t m,
                                       double rel_tol = 1e-14, int max_panels = kDefaultMaxPanels,
                                       std::span<const double> abs_tol = {}) {
  static_assert(N == 21 || N == 41, "Kronrod rules with an even Gauss order");
  const auto& rule = detail::KronrodRule<N>::get();
  constexpr int half_nodes = detail::KronrodRule<N>::kHalf;
  constexpr double eps = std::numeric_limits<double>::epsilon();
  // keeps a panel's error over a zero allowance finite, and larger than over any other
  constexpr double kTinyAllowance = 1e-300;
  const std::size_t stored = Weighted ? 2 * m : m;  // the weights after the components
  std::vector<double> fx(stored), fp(stored), fm(stored);
  VectorIntegral total;

  auto evaluate = [&](double a, double b) {
    detail::Panel p{a,
                    b,
                    std::vector<double>(m, 0.0),
                    std::vector<double>(m, 0.0),
                    std::vector<double>(m, 0.0),
                    std::vector<double>(Weighted ? m : 0, 0.0),
                    0.0};
    std::vector<double> gauss(m, 0.0);
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    f(mid, fx.data());
    for (std::size_t c = 0; c < m; ++c) {
      p.value[c] = rule.wk[0] * fx[c];
      p.l1[c] = rule.wk[0] * std::abs(fx[c]);
    }
    if constexpr (Weighted)
      for (std::size_t c = 0; c < m; ++c)
        p.weighted_l1[c] = rule.wk[0] * fx[m + c] * std::abs(fx[c]);
    for (int i = 1; i < half_nodes; ++i) {
      f(mid - half * rule.x[i], fm.data());
      f(mid + half * rule.x[i], fp.data());
      const double wk = rule.wk[i], wg = rule.wg[i];
      for (std::size_t c = 0; c < m; ++c) {
        const double s = fm[c] + fp[c];
        p.value[c] += wk * s;
        p.l1[c] += wk * (std::abs(fm[c]) + std::abs(fp[c]));
      }
      if constexpr (Weighted)
        for (std::size_t c = 0; c < m; ++c)
          p.weighted_l1[c] += wk * (fm[m + c] * std::abs(fm[c]) + fp[m + c] * std::abs(fp[c]));
      if (i % 2 == 1)  // (the Gauss nodes: x[1], x[3], ...; wg = 0 at the others)
        for (std::size_t c = 0; c < m; ++c) gauss[c] += wg * (fm[c] + fp[c]);
    }
    total.evaluations += N;
    const double scale = std::abs(half);
    for (std::size_t c = 0; c < m; ++c) {
      p.value[c] *= half;
      gauss[c] *= half;
      p.l1[c] *= scale;
      p.error[c] = std::abs(p.value[c] - gauss[c]);
    }
    for (double& w : p.weighted_l1) w *= scale;
    return p;
  };

  std::vector<detail::Panel> panels;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    if (breaks[k + 1] > breaks[k]) panels.push_back(evaluate(breaks[k], breaks[k + 1]));
  }
  std::vector<double> err(m), l1(m);
  while (true) {
    std::fill(err.begin(), err.end(), 0.0);
    std::fill(l1.begin(), l1.end(), 0.0);
    for (const auto& p : panels) {
      for (std::size_t c = 0; c < m; ++c) {
        err[c] += p.error[c];
        l1[c] += p.l1[c];
      }
    }
    auto allowed = [&](std::size_t c) {
      return abs_tol.empty() ? rel_tol * l1[c] : std::max(rel_tol * l1[c], abs_tol[c]);
    };
    bool done = true;
    for (std::size_t c = 0; c < m; ++c) done = done && err[c] <= allowed(c);
    for (std::size_t c = 0; c < m; ++c) err[c] += 4 * eps * l1[c];  // round-off floor
    if (done || int(panels.size()) >= max_panels) {
      total.converged = done;
      break;
    }
    // Bisect the panel that contributes most to the worst components.
    std::size_t worst = 0;
    double worst_badness = -1.0;
    for (std::size_t k = 0; k < panels.size(); ++k) {
      double badness = 0.0;
      for (std::size_t c = 0; c < m; ++c) {
        const double a = allowed(c);
        if (err[c] - 4 * eps * l1[c] > a)
          badness = std::max(badness, panels[k].error[c] / (a + kTinyAllowance));
      }
      if (badness > worst_badness) {
        worst_badness = badness;
        worst = k;
      }
    }
    const double a = panels[worst].a, b = panels[worst].b, mid = 0.5 * (a + b);
    if (!(mid > a && mid < b)) {  // panel at the resolution of double: cannot do better
      total.converged = false;
      break;
    }
    panels[worst] = evaluate(a, mid);
    panels.push_back(evaluate(mid, b));
  }
  total.value.assign(m, 0.0);
  total.weighted_l1.assign(Weighted ? m : 0, 0.0);
  for (const auto& p : panels) {
    for (std::size_t c = 0; c < m; ++c) total.value[c] += p.value[c];
    for (std::size_t c = 0; c < p.weighted_l1.size(); ++c) total.weighted_l1[c] += p.weighted_l1[c];
  }
  total.error = err;
  total.l1 = l1;
  total.panels = int(panels.size());
  return total;
}

}  // namespace fsq
