#include "fsq/gamma_table.hpp"

#include <gsl/gsl_chebyshev.h>
#include <gsl/gsl_math.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "fsq/flat_moments.hpp"

namespace fsq {

struct GammaTable::Panel {
  double d_right, t_max;  // D = d_right - t^2, t in [0, t_max]; or, cosine-mapped:
  double d_left;          // D = d_left + (d_right - d_left)(1 - cos t)/2, t in [0, pi]
  bool cosine;
  gsl_cheb_series* series;
  std::size_t used_order;  // coefficients beyond it are below 1e-18 of the largest: not evaluated
};

namespace {

/// The series at t by Clenshaw's recurrence in long double: in double its rounding grows with
/// the order (48 terms: some 3e-15 of a complement of size 0.5, the table's largest error for a
/// drop smaller than the support), in 64 bits it stays below the samples' own rounding.
double evaluate(const gsl_cheb_series* cs, std::size_t order, double t) {
  const long double y = (2.0L * t - cs->a - cs->b) / (cs->b - cs->a), y2 = 2 * y;
  long double d = 0, dd = 0;
  for (std::size_t j = order; j >= 1; --j) {
    const long double temp = d;
    d = y2 * d - dd + cs->c[j];
    dd = temp;
  }
  return double(y * d - dd + 0.5L * cs->c[0]);
}

struct Sampler {
  const GammaTable::DepthGamma* gamma;
  double d_right, d_left;
  bool cosine;
  std::vector<std::pair<double, double>> samples;  // 1 - Gamma and its error estimate
  int evaluations = 0;
};

double sample_complement(double t, void* params) {
  auto* s = static_cast<Sampler*>(params);
  const double depth = s->cosine ? s->d_left + (s->d_right - s->d_left) * 0.5 * (1 - std::cos(t))
                                 : std::max(s->d_right - t * t, 0.0);
  const auto [gamma, error] = (*s->gamma)(depth);
  const double complement = 1.0 - gamma;
  s->samples.emplace_back(complement, error);
  ++s->evaluations;
  return complement;
}

/// The Chebyshev coefficients of the samples on [0, t_max] at GSL's nodes (as gsl_cheb_init:
/// c_j = 2/n sum_k f(x_k) cos(pi j (k + 1/2) / n)), summed in long double: in double each
/// coefficient carries ~2 eps of the samples' mean size, and the series sums the n of them.
void interpolate(gsl_cheb_series* cs, Sampler& sampler, double t_max) {
  const std::size_t n = cs->order + 1;
  cs->a = 0.0;
  cs->b = t_max;
  std::vector<long double> f(n);
  for (std::size_t k = 0; k < n; ++k) {
    const long double y = std::cos(M_PI * (double(k) + 0.5) / double(n));
    f[k] = sample_complement(double(0.5L * t_max * (1 + y)), &sampler);
  }
  for (std::size_t j = 0; j < n; ++j) {
    long double sum = 0;
    for (std::size_t k = 0; k < n; ++k)
      sum += f[k] * cosl(3.14159265358979323846264338327950288L * j * (k + 0.5L) / n);
    cs->c[j] = double(2 * sum / n);
  }
}

}  // namespace

GammaTable::GammaTable(const AnyKernel& kernel, int order)
    : GammaTable(
          kernel,
          [&kernel](double depth) {
            const auto m = flat_moments(kernel, depth, {0, -1, -1});
            return std::pair{m.W.value(0, 0), m.W.error(0, 0)};
          },
          order) {}

GammaTable::GammaTable(const AnyKernel& kernel, DepthGamma gamma_at_depth, int order) {
  depth_end_ = std::visit([](const auto& k) { return k.support(); }, kernel);
  build(kernel, gamma_at_depth, {}, false, order);
}

GammaTable::GammaTable(const AnyKernel& kernel, DepthGamma gamma_at_depth, const std::vector<double>& extra_breaks,
                       double depth_end, int order) {
  depth_end_ = depth_end;
  build(kernel, gamma_at_depth, extra_breaks, true, order);
}

void GammaTable::build(const AnyKernel& kernel, const DepthGamma& gamma_at_depth,
                       const std::vector<double>& extra_breaks, bool cosine_map, int order) {
  std::vector<double> ends{0.0};
  std::visit(
      [&](const auto& k) {
        delta_ = k.support();
        if (!(depth_end_ > 0 && depth_end_ <= delta_))
          throw std::invalid_argument("GammaTable: depth_end outside (0, delta]");
        for (double r : k.breakpoints()) inner_breaks_.push_back(r);
      },
      kernel);
  for (double r : extra_breaks) inner_breaks_.push_back(r);
  std::erase_if(inner_breaks_, [&](double r) { return !(r > 0 && r < depth_end_); });
  std::sort(inner_breaks_.begin(), inner_breaks_.end());
  inner_breaks_.erase(std::unique(inner_breaks_.begin(), inner_breaks_.end()), inner_breaks_.end());
  ends.insert(ends.end(), inner_breaks_.begin(), inner_breaks_.end());
  // Polynomial kernels: Gamma has a D^5 log D term at D = 0 (odd powers of r in W), which a
  // Chebyshev series resolves only algebraically; panels graded towards D = 0 shrink it.
  if (!std::holds_alternative<GaussianKernel>(kernel)) {
    const double first_right = inner_breaks_.empty() ? depth_end_ : inner_breaks_.front();
    for (double f : {1.0 / 64, 1.0 / 16, 1.0 / 4}) ends.push_back(f * first_right);
  }
  ends.push_back(depth_end_);
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  std::vector<std::pair<double, double>> all_samples;
  for (std::size_t p = 0; p + 1 < ends.size(); ++p) {
    Panel panel{ends[p + 1], cosine_map ? M_PI : std::sqrt(ends[p + 1] - ends[p]), ends[p], cosine_map,
                gsl_cheb_alloc(std::size_t(order)), std::size_t(order)};
    if (panel.series == nullptr) throw std::bad_alloc();
    Sampler sampler{&gamma_at_depth, panel.d_right, panel.d_left, cosine_map, {}, 0};
    interpolate(panel.series, sampler, panel.t_max);
    const double* coeffs = gsl_cheb_coeffs(panel.series);
    double largest = 0.0;
    for (int q = 0; q <= order; ++q) largest = std::max(largest, std::abs(coeffs[q]));
    while (panel.used_order > 1 && std::abs(coeffs[panel.used_order]) < 1e-18 * largest)
      --panel.used_order;
    // A posteriori check (of the truncated series, as evaluated) at the midpoints between Chebyshev nodes' images (2 order points).
    double max_diff = 0.0;
    const int checks = 2 * order;
    for (int q = 0; q < checks; ++q) {
      const double t = panel.t_max * (q + 0.5) / checks;
      max_diff = std::max(max_diff, std::abs(evaluate(panel.series, panel.used_order, t) -
                                             sample_complement(t, &sampler)));
    }
    samples_ += sampler.evaluations;
    error_ = std::max(error_, 2 * max_diff + 4 * GSL_DBL_EPSILON);
    all_samples.insert(all_samples.end(), sampler.samples.begin(), sampler.samples.end());
    panels_.push_back(panel);
  }
  // The samples' errors as e_abs + rho (1 - Gamma), any split being a valid bound: the one that
  // minimises e_abs |mu_00| + rho |J_00| when |J_00| = |mu_00| / 4 (typical near the surface).
  auto excess_over = [&](double rho) {
    double excess = 0.0;
    for (const auto& [c, e] : all_samples) excess = std::max(excess, e - rho * std::abs(c));
    return excess;
  };
  double excess = excess_over(0.0);
  for (const auto& [c, e] : all_samples) {
    if (!(c > 0)) continue;
    const double rho = e / c, candidate = excess_over(rho);
    if (candidate + rho / 4 < excess + relative_error_ / 4) excess = candidate, relative_error_ = rho;
  }
  error_ += excess;
}

GammaTable::~GammaTable() {
  for (auto& p : panels_) gsl_cheb_free(p.series);
}
GammaTable::GammaTable(GammaTable&& o) noexcept
    : panels_(std::move(o.panels_)),
      inner_breaks_(std::move(o.inner_breaks_)),
      delta_(o.delta_),
      depth_end_(o.depth_end_),
      error_(o.error_),
      relative_error_(o.relative_error_),
      samples_(o.samples_) {
  o.panels_.clear();
}
GammaTable& GammaTable::operator=(GammaTable&& o) noexcept {
  std::swap(panels_, o.panels_);
  std::swap(inner_breaks_, o.inner_breaks_);
  std::swap(delta_, o.delta_);
  std::swap(depth_end_, o.depth_end_);
  std::swap(error_, o.error_);
  std::swap(relative_error_, o.relative_error_);
  std::swap(samples_, o.samples_);
  return *this;
}

double GammaTable::complement(double depth) const {
  if (depth >= delta_) return 0.0;
  depth = std::clamp(depth, 0.0, depth_end_);
  for (const auto& p : panels_) {
    if (depth <= p.d_right) {
      if (p.cosine) {
        // u = 2 asin sqrt((D - a)/(b - a)), from the nearer end (accurate there)
        const double width = p.d_right - p.d_left, below = std::max(depth - p.d_left, 0.0);
        const double u = below <= 0.5 * width ? 2 * std::asin(std::sqrt(below / width))
                                              : M_PI - 2 * std::asin(std::sqrt((p.d_right - depth) / width));
        return evaluate(p.series, p.used_order, std::clamp(u, 0.0, M_PI));
      }
      const double t = std::sqrt(std::max(p.d_right - depth, 0.0));
      return evaluate(p.series, p.used_order, std::min(t, p.t_max));
    }
  }
  return 0.0;
}

}  // namespace fsq
