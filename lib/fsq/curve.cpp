#include "fsq/curve.hpp"

#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <limits>
#include <numbers>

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

/// Parameter intervals of the wave window on which g = rho^2 - r^2 is provably monotone, and the
/// small intervals around the critical points of g (where g' may vanish), in order.
struct Partition {
  std::vector<WaveInterval> intervals;
};

/// g'(X) = 2 v . gamma' for the wave.
double wave_g_prime(const WavePiece& w, double X) {
  const CurvePoint p = w.at(X);
  return 2 * dot(p.v, p.tangent);
}

Partition wave_partition(const WavePiece& w, double a, double b, double v_bound, double min_width) {
  // |g''| = 2 |gamma'|^2 + 2 v . gamma'' <= 2 (S^2 + V Acc): an interval with
  // |g'(a)| + |g'(b)| > L2 (b - a) holds no zero of g', so g is monotone on it.
  const double L2 = 2 * (w.speed_bound() * w.speed_bound() + v_bound * w.acceleration_bound());
  Partition out;
  struct Item {
    double a, b, ga, gb;
  };
  std::vector<Item> stack{{a, b, wave_g_prime(w, a), wave_g_prime(w, b)}};
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    if (std::abs(it.ga) + std::abs(it.gb) > L2 * (it.b - it.a)) {
      out.intervals.push_back({it.a, it.b, true});
    } else if (it.b - it.a < min_width) {
      out.intervals.push_back({it.a, it.b, false});
    } else {
      const double m = 0.5 * (it.a + it.b), gm = wave_g_prime(w, m);
      stack.push_back({m, it.b, gm, it.gb});  // left half popped first: intervals come in order
      stack.push_back({it.a, m, it.ga, gm});
    }
  }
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

CurvePoint WavePiece::at(double t) const {
  const double X = X_anchor + t;
  const double dy = 2 * A * std::cos(k * (X_anchor + 0.5 * t) + phase) * std::sin(0.5 * k * t);
  const Vec2 v{anchor[0] + t, anchor[1] + dy};
  const double q = 2 * (anchor[0] * t + anchor[1] * dy) + t * t + dy * dy;
  const Vec2 tangent{1.0, A * k * std::cos(k * X + phase)};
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
    const double L1 = 2 * v_bound * w.speed_bound();    // |g'| <= 2 |v| |gamma'|
    // the partition found with the nearest points when the piece carries it (rho^2 - r^2 is
    // monotone where rho^2 is, whatever r)
    const Partition part = piece.partition.empty()
                               ? wave_partition(w, a, b, v_bound, 1e-9 * (b - a))
                               : Partition{piece.partition};
    for (const auto& iv : part.intervals) {
      const double ga = g(iv.a), gb = g(iv.b);
      if (iv.monotone) {
        if ((ga < 0) != (gb < 0)) keep(bracketed_root(g, iv.a, iv.b, ga, gb));
        continue;
      }
      // Around a critical point: Lipschitz isolation on g itself, to 1e-13 of the window.
      struct Item {
        double a, b, ga, gb;
      };
      std::vector<Item> stack{{iv.a, iv.b, ga, gb}};
      while (!stack.empty()) {
        const Item it = stack.back();
        stack.pop_back();
        if (std::abs(it.ga) + std::abs(it.gb) > L1 * (it.b - it.a)) continue;  // no root
        if (it.b - it.a < 1e-13 * (b - a)) {
          if ((it.ga < 0) != (it.gb < 0)) keep(bracketed_root(g, it.a, it.b, it.ga, it.gb));
          continue;
        }
        const double m = 0.5 * (it.a + it.b), gm = g(m);
        stack.push_back({m, it.b, gm, it.gb});
        stack.push_back({it.a, m, it.ga, gm});
      }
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
  const Partition part = wave_partition(w, a, b, v_bound, 1e-9 * (b - a));
  if (partition != nullptr) *partition = part.intervals;
  std::vector<double> out;
  auto gp = [&](double X) { return wave_g_prime(w, X); };
  for (const auto& iv : part.intervals) {
    if (iv.monotone) continue;
    const double ga = gp(iv.a), gb = gp(iv.b);
    if (ga < 0 && gb >= 0)
      out.push_back(bracketed_root(gp, iv.a, iv.b, ga, gb));  // a minimum of rho
  }
  // adjacent ambiguous intervals around one critical point give one minimum each side: dedupe
  std::vector<double> merged;
  for (double t : out)
    if (merged.empty() || t - merged.back() > 2e-9 * (b - a)) merged.push_back(t);
  return merged;
}

}  // namespace fsq
