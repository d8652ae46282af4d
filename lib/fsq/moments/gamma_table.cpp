#include "fsq/moments/gamma_table.hpp"

#include <gsl/gsl_chebyshev.h>
#include <gsl/gsl_math.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "fsq/moments/flat_moments.hpp"
#include "fsq/numerics/chebyshev_series.hpp"

namespace fsq {
namespace {
constexpr std::size_t kMaxSeriesTerms = 128;  // a relative panel's order + 1 at most
}  // namespace

/// The relative form on a panel: 1 - Gamma = scale (t / t_max)^power exp(sum_m coeffs[m]
/// T_m(2 t / t_max - 1)), scale = e^{S_0} with S_0 the samples' mean logarithm (so that the series
/// rounds by its range only), and its bounds.
struct LogSeries {
  std::vector<double> coeffs;
  double scale = 1.0;
  int power = 0;
  double sigma = 0.0;     // |S - log(1 - Gamma)| at the checks, doubled, plus the samples' own
  double rounding = 0.0;  // the sum's rounding (and that of t), eps (2 sum |c_m| + 4 sum m^2 |c_m|)
  // |dS/dt| <= (2 / t_max) sum m^2 |c_m| and |d^2 S/dt^2| <= (2 / t_max)^2 sum m^2 (m^2 - 1) / 3
  // |c_m| (Markov: |T_m'| <= m^2, |T_m''| <= m^2 (m^2 - 1) / 3)
  double slope = 0.0, curvature = 0.0;
};

struct GammaTable::Panel {
  double d_right, t_max;  // D = d_right - t^2, t in [0, t_max]; or, cosine-mapped:
  double d_left;          // D = d_left + (d_right - d_left)(1 - cos t)/2, t in [0, pi]
  bool cosine;
  gsl_cheb_series* series;  // the absolute form: 1 - Gamma (null in the relative form)
  std::size_t used_order;   // coefficients beyond it are below 1e-18 of the largest: not evaluated
  LogSeries log;            // the relative form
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
  GammaTable::Stored stored;
  std::vector<std::pair<double, double>> samples;  // the stored value and its error estimate
  int evaluations = 0;
};

double sample_complement(double t, void* params) {
  auto* s = static_cast<Sampler*>(params);
  const double depth = s->cosine ? s->d_left + (s->d_right - s->d_left) * 0.5 * (1 - std::cos(t))
                                 : std::max(s->d_right - t * t, 0.0);
  const auto [gamma, error] = (*s->gamma)(depth);
  const double value = s->stored == GammaTable::Stored::gamma ? gamma : 1.0 - gamma;
  s->samples.emplace_back(value, error);
  ++s->evaluations;
  return value;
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

/// The relative form's samples: S = log(1 - Gamma) - power log(t / t_max) at D = d_right - t^2,
/// and the largest relative error estimate of the samples (as an error of the logarithm).
struct LogSampler {
  const AnyKernel* kernel;
  double d_right, t_max;
  int power;
  double worst = 0.0;
  int evaluations = 0;
};

long double sample_log_complement(double t, LogSampler* s) {
  const double depth = std::max(s->d_right - t * t, 0.0);
  const auto [complement, error] = flat_gamma_complement(*s->kernel, depth);
  if (!(complement > 1e-290))
    throw std::domain_error("GammaTable: 1 - Gamma underflows (b too large)");
  const double rel = error / complement;
  s->worst = std::max(s->worst, rel < 0.5 ? -std::log1p(-rel) : HUGE_VAL);
  ++s->evaluations;
  // The power of the depth sampled: d_right - t^2 rounds by ~eps d_right, a relative eps d_right /
  // t^2 of the power's base that the smooth S would otherwise have to absorb near t = 0 (the
  // difference d_right - depth is exact there).
  // (In long double: the samples' own error, ~1e-16 of 1 - Gamma, is then all the noise S has.)
  const long double t_sampled = std::sqrt(static_cast<long double>(s->d_right - depth));
  return std::log(static_cast<long double>(complement)) - s->power * std::log(t_sampled / s->t_max);
}

/// sum_m c_m T_m(x), T_m by doubling, summed from the last term in four accumulators: the
/// partial sums stay at the size of the small terms until the large ones come, so the sum rounds
/// by about an ulp of each term, 2 eps sum |c_m| in all (in the other order every step would
/// round at the size of c_0).
double chebyshev_sum(const std::vector<double>& c, double x) {
  double T[kMaxSeriesTerms];
  const std::size_t n = c.size();
  chebyshev_by_doubling(x, n, T);
  double acc[4] = {0.0, 0.0, 0.0, 0.0};
  std::size_t m = n;
  for (; m >= 4 && m % 4 != 0; --m) acc[0] += c[m - 1] * T[m - 1];
  for (; m >= 4; m -= 4)
    for (std::size_t k = 0; k < 4; ++k) acc[k] += c[m - 4 + k] * T[m - 4 + k];
  for (; m > 0; --m) acc[0] += c[m - 1] * T[m - 1];
  return (acc[0] + acc[1]) + (acc[2] + acc[3]);
}

/// 1 - Gamma vanishes like (delta - D)^{k + 3/2} at D = delta, k the order to which W vanishes
/// at the support edge: t^{2k + 3} in t = sqrt(delta - D).
int edge_power(const AnyKernel& kernel) {
  if (std::holds_alternative<GaussianKernel>(kernel)) return 5;  // W ~ delta - r
  return 2 * std::get<PiecewisePolynomialKernel>(kernel).edge_order() + 3;
}

/// The Gaussian's panels: S ~ -(D/h)^2 changes faster with depth, so at most 2h deep down to
/// D = 4h and h below (order 32 then meets the samples to ~1e-15 for b <= 10); the edge panel at
/// most 3h/b deep: W grows from 0 there like expm1(2 b (delta - r) / h), on the scale h / (2 b).
void add_gaussian_panels(const GaussianKernel& g, std::vector<double>& ends) {
  const double h = g.h(), delta = g.support(), edge = std::min(std::min(h, 3 * h / g.b()), delta);
  const double shallow = std::min(delta - edge, 4 * h);
  auto split = [&](double a, double b, double width) {
    const int n = int(std::ceil((b - a) / width - 1e-9));
    for (int i = 1; i <= n; ++i) ends.push_back(a + (b - a) * i / n);
  };
  split(0.0, shallow, 2 * h);
  if (delta - edge > shallow) split(shallow, delta - edge, h);
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
}

}  // namespace

GammaTable::GammaTable(const AnyKernel& kernel, int order) {
  depth_end_ = std::visit([](const auto& k) { return k.support(); }, kernel);
  build_relative(kernel, order);
}

GammaTable::GammaTable(const AnyKernel& kernel, DepthGamma gamma_at_depth, int order) {
  depth_end_ = std::visit([](const auto& k) { return k.support(); }, kernel);
  build(kernel, gamma_at_depth, {}, false, order);
}

GammaTable::GammaTable(const AnyKernel& kernel, DepthGamma gamma_at_depth,
                       const std::vector<double>& extra_breaks, double depth_end, int order,
                       Stored stored) {
  depth_end_ = depth_end;
  stored_ = stored;
  build(kernel, gamma_at_depth, extra_breaks, true, order);
}

/// The kernel's and the caller's depths where Gamma is not smooth (into inner_breaks_), and the
/// panel ends: those, 0, depth_end and, for the polynomial kernels, panels graded towards D = 0.
std::vector<double> GammaTable::panel_ends(const AnyKernel& kernel) const {
  std::vector<double> ends{0.0};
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
  return ends;
}

void GammaTable::build(const AnyKernel& kernel, const DepthGamma& gamma_at_depth,
                       const std::vector<double>& extra_breaks, bool cosine_map, int order) {
  set_breaks(kernel, extra_breaks);
  const std::vector<double> ends = panel_ends(kernel);
  std::vector<std::pair<double, double>> all_samples;
  for (std::size_t p = 0; p + 1 < ends.size(); ++p) {
    Panel panel{ends[p + 1],
                cosine_map ? M_PI : std::sqrt(ends[p + 1] - ends[p]),
                ends[p],
                cosine_map,
                gsl_cheb_alloc(std::size_t(order)),
                std::size_t(order),
                {}};
    if (panel.series == nullptr) throw std::bad_alloc();
    Sampler sampler{&gamma_at_depth, panel.d_right, panel.d_left, cosine_map, stored_, {}, 0};
    interpolate(panel.series, sampler, panel.t_max);
    const double* coeffs = gsl_cheb_coeffs(panel.series);
    double largest = 0.0;
    for (int q = 0; q <= order; ++q) largest = std::max(largest, std::abs(coeffs[q]));
    while (panel.used_order > 1 && std::abs(coeffs[panel.used_order]) < 1e-18 * largest)
      --panel.used_order;
    // A posteriori check (of the truncated series, as evaluated) at the midpoints between Chebyshev
    // nodes' images (2 order points).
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
  if (stored_ == Stored::gamma) {
    // the samples' errors are relative to Gamma, not to 1 - Gamma: their largest, absolute
    double worst = 0.0;
    for (const auto& [value, e] : all_samples) worst = std::max(worst, e);
    error_ += worst;
    return;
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
    if (candidate + rho / 4 < excess + relative_error_ / 4)
      excess = candidate, relative_error_ = rho;
  }
  error_ += excess;
}

void GammaTable::set_breaks(const AnyKernel& kernel, const std::vector<double>& extra_breaks) {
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
}

void GammaTable::build_relative(const AnyKernel& kernel, int order) {
  if (order < 2 || order + 1 > int(kMaxSeriesTerms))
    throw std::invalid_argument("GammaTable: order outside [2, 127]");
  relative_ = true;
  set_breaks(kernel, {});
  std::vector<double> ends = panel_ends(kernel);
  if (const auto* g = std::get_if<GaussianKernel>(&kernel)) add_gaussian_panels(*g, ends);
  for (std::size_t p = 0; p + 1 < ends.size(); ++p) {
    Panel panel{ends[p + 1], std::sqrt(ends[p + 1] - ends[p]), ends[p], false, nullptr, 0, {}};
    panel.log.power = ends[p + 1] == delta_ ? edge_power(kernel) : 0;
    fit_log_panel(kernel, panel, order);
    panels_.push_back(std::move(panel));
  }
}

namespace {

/// The coefficients of S - S_0 from order + 1 Chebyshev nodes, in long double (the cosine sums
/// of GSL's gsl_cheb_init round by ~n ulps of |S|, which is up to b^2); returns S_0, the
/// samples' mean.
long double log_coefficients(LogSampler& sampler, int order, std::vector<double>& coeffs) {
  const int n = order + 1;
  std::vector<long double> S(static_cast<std::size_t>(n));
  long double mean = 0.0L;
  for (int k = 0; k < n; ++k) {
    const long double x = std::cos(std::numbers::pi_v<long double> * (k + 0.5L) / n);
    S[std::size_t(k)] = sample_log_complement(double(0.5L * sampler.t_max * (x + 1)), &sampler);
    mean += S[std::size_t(k)] / n;
  }
  // cos(pi m (k + 1/2) / n) = cos(pi j / (2n)) with j = m (2k + 1) mod 4n: the 4n angles once
  std::vector<long double> cosines(std::size_t(4 * n));
  for (int j = 0; j < 4 * n; ++j)
    cosines[std::size_t(j)] = std::cos(std::numbers::pi_v<long double> * j / (2 * n));
  coeffs.assign(std::size_t(n), 0.0);
  for (int m = 0; m < n; ++m) {
    long double sum = 0.0L;
    for (int k = 0; k < n; ++k)
      sum += (S[std::size_t(k)] - mean) * cosines[std::size_t(m * (2 * k + 1) % (4 * n))];
    coeffs[std::size_t(m)] = double((m == 0 ? 1.0L : 2.0L) * sum / n);
  }
  return mean;
}

/// The largest |series - sample| at 2 x order points between the nodes.
double largest_deviation(LogSampler& sampler, const LogSeries& fit, int order, long double offset) {
  double deviation = 0.0;
  for (int q = 0; q < 2 * order; ++q) {
    const double t = sampler.t_max * (q + 0.5) / (2 * order);
    const long double S = sample_log_complement(t, &sampler) - offset;
    const double series = chebyshev_sum(fit.coeffs, 2 * t / sampler.t_max - 1);
    deviation = std::max(deviation, double(std::abs(series - S)));
  }
  return deviation;
}

}  // namespace

/// S on one panel (log_coefficients), less its mean S_0 (kept as scale = e^{S_0}); trailing
/// coefficients at the rounding level dropped (absolute: S's error is 1 - Gamma's relative
/// error); then checked against the samples between the nodes. sigma: twice the largest
/// deviation, the samples' largest relative estimate and the dropped coefficients.
void GammaTable::fit_log_panel(const AnyKernel& kernel, Panel& panel, int order) {
  LogSeries& fit = panel.log;
  LogSampler sampler{&kernel, panel.d_right, panel.t_max, fit.power};
  fit.scale = std::exp(double(log_coefficients(sampler, order, fit.coeffs)));
  const long double offset = std::log(static_cast<long double>(fit.scale));  // the S_0 it holds
  // the trailing coefficients at the samples' rounding level (their sum below eps / 4) carry
  // nothing but that rounding: dropped, and their sum added to the bound
  double dropped = 0.0;
  while (fit.coeffs.size() > 2 && dropped + std::abs(fit.coeffs.back()) < 0.25 * GSL_DBL_EPSILON) {
    dropped += std::abs(fit.coeffs.back());
    fit.coeffs.pop_back();
  }
  double sum = 0.0, sum_m2 = 0.0, sum_m4 = 0.0;
  for (std::size_t m = 0; m < fit.coeffs.size(); ++m) {
    const double m2 = double(m * m), c = std::abs(fit.coeffs[m]);
    sum += c;
    sum_m2 += m2 * c;
    sum_m4 += m2 * (m2 - 1) / 3 * c;
  }
  fit.sigma = 2 * largest_deviation(sampler, fit, order, offset) + sampler.worst + dropped;
  fit.rounding = GSL_DBL_EPSILON * (2 * sum + 4 * sum_m2 + 1);  // and the scale's ulp
  fit.slope = 2 / panel.t_max * sum_m2;
  fit.curvature = 4 / (panel.t_max * panel.t_max) * sum_m4;
  samples_ += sampler.evaluations;
}

GammaTable::~GammaTable() {
  for (auto& p : panels_)
    if (p.series != nullptr) gsl_cheb_free(p.series);
}
GammaTable::GammaTable(GammaTable&& o) noexcept
    : panels_(std::move(o.panels_)),
      inner_breaks_(std::move(o.inner_breaks_)),
      delta_(o.delta_),
      depth_end_(o.depth_end_),
      error_(o.error_),
      relative_error_(o.relative_error_),
      samples_(o.samples_),
      relative_(o.relative_),
      stored_(o.stored_) {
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
  std::swap(relative_, o.relative_);
  std::swap(stored_, o.stored_);
  return *this;
}

double GammaTable::complement(double depth, double* relative, double* log_slope) const {
  if (relative != nullptr) *relative = relative_ ? 0.0 : HUGE_VAL;
  if (log_slope != nullptr) *log_slope = 0.0;
  if (depth >= delta_) return 0.0;
  if (!relative_) return complement(depth);
  depth = std::clamp(depth, 0.0, depth_end_);
  for (const auto& panel : panels_) {
    if (depth > panel.d_right) continue;
    const LogSeries& p = panel.log;
    // t from the panel's deep end (t^2 = d_right - D to half an ulp), then the series
    const double t = std::min(std::sqrt(std::max(panel.d_right - depth, 0.0)), panel.t_max);
    const double S = chebyshev_sum(p.coeffs, 2 * t / panel.t_max - 1);
    // exp and the product: an ulp each; t's 1.25 ulps, power times
    if (relative != nullptr)
      *relative = std::expm1(p.sigma + p.rounding + (2 * p.power + 4) * GSL_DBL_EPSILON);
    // d ln(1 - Gamma) / dD = -(dS/dt + power / t) / (2 t); S is even in t (a smooth function of
    // D = d_right - t^2), so |dS/dt| / (2 t) <= max |d^2 S/dt^2| / 2 as t -> 0
    if (log_slope != nullptr)
      *log_slope = t > 0 ? std::min(p.slope / (2 * t), p.curvature / 2) + p.power / (2 * t * t)
                         : (p.power > 0 ? HUGE_VAL : p.curvature / 2);
    return p.scale * std::exp(S) * ipow(t / panel.t_max, p.power);
  }
  return 0.0;
}

double GammaTable::complement(double depth) const {
  if (depth >= delta_) return 0.0;
  if (relative_) return complement(depth, nullptr, nullptr);
  const double value = stored_value(depth);
  return stored_ == Stored::gamma ? 1.0 - value : value;
}

double GammaTable::gamma(double depth) const {
  if (stored_ == Stored::gamma && depth < delta_) return stored_value(depth);
  return 1.0 - complement(depth);
}

double GammaTable::phi(double depth) const {
  if (stored_ == Stored::gamma && depth < delta_) {
    const double gamma = stored_value(depth);
    return (1.0 - gamma) / gamma;
  }
  const double complement = this->complement(depth);
  return complement / (1.0 - complement);
}

/// The series (not the relative form) at depth D: 1 - Gamma or Gamma, as stored.
double GammaTable::stored_value(double depth) const {
  depth = std::clamp(depth, 0.0, depth_end_);
  for (const auto& p : panels_) {
    if (depth <= p.d_right) {
      if (p.cosine) {
        // u = 2 asin sqrt((D - a)/(b - a)), from the nearer end (accurate there)
        const double width = p.d_right - p.d_left, below = std::max(depth - p.d_left, 0.0);
        const double u = below <= 0.5 * width
                             ? 2 * std::asin(std::sqrt(below / width))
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
