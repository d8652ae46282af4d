#include "problem.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace fsq::bench {

std::string quantity_name(Quantity q) {
  switch (q) {
    case Quantity::Gamma:
      return "Gamma";
    case Quantity::gradGamma:
      return "gradGamma";
    case Quantity::gradp_B:
      return "gradp_B";
    case Quantity::gradp_C:
      return "gradp_C";
    case Quantity::divu_full:
      return "divu_full";
    case Quantity::divu_C:
      return "divu_C";
  }
  throw std::logic_error("unknown quantity");
}

int components(Quantity q) {
  return q == Quantity::gradGamma || q == Quantity::gradp_B || q == Quantity::gradp_C ? 2 : 1;
}

bool needs_gamma_star(Quantity q) { return q == Quantity::gradp_C || q == Quantity::divu_C; }

bool Geometry::inside(double xs, double ys) const {
  const auto x = point();
  const double dx = xs - x[0], dy = ys - x[1];
  return fluid(xs, ys) && dx * dx + dy * dy < support() * support();
}

// ---------------------------------------------------------------------------------------------
// The flat surface
// ---------------------------------------------------------------------------------------------
Box FlatGeometry::box() const {
  return {x_[0] - delta_, x_[0] + delta_, x_[1] - delta_, std::min(0.0, x_[1] + delta_)};
}

std::vector<double> FlatGeometry::strip_breaks(const std::vector<double>& kinks) const {
  const Box b = box();
  std::vector<double> y{b.y0};
  for (double c : kinks)
    if (c > b.y0 && c < b.y1) y.push_back(c);
  y.push_back(b.y1);
  std::sort(y.begin(), y.end());
  y.erase(std::unique(y.begin(), y.end()), y.end());
  return y;
}

std::array<double, 2> FlatGeometry::strip(double y) const {
  const double eta = y - x_[1];
  const double half = std::sqrt(std::max((delta_ - eta) * (delta_ + eta), 0.0));
  return {x_[0] - half, x_[0] + half};
}

namespace {

/// A radial limit of a polar sector: rho(theta) = c / sin(theta) (a level line), or a constant.
struct RadialLimit {
  bool level;
  double c;  ///< the constant, or the level's height above the point
  double operator()(double theta) const { return level ? c / std::sin(theta) : c; }
};

}  // namespace

std::vector<Patch> FlatGeometry::patches(const std::vector<double>& kinks) const {
  const double d = -x_[1];
  constexpr double pi = std::numbers::pi;
  // lines crossing the disc, as heights e above the point (r sin(theta) = e): the surface, kinks
  std::vector<double> lines;
  if (d < delta_) lines.push_back(d);
  for (double c : kinks) {
    const double e = c - x_[1];
    if (std::abs(e) < delta_ && c < 0.0) lines.push_back(e);
  }
  // angles where a line meets the support circle, in [-pi/2, 3 pi/2]
  std::vector<double> th{-pi / 2, 3 * pi / 2};
  for (double e : lines) {
    const double a = std::asin(e / delta_);
    th.push_back(a);
    th.push_back(pi - a);
  }
  std::sort(th.begin(), th.end());
  th.erase(std::unique(th.begin(), th.end()), th.end());
  std::vector<Patch> out;
  for (std::size_t k = 0; k + 1 < th.size(); ++k) {
    const double t0 = th[k], t1 = th[k + 1];
    if (!(t1 > t0)) continue;
    const double mid = 0.5 * (t0 + t1), s = std::sin(mid);
    // the radial limits active on this sector, ordered at its middle angle
    std::vector<RadialLimit> limits{{false, 0.0}};
    RadialLimit outer{false, delta_};
    if (d < delta_ && s > 0 && d / s < delta_) outer = {true, d};  // the surface ends the ray
    for (double e : lines) {
      if (e == d && d < delta_) continue;
      const double r = e / s;
      if (r > 0 && r < outer(mid)) limits.push_back({true, e});
    }
    std::sort(limits.begin(), limits.end(),
              [mid](const RadialLimit& a, const RadialLimit& b) { return a(mid) < b(mid); });
    if (outer.level && outer.c == 0.0) continue;  // a point on the surface: no fluid above it
    limits.push_back(outer);
    for (std::size_t i = 0; i + 1 < limits.size(); ++i) {
      const RadialLimit lo = limits[i], hi = limits[i + 1];
      const std::array<double, 2> x = x_;
      out.push_back({[=](double u, double v, double* xs, double* jac) {
        const double theta = t0 + u * (t1 - t0);
        const double r0 = lo(theta), r1 = hi(theta);
        const double r = r0 + v * (r1 - r0);
        xs[0] = x[0] + r * std::cos(theta);
        xs[1] = x[1] + r * std::sin(theta);
        *jac = (t1 - t0) * (r1 - r0) * r;
      }});
    }
  }
  return out;
}

std::optional<SurfacePiece> FlatGeometry::surface() const {
  const double d = -x_[1];
  if (!(d < delta_)) return std::nullopt;
  const double a = std::sqrt((delta_ - d) * (delta_ + d));
  const double x0 = x_[0];
  return SurfacePiece{-a, a, [x0](double t, double* xs, double* n, double* speed) {
                        xs[0] = x0 + t;
                        xs[1] = 0.0;
                        n[0] = 0.0;
                        n[1] = 1.0;
                        *speed = 1.0;
                      }};
}

std::vector<Patch> Geometry::patches(const std::vector<double>& kinks) const {
  const auto t = strip_breaks(kinks);
  std::vector<Patch> out;
  const int axis = strip_axis();
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const double t0 = t[k], t1 = t[k + 1];
    out.push_back({[this, t0, t1, axis](double u, double v, double* xs, double* jac) {
      const double outer = t0 + u * (t1 - t0);
      const auto range = strip(outer);
      xs[axis] = outer;
      xs[1 - axis] = range[0] + v * (range[1] - range[0]);
      *jac = (t1 - t0) * (range[1] - range[0]);
    }});
  }
  return out;
}

namespace {

/// Sorted, unique, inside [lo, hi] (with lo and hi).
std::vector<double> breaks_within(std::vector<double> t, double lo, double hi) {
  std::vector<double> out{lo, hi};
  for (double v : t)
    if (v > lo && v < hi) out.push_back(v);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// The half chord sqrt(r^2 - e^2) of a circle of radius r at offset e (0 outside).
double half_chord(double r, double e) { return std::sqrt(std::max((r - e) * (r + e), 0.0)); }

}  // namespace

// ---------------------------------------------------------------------------------------------
// The drop
// ---------------------------------------------------------------------------------------------
bool DiscGeometry::fluid(double xs, double ys) const {
  const double dx = xs - c_[0], dy = ys - c_[1];
  return dx * dx + dy * dy <= R_ * R_;
}

Box DiscGeometry::box() const {
  return {std::max(x_[0] - delta_, c_[0] - R_), std::min(x_[0] + delta_, c_[0] + R_),
          std::max(x_[1] - delta_, c_[1] - R_), std::min(x_[1] + delta_, c_[1] + R_)};
}

std::vector<double> DiscGeometry::strip_breaks(const std::vector<double>&) const {
  const Box b = box();
  std::vector<double> t;
  // the two circles cross at distance a from x along x -> c, half chord hc across it
  const double ex = c_[0] - x_[0], ey = c_[1] - x_[1], D = std::hypot(ex, ey);
  if (D > std::abs(R_ - delta_) && D < R_ + delta_) {
    const double a = (delta_ * delta_ - R_ * R_ + D * D) / (2 * D), hc = half_chord(delta_, a);
    t.push_back(x_[1] + (a * ey + hc * ex) / D);
    t.push_back(x_[1] + (a * ey - hc * ex) / D);
  }
  return breaks_within(t, b.y0, b.y1);
}

std::array<double, 2> DiscGeometry::strip(double y) const {
  const double a = half_chord(delta_, y - x_[1]), r = half_chord(R_, y - c_[1]);
  const double lo = std::max(x_[0] - a, c_[0] - r), hi = std::min(x_[0] + a, c_[0] + r);
  return {lo, std::max(lo, hi)};
}

std::optional<SurfacePiece> DiscGeometry::surface() const {
  const double D = std::hypot(x_[0] - c_[0], x_[1] - c_[1]);
  if (!(D + delta_ > R_)) return std::nullopt;  // the support inside the drop
  const double theta_x = std::atan2(x_[1] - c_[1], x_[0] - c_[0]);
  // half angle of the arc inside the support (law of cosines); the whole circle inside it: pi
  const double cos_half = D > 0 ? (R_ * R_ + D * D - delta_ * delta_) / (2 * R_ * D) : -1.0;
  const double half = std::acos(std::clamp(cos_half, -1.0, 1.0));
  const auto c = c_;
  const double R = R_;
  return SurfacePiece{theta_x - half, theta_x + half,
                      [c, R](double t, double* xs, double* n, double* speed) {
                        n[0] = std::cos(t);
                        n[1] = std::sin(t);
                        xs[0] = c[0] + R * n[0];
                        xs[1] = c[1] + R * n[1];
                        *speed = R;
                      }};
}

// ---------------------------------------------------------------------------------------------
// The wave
// ---------------------------------------------------------------------------------------------
WaveGeometry::WaveGeometry(std::array<double, 2> x, double delta, double amplitude,
                           double wavenumber, double phase)
    : x_(x), delta_(delta), A_(amplitude), k_(wavenumber), phi_(phase) {
  // g(x*) = |(x*, wave(x*)) - x|^2 - delta^2 on [x - delta, x + delta]: sign changes on a fine
  // sampling, then bisection to the last bit
  auto g = [this](double xs) {
    const double dx = xs - x_[0], dy = wave(xs) - x_[1];
    return dx * dx + dy * dy - delta_ * delta_;
  };
  constexpr int kSamples = 4096;
  const double lo = x_[0] - delta_, step = 2 * delta_ / kSamples;
  double a = lo, ga = g(a);
  for (int i = 1; i <= kSamples; ++i) {
    const double b = i == kSamples ? x_[0] + delta_ : lo + i * step, gb = g(b);
    if ((ga < 0) != (gb < 0) && i < kSamples) {
      double l = a, r = b;
      const bool left_negative = ga < 0;
      for (int it = 0; it < 200 && r - l > 0; ++it) {
        const double m = 0.5 * (l + r);
        if (m <= l || m >= r) break;
        ((g(m) < 0) == left_negative ? l : r) = m;
      }
      crossings_.push_back(0.5 * (l + r));
    }
    a = b;
    ga = gb;
  }
}

double WaveGeometry::wave(double xs) const { return A_ * std::sin(k_ * xs + phi_); }

Box WaveGeometry::box() const {
  return {x_[0] - delta_, x_[0] + delta_, x_[1] - delta_, std::min(x_[1] + delta_, std::abs(A_))};
}

std::vector<double> WaveGeometry::strip_breaks(const std::vector<double>&) const {
  return breaks_within(crossings_, x_[0] - delta_, x_[0] + delta_);
}

std::array<double, 2> WaveGeometry::strip(double xs) const {
  const double Y = half_chord(delta_, xs - x_[0]);
  const double lo = x_[1] - Y, hi = std::min(x_[1] + Y, wave(xs));
  return {lo, std::max(lo, hi)};
}

std::optional<SurfacePiece> WaveGeometry::surface() const {
  if (crossings_.size() < 2) return std::nullopt;  // the wave misses the support (or is tangent)
  const double A = A_, k = k_, phi = phi_;
  return SurfacePiece{crossings_.front(), crossings_.back(),
                      [A, k, phi](double t, double* xs, double* n, double* speed) {
                        const double slope = A * k * std::cos(k * t + phi);
                        *speed = std::sqrt(1 + slope * slope);
                        xs[0] = t;
                        xs[1] = A * std::sin(k * t + phi);
                        n[0] = -slope / *speed;  // outward: up, fluid below
                        n[1] = 1 / *speed;
                      }};
}

// ---------------------------------------------------------------------------------------------
// Problems
// ---------------------------------------------------------------------------------------------
Problem::Problem(Quantity q, const AnyKernel& kernel, const Fields& fields,
                 std::shared_ptr<const Geometry> geometry, GammaStar gamma_star)
    : q_(q),
      kernel_(kernel),
      fields_(fields),
      geo_(std::move(geometry)),
      gamma_star_(std::move(gamma_star)) {
  if (needs_gamma_star(q_) && !gamma_star_)
    throw std::invalid_argument("a C form needs a Gamma(x*) provider");
  std::visit(
      [this](const auto& k) {
        h_ = k.h();
        delta_ = k.support();
      },
      kernel_);
  const auto x = geo_->point();
  if (q_ == Quantity::gradp_C) gamma_x_ = gamma_star_(x[0], x[1]);
  p0_ = fields_.p(x[0], x[1]);
  u0_ = fields_.u(x[0], x[1]);
  v0_ = fields_.v(x[0], x[1]);
}

void Problem::volume(double xs, double ys, double* out) const {
  const bool need = needs_gamma_star(q_) && geo_->inside(xs, ys);
  volume_with(xs, ys, need ? gamma_star_(xs, ys) : 1.0, gamma_x_, out);
}

void Problem::volume_with(double xs, double ys, double gamma_star, double gamma_x,
                          double* out) const {
  out[0] = 0.0;
  if (components() == 2) out[1] = 0.0;
  if (!geo_->inside(xs, ys)) return;
  const auto x = geo_->point();
  const double dx = x[0] - xs, dy = x[1] - ys;  // x - x*
  const double r = std::sqrt(dx * dx + dy * dy);
  auto kernel_value = [&] { return std::visit([r](const auto& k) { return k.W(r); }, kernel_); };
  auto grad = [&](double* g) {
    const double c = std::visit([r](const auto& k) { return k.dW_over_r(r); }, kernel_);
    g[0] = c * dx;
    g[1] = c * dy;
  };
  double g[2];
  switch (q_) {
    case Quantity::Gamma:
      out[0] = kernel_value();
      return;
    case Quantity::gradGamma:
      grad(out);
      return;
    case Quantity::gradp_B: {
      grad(g);
      const double f = fields_.p(xs, ys) + p0_;
      out[0] = f * g[0];
      out[1] = f * g[1];
      return;
    }
    case Quantity::gradp_C: {
      grad(g);
      const double f = fields_.p(xs, ys) / gamma_x + p0_ / gamma_star;
      out[0] = f * g[0];
      out[1] = f * g[1];
      return;
    }
    case Quantity::divu_full:
    case Quantity::divu_C: {
      grad(g);
      const double div = (fields_.u(xs, ys) - u0_) * g[0] + (fields_.v(xs, ys) - v0_) * g[1];
      out[0] = q_ == Quantity::divu_C ? div / gamma_star : div;
      return;
    }
  }
}

void Problem::surface(const double* xs, const double* normal, double* out) const {
  const auto x = geo_->point();
  const double dx = x[0] - xs[0], dy = x[1] - xs[1];
  const double r = std::sqrt(dx * dx + dy * dy);
  const double w = std::visit([r](const auto& k) { return k.W(r); }, kernel_);
  out[0] =
      ((fields_.u(xs[0], xs[1]) - u0_) * normal[0] + (fields_.v(xs[0], xs[1]) - v0_) * normal[1]) *
      w;
}

std::vector<double> Problem::kinks() const {
  return needs_gamma_star(q_) ? geo_->gamma_star_kinks() : std::vector<double>{};
}

double Problem::scale() const {
  const auto x = geo_->point();
  switch (q_) {
    case Quantity::Gamma:
      return 1.0;
    case Quantity::gradGamma:
      return 1.0 / h_;
    case Quantity::gradp_B:
    case Quantity::gradp_C:
      return fields_.p.shifted(x[0], x[1]).abs_bound(delta_) / h_;
    case Quantity::divu_full:
    case Quantity::divu_C:
      return std::max(fields_.u.shifted(x[0], x[1]).abs_bound(delta_),
                      fields_.v.shifted(x[0], x[1]).abs_bound(delta_)) /
             h_;
  }
  return 1.0;
}

}  // namespace fsq::bench
