#include "fsq/geometry/detail/wave_loci.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "fsq/numerics/lipschitz_roots.hpp"

namespace fsq::detail {
namespace {

constexpr double kPi = std::numbers::pi;

// The sine and its derivatives at X, and the lower offset c_rho(X) = y - rho n (n = (-y', 1)/w).
struct WaveAt {
  double y, y1, y2, y3, w;
};

struct Wave {
  double A, k, phase, level;
  double p;  // |A| k: the steepness, |y'| <= p, |y''| <= p k, |y'''| <= p k^2
  WaveAt at(double X) const {
    const double s = std::sin(k * X + phase), c = std::cos(k * X + phase);
    const double y1 = A * k * c;
    return {level + A * s, y1, -A * k * k * s, -A * k * k * k * c, std::sqrt(1 + y1 * y1)};
  }
  Vec2 offset(double X, double rho) const {
    const WaveAt a = at(X);
    return {X + rho * a.y1 / a.w, a.y - rho / a.w};
  }
  // c' = (1, y') q
  double q(double X, double rho) const {
    const WaveAt a = at(X);
    return 1 + rho * a.y2 / (a.w * a.w * a.w);
  }
  double dq(double X, double rho) const {
    const WaveAt a = at(X);
    const double w3 = a.w * a.w * a.w;
    return rho * (a.y3 / w3 - 3 * a.y1 * a.y2 * a.y2 / (w3 * a.w * a.w));
  }
  // bounds: |q| <= 1 + rho p k, |q'| <= rho k^2 (p + 3 p^3), |q''| <= rho k^3 (p + 12 p^3 + 15 p^5)
  double q_bound(double rho) const { return 1 + rho * p * k; }
  double dq_bound(double rho) const { return rho * k * k * (p + 3 * p * p * p); }
  double ddq_bound(double rho) const {
    return rho * k * k * k * (p + 12 * p * p * p + 15 * std::pow(p, 5));
  }
};

/// The angular events about x: the points whose directions split the angle, and directions
/// given outright (the two of a line through x).
struct Events {
  std::vector<Vec2> points;
  std::vector<double> directions;
  void line_through_x(double slope) {
    directions.push_back(std::atan2(slope, 1.0));
    directions.push_back(std::atan2(-slope, -1.0));
  }
};

/// Events of the surface, over the X within delta of x0: where a ray from x is tangent to it,
/// and its intersections with the circles about x.
void surface_events(const Wave& wave, Vec2 x, double delta, const std::vector<double>& circle_radii,
                    double near, Events& ev) {
  const double p = wave.p, kw = wave.k, Aabs = std::abs(wave.A);
  const double x0 = x[0], x1 = x[1];
  const double a = x0 - delta, b = x0 + delta, reach = delta;
  // tangency of a ray from x: F = (X - x0) y' - (y - x1), F' = (X - x0) y''
  auto F = [&](double X) {
    const WaveAt w = wave.at(X);
    return (X - x0) * w.y1 - (w.y - x1);
  };
  auto dF = [&](double X) { return (X - x0) * wave.at(X).y2; };
  // (A = 0: a straight surface, tangent to no ray but its own line's through x)
  if (p == 0 && std::abs(x1 - wave.level) <= near) ev.line_through_x(0.0);
  for (double X : p == 0 ? std::vector<double>{}
                         : lipschitz_roots(F, dF, p * kw + reach * p * kw * kw, a, b)) {
    const Vec2 P{X, wave.at(X).y};
    if (norm(sub(P, x)) <= near) ev.line_through_x(wave.at(X).y1);  // x on the surface
    ev.points.push_back(P);
  }
  // intersections with the circles about x: H = (X - x0)^2 + (y - x1)^2 - r^2
  const double yr = std::abs(x1 - wave.level) + Aabs;
  for (double r : circle_radii) {
    auto H = [&](double X) {
      const WaveAt w = wave.at(X);
      return (X - x0 - r) * (X - x0 + r) + (w.y - x1) * (w.y - x1);
    };
    auto dH = [&](double X) {
      const WaveAt w = wave.at(X);
      return 2 * ((X - x0) + (w.y - x1) * w.y1);
    };
    for (double X : lipschitz_roots(H, dH, 2 * (1 + p * p + yr * p * kw), a, b))
      ev.points.push_back({X, wave.at(X).y});
  }
}

/// Where q = 1 + rho y''/w^3 changes sign (rho kappa > 1): the offset's cusps (q = 0) and its
/// swallowtails' crossings on the crests' verticals X_c (y = |A|): c_x(X) = X_c, X != X_c.
void cusp_events(const Wave& wave, double rho, double a, double b, Events& ev) {
  const double kw = wave.k;
  auto q = [&](double X) { return wave.q(X, rho); };
  auto dq = [&](double X) { return wave.dq(X, rho); };
  for (double X : lipschitz_roots(q, dq, wave.ddq_bound(rho), a, b))
    ev.points.push_back(wave.offset(X, rho));
  const double dqb = wave.dq_bound(rho);
  const double period = 2 * kPi / kw;
  const double crest_phase = wave.A > 0 ? kPi / 2 : -kPi / 2;
  const double first = std::ceil(((a - rho) * kw + wave.phase - crest_phase) / (2 * kPi));
  for (double m = first;; ++m) {
    const double Xc = (2 * kPi * m + crest_phase - wave.phase) / kw;
    if (Xc > b + rho) break;
    auto G = [&](double X) { return wave.offset(X, rho)[0] - Xc; };
    for (double X :
         lipschitz_roots(G, q, dqb, Xc - std::min(rho, period / 2), Xc + std::min(rho, period / 2)))
      ev.points.push_back(wave.offset(X, rho));
  }
}

/// Events of the offset c_rho, over the X whose offset point can be within delta of x
/// (|c_x - X| <= rho): tangent rays, intersections with the circles about x, cusps and
/// swallowtails.
void offset_events(const Wave& wave, double rho, Vec2 x, double delta,
                   const std::vector<double>& circle_radii, double near, Events& ev) {
  const double p = wave.p, kw = wave.k, Aabs = std::abs(wave.A);
  const double x0 = x[0], x1 = x[1];
  const double a = x0 - delta - rho, b = x0 + delta + rho;
  const double cx_reach = delta + 2 * rho, cy_reach = std::abs(x1 - wave.level) + Aabs + rho;
  const double qb = wave.q_bound(rho), dqb = wave.dq_bound(rho);
  // tangency of a ray from x: F = (c_x - x0) y' - (c_y - x1), F' = (c_x - x0) y''
  auto F = [&](double X) {
    const Vec2 c = wave.offset(X, rho);
    return (c[0] - x0) * wave.at(X).y1 - (c[1] - x1);
  };
  auto dF = [&](double X) { return (wave.offset(X, rho)[0] - x0) * wave.at(X).y2; };
  if (p == 0 && std::abs(x1 - wave.level + rho) <= near) ev.line_through_x(0.0);
  for (double X : p == 0 ? std::vector<double>{}
                         : lipschitz_roots(F, dF, qb * p * kw + cx_reach * p * kw * kw, a, b)) {
    const Vec2 c = wave.offset(X, rho);
    if (norm(sub(c, x)) <= near) ev.line_through_x(wave.at(X).y1);  // x on the offset
    ev.points.push_back(c);
  }
  // intersections with the circles about x: H = |c - x|^2 - r^2, H' = 2 q ((c_x - x0) + (c_y - x1)
  // y')
  for (double r : circle_radii) {
    auto H = [&](double X) {
      const Vec2 c = wave.offset(X, rho);
      return (c[0] - x0 - r) * (c[0] - x0 + r) + (c[1] - x1) * (c[1] - x1);
    };
    auto dH = [&](double X) {
      const Vec2 c = wave.offset(X, rho);
      return 2 * wave.q(X, rho) * ((c[0] - x0) + (c[1] - x1) * wave.at(X).y1);
    };
    const double M =
        2 * dqb * (cx_reach + cy_reach * p) + 2 * qb * (qb * (1 + p * p) + cy_reach * p * kw);
    for (double X : lipschitz_roots(H, dH, M, a, b)) ev.points.push_back(wave.offset(X, rho));
  }
  if (rho * p * kw > 1) cusp_events(wave, rho, a, b, ev);  // else q > 0: no cusps, no swallowtails
}

/// Events closer than this (in angle) are one: a double root (a circle about x touching an
/// offset) is a function flat to rounding over some 1e-8 of the window, which lists a cluster of
/// roots there, and each piece costs 41 rays; a split moved by that much leaves a kink 1e-7
/// inside a piece, which the adaptive rule resolves (and its estimate covers).
constexpr double kMergedEvents = 1e-7;

/// The events' directions within the support, sorted over [theta0, theta0 + 2 pi], those closer
/// than kMergedEvents merged.
std::vector<double> sorted_directions(Events ev, Vec2 x, double delta, double near) {
  std::vector<double>& events = ev.directions;
  for (Vec2 P : ev.points) {
    const Vec2 v = sub(P, x);
    const double r = norm(v);
    if (r > near && r <= delta * (1 + 1e-12)) events.push_back(std::atan2(v[1], v[0]));
  }
  if (events.empty()) events.push_back(0.0);
  const double theta0 = *std::min_element(events.begin(), events.end());
  for (double& t : events) t = theta0 + std::fmod(t - theta0 + 4 * kPi, 2 * kPi);
  events.push_back(theta0 + 2 * kPi);
  std::sort(events.begin(), events.end());
  std::vector<double> merged{events.front()};
  for (double t : events)
    if (t - merged.back() > kMergedEvents) merged.push_back(t);
  if (merged.size() == 1) merged.push_back(theta0 + 2 * kPi);
  merged.back() = theta0 + 2 * kPi;
  return merged;
}

/// The ray x + t e's crossings, t in (0, delta), with the surface and the offsets c_rho.
void ray_crossings(const Wave& wave, const std::vector<double>& radii, Vec2 x, double delta, Vec2 e,
                   std::vector<double>& cuts) {
  const double p = wave.p, kw = wave.k;
  const double x0 = x[0], x1 = x[1];
  // the surface: f(t) = y(x0 + t e0) - x1 - t e1, f' = y' e0 - e1, |f''| <= p k e0^2
  {
    auto f = [&](double t) { return wave.at(x0 + t * e[0]).y - x1 - t * e[1]; };
    auto df = [&](double t) { return wave.at(x0 + t * e[0]).y1 * e[0] - e[1]; };
    for (double t : lipschitz_roots(f, df, p * kw * e[0] * e[0], 0.0, delta)) cuts.push_back(t);
  }
  // the offsets: G(X) = cross(c - x, e), G' = q (e1 - y' e0)
  for (double rho : radii) {
    auto G = [&](double X) { return cross(sub(wave.offset(X, rho), x), e); };
    auto dG = [&](double X) { return wave.q(X, rho) * (e[1] - wave.at(X).y1 * e[0]); };
    const double M = wave.dq_bound(rho) * (1 + p) + wave.q_bound(rho) * p * kw;
    for (double X : lipschitz_roots(G, dG, M, x0 - delta - rho, x0 + delta + rho)) {
      const double t = dot(sub(wave.offset(X, rho), x), e);
      if (t > 0 && t < delta) cuts.push_back(t);
    }
  }
}

}  // namespace

BandLoci wave_band_loci(const WaveSurface& s, double delta, std::span<const double> radii) {
  const Wave wave{s.amplitude, s.wavenumber, s.phase, s.level,
                  std::abs(s.amplitude) * s.wavenumber};
  if (!(wave.p < 1))
    throw std::invalid_argument("the wave's C and D band needs steepness |A| k < 1");
  const std::vector<double> r(radii.begin(), radii.end());  // delta and the r_k
  const Vec2 x{0.0, 0.0};
  const double near = 1e-14 * delta;
  Events ev;
  surface_events(wave, x, delta, r, near, ev);
  for (double rho : r) offset_events(wave, rho, x, delta, r, near, ev);
  BandLoci out;
  out.events = sorted_directions(std::move(ev), x, delta, near);
  out.crossings = [wave, r, delta](Vec2 e, std::vector<double>& cuts) {
    ray_crossings(wave, r, {0.0, 0.0}, delta, e, cuts);
  };
  return out;
}

}  // namespace fsq::detail
