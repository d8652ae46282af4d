#include "fsq/geometry/curve.hpp"

#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <limits>
#include <numbers>

#include "fsq/numerics/exact_offsets.hpp"
#include "fsq/numerics/lipschitz_roots.hpp"

namespace fsq {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// The root of f in [a, b], f(a) and f(b) of opposite signs (or one zero), to full precision.
template <class F>
double bracketed_root(F f, double a, double b, double fa, double fb) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  std::uintmax_t iterations = 200;
  const auto tol = [](double lo, double hi) {
    return std::abs(hi - lo) <= 2 * kEps * std::max(std::abs(lo), std::abs(hi));
  };
  const auto [lo, hi] = boost::math::tools::toms748_solve(f, a, b, fa, fb, tol, iterations);
  return 0.5 * (lo + hi);
}

/// g'(X) = 2 v . gamma' and g''(X) = 2 (|gamma'|^2 + v . gamma'') for the wave, g = rho^2
/// (gamma'' = (0, y''), y'' = -A k^2 sin(alpha + k t), alpha the anchor's reduced phase: the
/// argument then rounds by eps (pi + k t), not eps k |X|).
double wave_g_prime(const WavePiece& w, double t) {
  const CurvePoint p = w.at(t);
  return 2 * dot(p.v, p.tangent);
}
double wave_g_second(const WavePiece& w, double t) {
  const CurvePoint p = w.at(t);
  const double y2 = -w.A * w.k * w.k * std::sin(w.phase_anchor + w.k * t);
  return 2 * (dot(p.tangent, p.tangent) + p.v[1] * y2);
}

/// The wave window [a, b] cut at the critical points of rho^2 (the roots of g', every one
/// isolated by lipschitz_roots with |g'''| = |6 gamma'.gamma'' + 2 v.gamma'''| <= 6 S Acc +
/// 2 V |A| k^3): intervals on which rho^2, and so rho^2 - r^2 for every r, is monotone.
/// (A bound on g'' alone, an interval being monotone once |g'(a)| + |g'(b)| > L2 (b - a), would
/// bisect to the floor over the whole stretch where g' stays below L2 times the floor: below a
/// crest whose evolute passes near x, where g' has a near-double zero.)
std::vector<WaveInterval> wave_partition(const WavePiece& w, double a, double b, double v_bound) {
  const double S = w.speed_bound(), acc = w.acceleration_bound();
  const double M3 = 6 * S * acc + 2 * v_bound * acc * w.k;
  const std::vector<double> critical =
      lipschitz_roots([&](double t) { return wave_g_prime(w, t); },
                      [&](double t) { return wave_g_second(w, t); }, M3, a, b);
  std::vector<WaveInterval> out;
  double from = a;
  for (double t : critical) {
    if (t > from && t < b) out.push_back({from, t});
    from = std::max(from, t);
  }
  out.push_back({from, b});
  return out;
}

}  // namespace

CurvePoint ArcPiece::at(double phi) const {
  const double s = std::sin(phi), c = std::cos(phi), sh = std::sin(0.5 * phi);
  const double radial = gap - 2 * R * sh * sh, tangential = R * s;  // along e_r, e_t
  const Vec2 v{radial * cos_psi - tangential * sin_psi, radial * sin_psi + tangential * cos_psi};
  const double tr = -R * s, tt = R * c;
  const Vec2 tangent{tr * cos_psi - tt * sin_psi, tr * sin_psi + tt * cos_psi};
  // det = R (gap cos(phi) + 2 R sin^2(phi/2)): exact for a centre on the circle (gap = 0)
  return {v, tangent, 4 * R * D * sh * sh, R * (gap * c + 2 * R * sh * sh)};
}

void WavePiece::set_anchor(double X, Vec2 x) {
  X_anchor = X;
  const DoubleDouble reduced = reduced_phase(k, X, phase);
  phase_anchor = reduced.hi;
  const SinCos phi = sin_cos(reduced);
  cos_anchor = phi.cos;
  sin_anchor = phi.sin;
  // The height in 64 bits: in double, A sin rounds by eps |A| (an ulp of the sine, half of the
  // product), which for a wave many supports high is far more than the offset's own half ulp;
  // sinl of the reduced phase and the sum leave 2^-63 (|A| + |level - y|).
  const long double sine = sinl(static_cast<long double>(reduced.hi) + reduced.lo);
  anchor = {X - x[0], static_cast<double>((static_cast<long double>(level) - x[1]) + A * sine)};
}

// With alpha = k X_anchor + phase and beta = k t / 2: y(X_anchor + t) - y(X_anchor) =
// 2 A cos(alpha + beta) sin(beta) (no cancellation for small t) and y' = A k cos(alpha + 2 beta),
// both by the angle-addition formulas from one sin and cos of beta (the piece keeps alpha's):
// three transcendentals a point would be a large share of a wave's Gamma. Each is accurate to a
// few eps absolute, as the direct cosines of a rounded argument are.
CurvePoint WavePiece::at(double t) const {
  const double beta = 0.5 * k * t;
  const double sb = std::sin(beta), cb = std::cos(beta);
  const double cos_mid = cos_anchor * cb - sin_anchor * sb;  // cos(alpha + beta)
  const double cos_end =
      cos_mid * cb - (sin_anchor * cb + cos_anchor * sb) * sb;  // cos(alpha + 2 beta)
  const double dy = 2 * A * cos_mid * sb;
  const Vec2 v{anchor[0] + t, anchor[1] + dy};
  const double q = 2 * (anchor[0] * t + anchor[1] * dy) + t * t + dy * dy;
  const Vec2 tangent{1.0, A * k * cos_end};
  return {v, tangent, q, cross(v, tangent)};
}

double WavePiece::speed_bound() const { return std::sqrt(1 + A * A * k * k); }
double WavePiece::acceleration_bound() const { return std::abs(A) * k * k; }

double CurvePiece::rho(double t) const {
  const double q = at(t).q;
  return std::sqrt(std::max(anchor_distance * anchor_distance + q, 0.0));
}

std::vector<double> crossings(const CurvePiece& piece, double r) {
  std::vector<double> out;
  const double d = piece.anchor_distance;
  auto keep = [&](double t) {
    if (t > piece.t0 && t < piece.t1) out.push_back(t);
  };
  if (std::holds_alternative<SegmentPiece>(piece.shape)) {
    if (r > d) {
      const double s = std::sqrt((r - d) * (r + d));
      keep(-s);
      keep(s);
    }
  } else if (const auto* arc = std::get_if<ArcPiece>(&piece.shape)) {
    // rho^2 = gap^2 + 4 R D sin^2(phi/2) = r^2
    if (r > d && arc->D > 0) {
      const double s2 = (r - d) * (r + d) / (4 * arc->R * arc->D);
      if (s2 < 1) {
        const double phi = 2 * std::asin(std::sqrt(s2));
        keep(-phi);
        keep(phi);
      }
    }
  } else {
    const auto& w = std::get<WavePiece>(piece.shape);
    const double a = piece.t0, b = piece.t1;
    const CurvePoint pa = w.at(a), pb = w.at(b);
    const double v_bound = std::max(std::hypot(pa.v[0], pa.v[1]), std::hypot(pb.v[0], pb.v[1])) +
                           w.speed_bound() * (b - a);
    const double r2 = (r - d) * (r + d);
    auto g = [&](double X) { return w.at(X).q - r2; };  // rho^2 - r^2
    // the partition found with the nearest points when the piece carries it (rho^2 - r^2 is
    // monotone where rho^2 is, whatever r)
    const std::vector<WaveInterval> part =
        piece.partition.empty() ? wave_partition(w, a, b, v_bound) : piece.partition;
    for (const auto& iv : part) {
      const double ga = g(iv.a), gb = g(iv.b);
      if ((ga < 0) != (gb < 0)) keep(bracketed_root(g, iv.a, iv.b, ga, gb));
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<double> wave_nearest_points(const WavePiece& w, double a, double b,
                                        std::vector<WaveInterval>* partition) {
  const CurvePoint pa = w.at(a), pb = w.at(b);
  const double v_bound = std::max(std::hypot(pa.v[0], pa.v[1]), std::hypot(pb.v[0], pb.v[1])) +
                         w.speed_bound() * (b - a);
  const std::vector<WaveInterval> part = wave_partition(w, a, b, v_bound);
  // a minimum of rho where rho^2 goes from decreasing to increasing (a touching critical point,
  // rho^2 monotone across it, is none)
  std::vector<double> out;
  for (std::size_t i = 0; i + 1 < part.size(); ++i)
    if (wave_g_prime(w, 0.5 * (part[i].a + part[i].b)) < 0 &&
        wave_g_prime(w, 0.5 * (part[i + 1].a + part[i + 1].b)) > 0)
      out.push_back(part[i].b);
  if (partition != nullptr) *partition = part;
  return out;
}

}  // namespace fsq
