#include "fsq/paper/detail/domain_integral.hpp"

#include <omp.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <string>

#include "fsq/numerics/gauss_kronrod.hpp"

namespace fsq {

namespace {

constexpr double kPi = std::numbers::pi;

/// One node of a 1-D rule on [0, 1]: the point, the fine (Kronrod) and coarse (Gauss) weights.
struct Node1 {
  double t, fine, coarse;
};

/// The Kronrod rule of N points with its embedded Gauss rule, composed with the cos map
/// t = (1 - cos(pi u)) / 2 = sin^2(pi u / 2), u in [0, 1]: nodes cluster like u^2 at both ends.
template <int N>
std::vector<Node1> cos_mapped_rule() {
  const auto& rule = detail::KronrodRule<N>::get();
  std::vector<Node1> out;
  auto add = [&out](double s, double wk, double wg) {
    const double u = (1.0 + s) / 2.0;  // s in [-1, 1]
    const double sine = std::sin(kPi * u / 2.0);
    const double jacobian = (kPi / 4.0) * std::sin(kPi * u);  // dt/ds
    out.push_back({sine * sine, wk * jacobian, wg * jacobian});
  };
  for (int i = detail::KronrodRule<N>::kHalf - 1; i >= 1; --i)
    add(-rule.x[i], rule.wk[i], rule.wg[i]);
  add(0.0, rule.wk[0], rule.wg[0]);
  for (int i = 1; i < detail::KronrodRule<N>::kHalf; ++i) add(rule.x[i], rule.wk[i], rule.wg[i]);
  return out;
}

const std::vector<Node1>& rule_1d(int kronrod) {
  static const std::vector<Node1> k21 = cos_mapped_rule<21>(), k41 = cos_mapped_rule<41>(),
                                  k61 = cos_mapped_rule<61>();
  if (kronrod == 21) return k21;
  if (kronrod == 41) return k41;
  if (kronrod == 61) return k61;
  throw std::invalid_argument("domain rule: kronrod must be 21, 41 or 61, got " +
                              std::to_string(kronrod));
}

/// The tensor rule on the unit square mapped by map(t1, t2) -> {x, y, jacobian}.
template <class Map>
DomainRule mapped_square(int kronrod, Map&& map) {
  const auto& r = rule_1d(kronrod);
  DomainRule out;
  for (const Node1& a : r)
    for (const Node1& b : r) {
      const std::array<double, 3> m = map(a.t, b.t);
      out.nodes.push_back({m[0], m[1]});
      out.fine.push_back(m[2] * a.fine * b.fine);
      out.coarse.push_back(m[2] * a.coarse * b.coarse);
    }
  return out;
}

/// The cell [x0, x1] x [y0, y1] (nothing if it has no area).
DomainRule cell(double x0, double x1, double y0, double y1, int kronrod) {
  if (!(x1 > x0) || !(y1 > y0)) return {};
  return mapped_square(kronrod, [&](double t1, double t2) -> std::array<double, 3> {
    return {x0 + (x1 - x0) * t1, y0 + (y1 - y0) * t2, (x1 - x0) * (y1 - y0)};
  });
}

/// The corner square of side delta at vertex v, the fluid in directions (sx, 0) and (0, sy):
/// the quarter disc |x - v| < delta and the rest, both in polar coordinates about v.
DomainRule corner(std::array<double, 2> v, double sx, double sy, double delta, int kronrod) {
  auto at = [&](double r, double phi) -> std::array<double, 2> {
    return {v[0] + sx * r * std::cos(phi), v[1] + sy * r * std::sin(phi)};
  };
  DomainRule out = mapped_square(kronrod, [&](double t1, double t2) -> std::array<double, 3> {
    const double r = delta * t1, phi = (kPi / 2.0) * t2;
    const auto x = at(r, phi);
    return {x[0], x[1], delta * (kPi / 2.0) * r};
  });
  // the rest: r from delta to the side x = delta (phi < pi/4) or y = delta (phi > pi/4);
  // delta/cos(phi) - delta = delta 2 sin^2(phi/2) / cos(phi), without cancellation
  for (int half = 0; half < 2; ++half) {
    out.append(mapped_square(kronrod, [&](double t1, double t2) -> std::array<double, 3> {
      const double psi = (kPi / 4.0) * t2;  // angle from the side the piece ends on
      const double s = std::sin(psi / 2.0);
      const double width = delta * 2.0 * s * s / std::cos(psi);
      const double r = delta + width * t1;
      const double phi = half == 0 ? psi : kPi / 2.0 - psi;
      const auto x = at(r, phi);
      return {x[0], x[1], (kPi / 4.0) * width * r};
    }));
  }
  return out;
}

/// Neumaier's compensated sum.
class CompensatedSum {
 public:
  void add(double x) {
    const double t = sum_ + x;
    compensation_ += std::abs(sum_) >= std::abs(x) ? (sum_ - t) + x : (x - t) + sum_;
    sum_ = t;
  }
  double value() const { return sum_ + compensation_; }

 private:
  double sum_ = 0.0, compensation_ = 0.0;
};

}  // namespace

void DomainRule::append(const DomainRule& other) {
  nodes.insert(nodes.end(), other.nodes.begin(), other.nodes.end());
  fine.insert(fine.end(), other.fine.begin(), other.fine.end());
  coarse.insert(coarse.end(), other.coarse.begin(), other.coarse.end());
}

DomainRule disc_rule(std::array<double, 2> centre, double radius, double delta, int kronrod,
                     int angles) {
  if (!(delta > 0) || !(radius > delta))
    throw std::invalid_argument("disc rule: needs 0 < delta < radius (got delta " +
                                std::to_string(delta) + ", radius " + std::to_string(radius) + ")");
  if (angles < 4 || angles % 2 != 0)
    throw std::invalid_argument("disc rule: angles must be even and at least 4");
  std::vector<double> breaks{0.0};
  if (radius > 2.0 * delta) breaks.push_back(radius - 2.0 * delta);
  breaks.push_back(radius - delta);
  breaks.push_back(radius);
  const auto& r1 = rule_1d(kronrod);
  DomainRule out;
  const double dtheta = 2.0 * kPi / angles;
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double a = breaks[k], b = breaks[k + 1];
    for (const Node1& n : r1) {
      const double r = a + (b - a) * n.t;
      for (int j = 0; j < angles; ++j) {
        const double theta = dtheta * j;
        out.nodes.push_back({centre[0] + r * std::cos(theta), centre[1] + r * std::sin(theta)});
        out.fine.push_back((b - a) * n.fine * r * dtheta);
        out.coarse.push_back(j % 2 == 0 ? (b - a) * n.coarse * r * 2.0 * dtheta : 0.0);
      }
    }
  }
  return out;
}

DomainRule rectangle_rule(double length, double height, double delta, int kronrod) {
  if (!(delta > 0) || !(length >= 2.0 * delta) || !(height >= 2.0 * delta))
    throw std::invalid_argument("rectangle rule: needs sides of at least 2 delta");
  const double L = length, H = height, d = delta;
  DomainRule out = cell(d, L - d, d, H - d, kronrod);  // the core: the support inside
  out.append(cell(d, L - d, 0.0, d, kronrod));         // the four side strips
  out.append(cell(d, L - d, H - d, H, kronrod));
  out.append(cell(0.0, d, d, H - d, kronrod));
  out.append(cell(L - d, L, d, H - d, kronrod));
  out.append(corner({0.0, 0.0}, 1.0, 1.0, d, kronrod));  // the four corner squares
  out.append(corner({L, 0.0}, -1.0, 1.0, d, kronrod));
  out.append(corner({L, H}, -1.0, -1.0, d, kronrod));
  out.append(corner({0.0, H}, 1.0, -1.0, d, kronrod));
  return out;
}

DomainIntegral integrate_domain(const DomainRule& rule, std::size_t m, const DomainIntegrand& f,
                                int threads, const DomainProgress& progress) {
  const std::size_t n = rule.size();
  std::vector<double> values(n * m, 0.0), errors(n * m, 0.0);
  const int n_threads = threads > 0 ? threads : omp_get_max_threads();
  std::exception_ptr failure;
  std::mutex failure_mutex;
  std::atomic<std::size_t> done{0};
  auto last_report = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(dynamic, 8) num_threads(n_threads)
  for (long i = 0; i < static_cast<long>(n); ++i) {
    const auto k = static_cast<std::size_t>(i);
    try {
      f(rule.nodes[k], std::span<double>(values).subspan(k * m, m),
        std::span<double>(errors).subspan(k * m, m));
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
    }
    const std::size_t finished = ++done;
    if (progress && omp_get_thread_num() == 0) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_report >= std::chrono::seconds(1)) {
        last_report = now;
        progress(finished, n);
      }
    }
  }
  if (progress) progress(n, n);
  if (failure) std::rethrow_exception(failure);
  // summed in node order (the same for any number of threads), compensated: 10^5 terms summed
  // plainly lose ~ sqrt(n) eps, more than the rules' error
  DomainIntegral out;
  out.error.assign(m, 0.0);
  out.l1.assign(m, 0.0);
  out.evaluations = n;
  std::vector<CompensatedSum> fine(m), coarse(m);
  std::vector<double> propagated(m, 0.0);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t c = 0; c < m; ++c) {
      const double v = values[k * m + c];
      fine[c].add(rule.fine[k] * v);
      coarse[c].add(rule.coarse[k] * v);
      out.l1[c] += std::abs(rule.fine[k] * v);
      propagated[c] += std::abs(rule.fine[k]) * errors[k * m + c];
    }
  constexpr double eps = std::numeric_limits<double>::epsilon();
  for (std::size_t c = 0; c < m; ++c) {
    out.value.push_back(fine[c].value());
    out.error[c] =
        std::abs(out.value[c] - coarse[c].value()) + propagated[c] + 4.0 * eps * out.l1[c];
  }
  return out;
}

}  // namespace fsq
