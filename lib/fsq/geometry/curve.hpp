// Smooth pieces of a free surface, seen from a kernel centre x: the geometry the cone
// decomposition (docs/method.md) integrates over.
//
// Each piece is a parametrised curve gamma(t), t in [t0, t1], traversed in the parameter's
// direction times `orientation` (+1 or -1) so that the fluid lies on the left of the oriented
// curve (its outward normal n dS = orientation (gamma'_y, -gamma'_x) dt). Positions are given
// relative to x and to an anchor point of the piece (its point nearest x):
//
//   v(t) = gamma(t) - x = anchor + offset(t),  rho^2(t) = |anchor|^2 + q(t),
//
// with offset(t) and q(t) formed without cancellation. This keeps the geometry consistent to
// the last bit near the anchor, where the integrand of a point close to the surface has a
// peak of width |anchor|: the angle swept there, int det(v, gamma')/rho^2 dt, then comes out
// exactly as the analytic geometry says (docs/method.md: split, and integrate small things).
//
//   SegmentPiece  a straight side (polygon edge, flat surface): v(s) = s e - c n_left;
//   ArcPiece      a circle of radius R around c (a drop, or a cavity with orientation -1);
//   WavePiece     the graph y = A sin(k X + phi), fluid below (orientation -1 in X).
//
// crossings(piece, r) returns every parameter where rho = r, in order. Segments and arcs solve a
// quadratic / an acos; the wave isolates roots with a Lipschitz bound on the derivative (an
// interval whose end values |g(a)| + |g(b)| exceed the bound times its length holds no root),
// so that no crossing is missed, however close two of them are (down to 1e-13 of the support).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <variant>
#include <vector>

namespace fsq {

using Vec2 = std::array<double, 2>;

inline double dot(Vec2 a, Vec2 b) { return a[0] * b[0] + a[1] * b[1]; }
inline double cross(Vec2 a, Vec2 b) { return a[0] * b[1] - a[1] * b[0]; }
inline Vec2 sub(Vec2 a, Vec2 b) { return {a[0] - b[0], a[1] - b[1]}; }
inline double norm(Vec2 a) { return std::hypot(a[0], a[1]); }

/// The point of segment ab nearest x: its distance, and its position s in [0, 1] along ab.
struct EdgeFoot {
  double distance, s;
};
inline EdgeFoot edge_foot(Vec2 a, Vec2 b, Vec2 x) {
  const Vec2 e = sub(b, a);
  const double s = std::clamp(dot(sub(x, a), e) / dot(e, e), 0.0, 1.0);
  return {norm({a[0] + s * e[0] - x[0], a[1] + s * e[1] - x[1]}), s};
}

/// Local geometry at one parameter value.
struct CurvePoint {
  Vec2 v;        ///< gamma(t) - x
  Vec2 tangent;  ///< dgamma/dt (in the parameter's direction)
  double q;      ///< rho^2 - |anchor|^2, accurate
  double det;    ///< det(v, gamma'), formed without cancellation where the shape allows
};

/// gamma(s) = x + s e - c n, n = (-e_y, e_x), |e| = 1, s in [s0, s1]; c > 0: x on the left.
struct SegmentPiece {
  Vec2 e;
  double c;  ///< signed distance of x to the edge's line (positive on the fluid side)
  CurvePoint at(double s) const {
    return {{s * e[0] + c * e[1], s * e[1] - c * e[0]}, e, s * s, c};
  }
};

/// gamma(phi) = centre + R (cos(psi + phi), sin(psi + phi)), psi the direction from the centre
/// to x (phi = 0 nearest x). D = |x - centre|, gap = R - D given separately (accurate sign).
struct ArcPiece {
  double R, D, gap;  ///< gap = R - D
  double cos_psi, sin_psi;
  CurvePoint at(double phi) const;
};

/// gamma = (X, level + A sin(k X + phase)) at X = X_anchor + t: the parameter is the offset t
/// from the anchor (the point nearest x), so that near it offsets are exact (X itself would round
/// them), and the anchor's phase is reduced from the exact k X_anchor + phase (exact_offsets.hpp).
struct WavePiece {
  double A, k, phase, level = 0.0;
  double X_anchor = 0.0;
  Vec2 anchor{};                              ///< gamma(X_anchor) - x
  double cos_anchor = 1.0, sin_anchor = 0.0;  ///< cos, sin of the anchor's phase k X_anchor + phase
  double phase_anchor = 0.0;                  ///< that phase, reduced to [-pi, pi]
  /// Anchors the piece at gamma(X) (X_anchor, anchor and the phase's cos and sin), for centre x.
  void set_anchor(double X, Vec2 x);
  CurvePoint at(double t) const;
  /// Bounds for |gamma'| and |gamma''| (any X).
  double speed_bound() const;
  double acceleration_bound() const;
};

/// A parameter interval of a wave on which rho^2 is provably monotone, between two of its
/// critical points: curve.cpp's partition, found once per point.
struct WaveInterval {
  double a, b;
};

struct CurvePiece {
  std::variant<SegmentPiece, ArcPiece, WavePiece> shape;
  double t0 = 0.0, t1 = 0.0;
  double orientation = 1.0;
  /// |anchor|: the distance from x to the anchor point (0 when x lies on the piece).
  double anchor_distance = 0.0;
  /// Parameters of the local minima of rho inside (t0, t1) (the points of the piece nearest x).
  std::vector<double> nearest;
  /// A wave's partition of [t0, t1] (wave_nearest_points found it; crossings() reuses it), or
  /// empty (crossings() then finds it).
  std::vector<WaveInterval> partition;

  CurvePoint at(double t) const {
    return std::visit([t](const auto& s) { return s.at(t); }, shape);
  }
  double rho(double t) const;
};

/// Every t in (piece.t0, piece.t1) with rho(t) = r, in increasing order (tangencies, where rho
/// touches r without crossing it, may or may not be listed: they change nothing downstream).
std::vector<double> crossings(const CurvePiece& piece, double r);

/// The local minima of rho on the wave over parameters [a, b] (the critical points of rho^2 where
/// its derivative goes from - to +), isolated with the same derivative bounds; the partition of
/// [a, b] they come from into *partition when given.
std::vector<double> wave_nearest_points(const WavePiece& w, double a, double b,
                                        std::vector<WaveInterval>* partition = nullptr);

}  // namespace fsq
