// fsq_curved_reference: independent high-precision reference values for curved and composite
// free surfaces (disc, polygon, wave).
//
// Contract: tools/reference/CURVED_SPEC.md.  Every quantity is its own integral of its own
// integrand over Omega_* = B_delta(x) ∩ Omega, computed by nested Boost tanh_sinh quadrature in
// boost::multiprecision::float128 over vertical strips (outer xi = x* - x0, inner eta = y* - y0):
// at each xi the fluid part of the support chord is a union of eta-intervals computed exactly
// from the geometry, and the outer integral is split wherever that structure or the integrand is
// not smooth.  Surface integrals run along a parametrisation of ∂Omega ∩ B_delta(x).
//
// The C forms (gradp_C, gradp_D, divu_C; cases marked c_forms) need Gamma(x*) at every node: on a
// drop from a float128 Chebyshev table of its radial integral (DiscGammaStar), under a wave by
// closed-form erf columns over the dry part of x*'s support integrated along vertical lines
// (WaveGammaStar; long double for cost, every 256th node also in float128, the largest difference
// written to the header), with the nested integrals split on the wave's lower offset curve where
// Gamma(x*) is not smooth (WaveOffset: cusps, the swallowtail's crossing on the crest's vertical,
// its crossings with the support circle, its points on every chord). The header of each group's
// CSV states the checks: eq. 16 (two independent integrals), the Gamma(x*) checks against the
// 2-D strip Gamma(x), and the largest error estimate (the wave's C rows: looser tolerances, ~1e-15
// relative estimates, pessimistic: |I_k - I_{k-1}|).
//
// Deliberately no fsq header and no fsq code: own kernels, own fields, own geometry, own algorithm,
// own precision (the kernels, fields and quadrature helpers it shares with the other generators
// are in float128_common.hpp).

#include <omp.h>

#include <algorithm>
#include <array>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "float128_common.hpp"

namespace {

using namespace fsq_reference;

std::string fmt17(double v) {  // a double with 17 significant digits (round-trips)
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string shortest(double v) {  // the shortest decimal that parses back to v
  char buf[64];
  for (int p = 1; p <= 17; ++p) {
    std::snprintf(buf, sizeof buf, "%.*g", p, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

// ------------------------------------------------------------------------------------------
// Scene definitions (doubles, exactly as written to curved_cases.json)
// ------------------------------------------------------------------------------------------
enum class SType { Disc, Polygon, Wave };
struct SurfaceDef {
  SType type{};
  double cx = 0, cy = 0, radius = 0;            // disc
  bool inside = true;                           // disc: fluid inside
  std::vector<std::array<double, 2>> vertices;  // polygon, counter-clockwise, fluid inside
  double A = 0, k = 0, phi = 0;                 // wave y = A sin(k x + phi), fluid below
};
struct KernelDef {
  KType type{};
  double h = 0, b = 3;  // b only for the Gaussian (delta = 2h for the others)
  double delta() const { return type == KType::Gaussian ? b * h : 2 * h; }
};
struct CaseDef {
  std::string name;
  KernelDef kernel;
  SurfaceDef surface;
  std::vector<std::array<double, 2>> points;
  bool c_forms = false;  // also gradp_C, gradp_D, divu_C (a drop with R >= delta, DiscGammaStar; a
                         // Gaussian under a wave, WaveGammaStar)
};
struct Group {
  std::string name, what;
  std::vector<CaseDef> cases;
};

// ------------------------------------------------------------------------------------------
// Quadrature
// ------------------------------------------------------------------------------------------
struct Tol {
  // relative tolerances (Boost stops when |I_k - I_{k-1}| <= tol * L1); the estimate is the
  // difference of the last two levels, so the true error is far below it (CURVED_SPEC.md).
  R outer = R("1e-25");
  R inner = R("1e-27");
  std::size_t max_levels = 12;
  // smallest abscissa complement kept in the tanh-sinh tables; every integrand is bounded, so
  // the neglected end pieces are < 1e-40 |f| length
  R min_complement = R("1e-40");
};
Tol g_tol;
// The wave's C forms (WaveGammaStar: Gamma(x*) a 1-D tanh-sinh at each of ~10^5 nodes): looser
// than g_tol, their cost being ~10^3 that of the other rows; tools/reference/BENCH.md.
struct WaveCTol {
  R outer = R("1e-15"), inner = R("1e-16"), gamma = R("1e-20");  // gamma: the float128 spot checks
  long double gamma_ld = 1e-17L;
};
WaveCTol g_wave_c_tol;
// A polygon's C forms (PolygonGammaStar: Gamma(x*) a 1-D tanh-sinh of erf columns at each node,
// ~10^5-10^6 nodes a point): the nested float128 integrals and Gamma(x*) (long double; float128
// for the spot checks and with all_f128) at these relative tolerances (CURVED_SPEC.md).
struct CdTol {
  R outer = R("1e-16"), inner = R("1e-17"), gamma = R("1e-24");
  long double gamma_ld = 1e-17L;
  bool all_f128 = false;
};
CdTol g_cd_tol;
const bool g_debug =
    std::getenv("FSQ_REF_DEBUG") != nullptr;  // development aid: trace the outer pieces
bool g_probe = false;  // development aid (--wave-probe): trace one Gamma(x*) of the wave

struct Quads {
  tanh_sinh<R> outer, inner;
  Quads()
      : outer(g_tol.max_levels, g_tol.min_complement),
        inner(g_tol.max_levels, g_tol.min_complement) {}
};
Quads& quads() {
  static thread_local Quads q;
  return q;
}

// One piece [a, b] of a 1-D integral of f(x, c).  A piece narrower than `tiny` (ends that coincide
// up to rounding: e.g. the crossings of two symmetric edges with the support circle, computed
// separately) has an integrand that is rounding noise at the relative tolerances used here, and
// tanh-sinh would run to its last level; its contribution is below tiny x max|f|: midpoint rule,
// the whole value counted as error.
template <class F>
Res ts_piece(tanh_sinh<R>& q, F&& f, const R& a, const R& b, const R& tol, const R& tiny) {
  Res r;
  if (b - a < tiny) {
    const R m = (a + b) / 2;
    r.val = (b - a) * f(m, b - m);
    r.err = r.l1 = abs(r.val);
    return r;
  }
  r.val = ts_integrate(q, f, a, b, tol, &r.err, &r.l1);
  return r;
}

// 1-D tanh-sinh over [lo, hi] split at `splits`; f(x, c, a, b) gets the piece [a, b] and the Boost
// complement c (c = a - x < 0 on the left half, b - x > 0 on the right half, centre included), so
// that it can form distances to the piece ends without cancellation.
template <class F>
Res integrate_pieces(tanh_sinh<R>& q, F&& f, const R& lo, const R& hi, const std::vector<R>& splits,
                     const R& tol, const R& tiny) {
  Res r;
  if (!(hi > lo)) return r;
  const auto pts = sorted_inside(splits, lo, hi);
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const R a = pts[i], b = pts[i + 1];
    r = r + ts_piece(
                q, [&](const R& x, const R& c) { return f(x, c, a, b); }, a, b, tol, tiny);
  }
  return r;
}

// The roots of a smooth g in [lo, hi] given g' and a bound M >= |g''| there, and the points where
// a root cannot be separated at 1e-30 scale (tangencies).  Cannot miss a root: on a piece
// [m - w, m + w] the bound proves either monotonicity (|g'(m)| > M w: at most one root, found by
// bracketing) or the absence of roots (|g(m)| > |g'(m)| w + M w^2/2); otherwise the piece is
// halved. Starts from 32 pieces (the bound is global, so this only saves levels). T: the number
// type (R; long double for WaveGammaStar), `bits` its bracketing accuracy, `sep` the relative
// separation below which a root pair counts as a tangency.
template <class T, class G, class GP>
std::vector<T> bound_roots_t(G&& g, GP&& gp, const T& M, const T& lo, const T& hi, const T& scale,
                             int bits, const T& sep) {
  using std::abs;
  std::vector<T> roots;
  std::function<void(const T&, const T&)> rec = [&](const T& a, const T& b) {
    const T m = (a + b) / 2, w = (b - a) / 2;
    const T gm = g(m), gpm = gp(m);
    if (abs(gpm) > M * w) {
      const T ga = g(a), gb = g(b);
      if (ga == 0) roots.push_back(a);
      if (gb == 0) roots.push_back(b);
      if ((ga < 0 && gb > 0) || (ga > 0 && gb < 0)) {
        boost::uintmax_t it = 400;
        const auto br = boost::math::tools::toms748_solve(
            g, a, b, ga, gb, boost::math::tools::eps_tolerance<T>(bits), it);
        roots.push_back((br.first + br.second) / 2);
      }
      return;
    }
    if (abs(gm) > abs(gpm) * w + M * w * w / 2) return;
    if (w < sep * scale) {
      roots.push_back(m);  // tangency (or a root pair closer than sep scale)
      return;
    }
    rec(a, m);
    rec(m, b);
  };
  const int n0 = 32;
  for (int i = 0; i < n0; ++i) rec(lo + (hi - lo) * i / n0, lo + (hi - lo) * (i + 1) / n0);
  std::sort(roots.begin(), roots.end());
  roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
  return roots;
}
template <class G, class GP>
std::vector<R> bound_roots(G&& g, GP&& gp, const R& M, const R& lo, const R& hi, const R& scale) {
  return bound_roots_t<R>(g, gp, M, lo, hi, scale, 112, R("1e-30"));
}

// ------------------------------------------------------------------------------------------
// Geometry seen from the point x: every coordinate relative to x (xi = x* - x0, eta = y* - y0),
// exact in float128 (differences of doubles).
// ------------------------------------------------------------------------------------------
struct Iv {
  R lo, hi;  // an endpoint equal to -Y or +Y (exactly) lies on the support circle
};

// A piece of ∂Omega ∩ B_delta(x), parametrised by t in [a, b]: at(t) gives the point and
// n* dS/dt (outward normal of Omega times the line element).
struct Piece {
  R a, b;
  std::vector<R> splits;
  std::function<void(const R& t, R& xi, R& eta, R& nx, R& ny)> at;
};

struct Geometry {
  SType type{};
  // disc: centre relative to x, radius, fluid side, |c - x|, angle of x - c
  R cx, cy, rad, D, theta_x;
  bool inside = true;
  // polygon: vertices relative to x
  std::vector<std::array<R, 2>> v;
  // wave: eta_s(xi) = A sin(k (x0 + xi) + phi) - y0
  R A, k, phi, x0, y0;

  Geometry(const SurfaceDef& s, double px, double py) : type(s.type) {
    x0 = px;
    y0 = py;
    switch (type) {
      case SType::Disc:
        cx = R(s.cx) - x0;
        cy = R(s.cy) - y0;
        rad = s.radius;
        inside = s.inside;
        D = sqrt(cx * cx + cy * cy);
        theta_x = D > 0 ? R(atan2(-cy, -cx)) : R(0);
        break;
      case SType::Polygon:
        for (const auto& p : s.vertices) v.push_back({R(p[0]) - x0, R(p[1]) - y0});
        break;
      case SType::Wave:
        A = s.A;
        k = s.k;
        phi = s.phi;
        break;
    }
  }

  R wave_eta(const R& xi) const { return A * sin(k * (x0 + xi) + phi) - y0; }
  R wave_slope(const R& xi) const { return A * k * cos(k * (x0 + xi) + phi); }

  // The fluid part of the vertical chord {xi} x [-Y, Y] of the support disc, as eta-intervals.
  void section(const R& xi, const R& Y, std::vector<Iv>& out) const {
    auto clip = [&](const R& lo, const R& hi) {
      const R l = lo > -Y ? lo : R(-Y);
      const R u = hi < Y ? hi : Y;
      if (u > l) out.push_back({l, u});
    };
    switch (type) {
      case SType::Disc: {
        const R u = xi - cx;
        if (abs(u) < rad) {
          const R half = sqrt((rad - u) * (rad + u));
          if (inside) {
            clip(cy - half, cy + half);
          } else {
            if (cy - half > -Y) clip(-Y, cy - half);
            if (cy + half < Y) clip(cy + half, Y);
          }
        } else if (!inside) {
          clip(-Y, Y);
        }
        return;
      }
      case SType::Polygon: {
        // crossings of the vertical line with the edges; half-open rule at the vertices
        std::vector<R> ys;
        const std::size_t n = v.size();
        for (std::size_t i = 0; i < n; ++i) {
          const auto& P = v[i];
          const auto& Q = v[(i + 1) % n];
          if ((P[0] <= xi) != (Q[0] <= xi))
            ys.push_back(P[1] + (xi - P[0]) * (Q[1] - P[1]) / (Q[0] - P[0]));
        }
        std::sort(ys.begin(), ys.end());
        for (std::size_t i = 0; i + 1 < ys.size(); i += 2) clip(ys[i], ys[i + 1]);
        return;
      }
      case SType::Wave: {
        const R e = wave_eta(xi);
        if (e > -Y) clip(-Y, e);
        return;
      }
    }
  }

  // Disc: half-angle theta_rho of the arc of the disc circle inside |x* - x| < rho (around
  // theta_x): sin^2(theta_rho/2) = (rho^2 - (R - D)^2) / (4 R D), without cancellation.
  // Returns -1: no intersection, circle outside (or enclosing) the rho-disc; 4 (> pi): circle
  // inside. `radius` other than the disc's: the same for a concentric circle (the C forms'
  // Gamma(x*) kink).
  R disc_half_angle(const R& rho) const { return disc_half_angle(rho, rad); }
  R disc_half_angle(const R& rho, const R& radius) const {
    if (D == 0) return radius < rho ? R(4) : R(-1);
    const R val = (rho - radius + D) * (rho + radius - D) / (4 * radius * D);
    if (val <= 0) return R(-1);
    if (val >= 1) return R(4);
    return 2 * asin(sqrt(val));
  }

  // Wave: the roots of g(xi) = eta_s(xi)^2 + xi^2 - rho^2 in [-rho, rho] (the crossings of the
  // surface with the circle of radius rho about x), and the points where a root cannot be
  // separated at 1e-30 rho (tangencies): bound_roots with M >= |g''|.
  std::vector<R> wave_roots(const R& rho) const {
    auto g = [&](const R& t) {
      const R e = wave_eta(t);
      return e * e + (t - rho) * (t + rho);
    };
    auto gp = [&](const R& t) { return 2 * wave_eta(t) * wave_slope(t) + 2 * t; };
    const R emax = abs(A) + abs(y0);
    const R M = 2 * (A * A * k * k + emax * abs(A) * k * k + 1);
    return bound_roots(g, gp, M, -rho, rho, rho);
  }

  // xi-coordinates of the points where ∂Omega meets the circle |x* - x| = rho
  std::vector<R> crossings(const R& rho) const {
    std::vector<R> out;
    switch (type) {
      case SType::Disc: {
        const R t = disc_half_angle(rho);
        if (t >= 0 && t <= kPi) {
          out.push_back(cx + rad * cos(theta_x - t));
          out.push_back(cx + rad * cos(theta_x + t));
        }
        break;
      }
      case SType::Polygon:
        for (std::size_t i = 0; i < v.size(); ++i) {
          const auto& P = v[i];
          const auto& Q = v[(i + 1) % v.size()];
          for (const R& t : edge_circle(P, Q, rho))
            if (t >= 0 && t <= 1) out.push_back(P[0] + t * (Q[0] - P[0]));
        }
        break;
      case SType::Wave:
        out = wave_roots(rho);
        break;
    }
    return out;
  }

  // Roots t of |P + t (Q - P)|^2 = rho^2 (none, or two, ascending; stable quadratic formula).
  static std::vector<R> edge_circle(const std::array<R, 2>& P, const std::array<R, 2>& Q,
                                    const R& rho) {
    const R dx = Q[0] - P[0], dy = Q[1] - P[1];
    const R a = dx * dx + dy * dy;
    const R bh = P[0] * dx + P[1] * dy;  // half of the linear coefficient
    const R c = P[0] * P[0] + P[1] * P[1] - rho * rho;
    const R disc = bh * bh - a * c;
    if (!(disc > 0)) return {};
    const R sq = sqrt(disc);
    const R qq = bh >= 0 ? R(-(bh + sq)) : R(-bh + sq);
    R t1 = qq / a, t2 = qq != 0 ? R(c / qq) : R(-t1);
    if (t1 > t2) std::swap(t1, t2);
    return {t1, t2};
  }

  // xi where the section structure changes, independently of the circles: polygon vertices,
  // the disc's leftmost and rightmost points.
  std::vector<R> structure() const {
    std::vector<R> out;
    if (type == SType::Disc) {
      out.push_back(cx - rad);
      out.push_back(cx + rad);
    }
    if (type == SType::Polygon)
      for (const auto& p : v) out.push_back(p[0]);
    return out;
  }

  // ∂Omega ∩ B_delta(x) as parametrised pieces, split where the kernel is not smooth along them.
  std::vector<Piece> pieces(const Kernel& K) const {
    std::vector<Piece> out;
    switch (type) {
      case SType::Disc:
        disc_pieces(K, out);
        break;
      case SType::Polygon:
        polygon_pieces(K, out);
        break;
      case SType::Wave:
        wave_pieces(K, out);
        break;
    }
    return out;
  }
  // The disc's arc inside the support, theta about theta_x.
  void disc_pieces(const Kernel& K, std::vector<Piece>& out) const {
    const R delta = K.delta;
    const R t0 = disc_half_angle(delta);
    if (t0 < 0) return;
    const R half = t0 > kPi ? kPi : t0;  // full circle: theta in [theta_x - pi, theta_x + pi]
    Piece p;
    p.a = theta_x - half;
    p.b = theta_x + half;
    if (K.odd_powers()) p.splits.push_back(theta_x);  // the point of the circle nearest to x
    if (K.inner_circle()) {
      const R th = disc_half_angle(K.h);
      if (th >= 0 && th <= kPi) {
        p.splits.push_back(theta_x - th);
        p.splits.push_back(theta_x + th);
      }
    }
    const R sgn = inside ? 1 : -1;  // outward normal of Omega
    const R ccx = cx, ccy = cy, rr = rad;
    p.at = [ccx, ccy, rr, sgn](const R& t, R& xi, R& eta, R& nx, R& ny) {
      const R c = cos(t), s = sin(t);
      xi = ccx + rr * c;
      eta = ccy + rr * s;
      nx = sgn * rr * c;
      ny = sgn * rr * s;
    };
    out.push_back(p);
  }
  // Every edge's part inside the support, t in [0, 1] along the edge.
  void polygon_pieces(const Kernel& K, std::vector<Piece>& out) const {
    const R delta = K.delta;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const auto P = v[i];
      const auto Q = v[(i + 1) % v.size()];
      const auto ts = edge_circle(P, Q, delta);
      if (ts.empty()) continue;
      Piece p;
      p.a = std::max(R(0), ts[0]);
      p.b = std::min(R(1), ts[1]);
      if (!(p.b > p.a)) continue;
      const R dx = Q[0] - P[0], dy = Q[1] - P[1];
      if (K.odd_powers())
        p.splits.push_back(-(P[0] * dx + P[1] * dy) / (dx * dx + dy * dy));  // foot
      if (K.inner_circle())
        for (const R& t : edge_circle(P, Q, K.h)) p.splits.push_back(t);
      p.at = [P, dx, dy](const R& t, R& xi, R& eta, R& nx, R& ny) {
        xi = P[0] + t * dx;
        eta = P[1] + t * dy;
        nx = dy;  // counter-clockwise: outward normal = direction turned clockwise
        ny = -dx;
      };
      out.push_back(p);
    }
  }
  // The stretches of the wave between its crossings with the support circle that lie inside it.
  void wave_pieces(const Kernel& K, std::vector<Piece>& out) const {
    const R delta = K.delta;
    const auto roots = wave_roots(delta);
    const auto cuts = sorted_inside(roots, -delta, delta);
    std::vector<R> splits;
    if (K.odd_powers()) splits.push_back(R(0));
    if (K.inner_circle())
      for (const R& t : wave_roots(K.h)) splits.push_back(t);
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      const R m = (cuts[i] + cuts[i + 1]) / 2;
      const R e = wave_eta(m);
      if (!(e * e + m * m < delta * delta)) continue;  // this stretch lies outside the support
      Piece p;
      p.a = cuts[i];
      p.b = cuts[i + 1];
      p.splits = splits;
      p.at = [g = *this](const R& t, R& xi, R& eta, R& nx, R& ny) {
        xi = t;
        eta = g.wave_eta(t);
        nx = -g.wave_slope(t);  // n dS = (-y', 1) dx
        ny = 1;
      };
      out.push_back(p);
    }
  }
};

// The wave's lower offset curve c_delta(t) = s(t) - delta n(t) (s(t) = (t, eta_s(t)) the surface
// point, n = (-y', 1)/w its upward normal, w = sqrt(1 + y'^2)), relative to x: the points x* whose
// support circle is tangent to the surface, where Gamma(x*) is not smooth (the C forms).
//   X(t) = t + delta y'/w,  Y(t) = eta_s(t) - delta/w,  X' = 1 + delta y''/w^3,  Y' = y' X'.
// Below sharp crests (delta A k^2 > 1) X' changes sign: two cusps (X' = 0) and a swallowtail
// crossing itself on the crest's vertical (the sine is even about it). Roots by bound_roots, with
// rigorous bounds from a_n = |A| k^n >= |y^(n)|:
//   cusps, f = w^3 + delta y'' (the sign of X'): |f''| <= 3 a1^2 a2^2 + 3 wmax (a2^2 + a1 a3) +
//   delta a4; X(t) = xi: |X''| = delta |y'''/w^3 - 3 y' y''^2/w^5| <= delta (a3 + 3 a1 a2^2); X^2 +
//   Y^2 = delta^2: |g''| = 2 |X'^2 + X X'' + Y'^2 + Y Y''|, Y'' = y'' X' + y' X''.
// Offset points with |X| <= delta come from |t| <= delta (1 + a1) (|X - t| <= delta a1).
struct WaveOffset {
  Geometry G;
  R delta, a1, a2, a3, a4, T;
  WaveOffset(const Geometry& g, const R& d) : G(g), delta(d) {
    a1 = abs(G.A) * G.k;
    a2 = a1 * G.k;
    a3 = a2 * G.k;
    a4 = a3 * G.k;
    T = delta * (1 + a1) * R(1.01);
  }
  R y2(const R& t) const { return -G.A * G.k * G.k * sin(G.k * (G.x0 + t) + G.phi); }
  R y3(const R& t) const { return -G.A * G.k * G.k * G.k * cos(G.k * (G.x0 + t) + G.phi); }
  void at(const R& t, R& X, R& Y, R& Xp) const {
    const R y1 = G.wave_slope(t), w = sqrt(1 + y1 * y1);
    X = t + delta * y1 / w;
    Y = G.wave_eta(t) - delta / w;
    Xp = 1 + delta * y2(t) / (w * w * w);
  }
  R X(const R& t) const {
    R x, y, xp;
    at(t, x, y, xp);
    return x;
  }
  // xi of the cusps (X' = 0)
  std::vector<R> cusps() const {
    const R wmax = sqrt(1 + a1 * a1);
    const R M = 3 * a1 * a1 * a2 * a2 + 3 * wmax * (a2 * a2 + a1 * a3) + delta * a4;
    auto f = [&](const R& t) {
      const R y1 = G.wave_slope(t), w = sqrt(1 + y1 * y1);
      return w * w * w + delta * y2(t);
    };
    auto fp = [&](const R& t) {
      const R y1 = G.wave_slope(t), w = sqrt(1 + y1 * y1);
      return 3 * w * y1 * y2(t) + delta * y3(t);
    };
    std::vector<R> out;
    for (const R& t : bound_roots(f, fp, M, -T, T, delta)) out.push_back(X(t));
    return out;
  }
  // xi of the crests' verticals (k (x0 + xi) + phi = pi/2 + 2 pi n) in (-delta, delta)
  std::vector<R> crests() const {
    std::vector<R> out;
    const R base = (kPi / 2 - G.phi) / G.k - G.x0, period = 2 * kPi / G.k;
    const long n0 = static_cast<long>(floor((-delta - base) / period));
    for (long n = n0; base + n * period < delta; ++n) {
      const R xi = base + n * period;
      if (xi > -delta) out.push_back(xi);
    }
    return out;
  }
  // xi where the offset curve crosses the support circle of x
  std::vector<R> circle_crossings() const {
    const R b1 = 1 + delta * a2, b2 = delta * (a3 + 3 * a1 * a2 * a2);
    const R Xmax = T + delta * a1, Ymax = abs(G.A) + abs(G.y0) + delta;
    const R M = 2 * (b1 * b1 + Xmax * b2 + a1 * a1 * b1 * b1 + Ymax * (a2 * b1 + a1 * b2));
    auto g = [&](const R& t) {
      R x, y, xp;
      at(t, x, y, xp);
      return x * x + y * y - delta * delta;
    };
    auto gp = [&](const R& t) {
      R x, y, xp;
      at(t, x, y, xp);
      return 2 * xp * (x + y * G.wave_slope(t));
    };
    std::vector<R> out;
    for (const R& t : bound_roots(g, gp, M, -T, T, delta)) out.push_back(X(t));
    return out;
  }
  // eta of the offset curve's points on the vertical line xi (one, or three under a swallowtail)
  void etas(const R& xi, std::vector<R>& out) const {
    const R M = delta * (a3 + 3 * a1 * a2 * a2);
    auto g = [&](const R& t) { return X(t) - xi; };
    auto gp = [&](const R& t) {
      R x, y, xp;
      at(t, x, y, xp);
      return xp;
    };
    for (const R& t : bound_roots(g, gp, M, -T, T, delta)) {
      R x, y, xp;
      at(t, x, y, xp);
      out.push_back(y);
    }
  }
};

// The loci inside a polygon where Gamma(x*) is not smooth (the C forms of a polygon), relative to
// x: x*'s support circle tangent to a side inside its extent, i.e. x* on that side moved by delta
// along its normal (inward: the corners' offsets; outward: where another part of a non-convex
// polygon faces the side), or passing through a vertex (x* on the circle of radius delta about
// it). Only the loci within delta of x are kept. Along a locus Gamma(x*) changes by
// (distance)^{5/2} (a cap of the support beyond a side) or a higher power (a vertex crossing the
// circle), so the nested integrals need splits on them: outer (xi) splits at their ends, the
// circles' extreme abscissae, and every crossing of two curves among the loci, the sides and the
// support circle of x, as far as it lies in the support and in the (closed) fluid; inner splits at
// their points on each chord (etas).
struct PolygonLoci {
  using P2 = std::array<R, 2>;
  struct Seg {
    P2 a, b;
  };
  R delta;
  std::vector<P2> v;  // the polygon's vertices
  std::vector<Seg> segs;
  std::vector<P2> centres;  // the vertex circles' centres (radius delta)

  // squared distance of the point p from the segment [a, b]
  static R seg_dist2(const P2& a, const P2& b, const P2& p) {
    const R dx = b[0] - a[0], dy = b[1] - a[1], px = p[0] - a[0], py = p[1] - a[1];
    const R l2 = dx * dx + dy * dy;
    R t = l2 > 0 ? R((px * dx + py * dy) / l2) : R(0);
    t = t < 0 ? R(0) : (t > 1 ? R(1) : t);
    const R ex = px - t * dx, ey = py - t * dy;
    return ex * ex + ey * ey;
  }

  PolygonLoci(const Geometry& g, const R& d) : delta(d), v(g.v) {
    const std::size_t n = v.size();
    const P2 o{R(0), R(0)};
    for (std::size_t i = 0; i < n; ++i) {
      const P2& P = v[i];
      const P2& Q = v[(i + 1) % n];
      const R dx = Q[0] - P[0], dy = Q[1] - P[1], len = sqrt(dx * dx + dy * dy);
      const R nx = -dy / len * delta,
              ny = dx / len * delta;  // inward normal x delta (counter-clockwise)
      for (const int sg : {1, -1}) {
        const Seg sgm{{P[0] + sg * nx, P[1] + sg * ny}, {Q[0] + sg * nx, Q[1] + sg * ny}};
        if (seg_dist2(sgm.a, sgm.b, o) <= delta * delta * (1 + R("1e-20"))) segs.push_back(sgm);
      }
      const R r2 = P[0] * P[0] + P[1] * P[1];
      if (r2 > 0 && r2 <= 4 * delta * delta * (1 + R("1e-20"))) centres.push_back(P);
    }
  }

  // p in the closed polygon (crossing number, or within 1e-25 delta of a side)
  bool in_fluid(const P2& p) const {
    bool in = false;
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i) {
      const P2& P = v[i];
      const P2& Q = v[(i + 1) % n];
      if ((P[1] > p[1]) != (Q[1] > p[1]) &&
          p[0] < P[0] + (p[1] - P[1]) * (Q[0] - P[0]) / (Q[1] - P[1]))
        in = !in;
    }
    if (in) return true;
    const R tol2 = R("1e-50") * delta * delta;
    for (std::size_t i = 0; i < n; ++i)
      if (seg_dist2(v[i], v[(i + 1) % n], p) <= tol2) return true;
    return false;
  }
  // the points of [a, b] on the circle of radius delta about c
  void seg_circle(const P2& a, const P2& b, const P2& c, std::vector<P2>& out) const {
    for (const R& t :
         Geometry::edge_circle({a[0] - c[0], a[1] - c[1]}, {b[0] - c[0], b[1] - c[1]}, delta))
      if (t >= 0 && t <= 1) out.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
  }
  static void seg_seg(const P2& a, const P2& b, const P2& c, const P2& d, std::vector<P2>& out) {
    const R ux = b[0] - a[0], uy = b[1] - a[1], vx = d[0] - c[0], vy = d[1] - c[1];
    const R den = ux * vy - uy * vx;
    if (den == 0) return;  // parallel (no locus is collinear with a side in the cases here)
    const R wx = c[0] - a[0], wy = c[1] - a[1];
    const R t = (wx * vy - wy * vx) / den, u = (wx * uy - wy * ux) / den;
    if (t >= 0 && t <= 1 && u >= 0 && u <= 1) out.push_back({a[0] + t * ux, a[1] + t * uy});
  }
  // two circles of radius delta about c1 and c2: delta^2 - d^2/4 factored
  void circle_circle(const P2& c1, const P2& c2, std::vector<P2>& out) const {
    const R dx = c2[0] - c1[0], dy = c2[1] - c1[1], dd = sqrt(dx * dx + dy * dy);
    if (!(dd > 0) || dd > 2 * delta) return;
    const R hl = sqrt((delta - dd / 2) * (delta + dd / 2)) / dd;
    const R mx = (c1[0] + c2[0]) / 2, my = (c1[1] + c2[1]) / 2;
    out.push_back({mx - hl * dy, my + hl * dx});
    out.push_back({mx + hl * dy, my - hl * dx});
  }

  std::vector<R> outer_splits() const {
    std::vector<P2> pts;
    const P2 o{R(0), R(0)};
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < segs.size(); ++i) {
      const Seg& s = segs[i];
      pts.push_back(s.a);
      pts.push_back(s.b);
      seg_circle(s.a, s.b, o, pts);
      for (std::size_t j = 0; j < n; ++j) seg_seg(s.a, s.b, v[j], v[(j + 1) % n], pts);
      for (std::size_t j = i + 1; j < segs.size(); ++j)
        seg_seg(s.a, s.b, segs[j].a, segs[j].b, pts);
      for (const P2& c : centres) seg_circle(s.a, s.b, c, pts);
    }
    for (std::size_t i = 0; i < centres.size(); ++i) {
      const P2& c = centres[i];
      pts.push_back({c[0] - delta, c[1]});
      pts.push_back({c[0] + delta, c[1]});
      circle_circle(o, c, pts);
      for (std::size_t j = 0; j < n; ++j) seg_circle(v[j], v[(j + 1) % n], c, pts);
      for (std::size_t j = i + 1; j < centres.size(); ++j) circle_circle(c, centres[j], pts);
    }
    std::vector<R> out;
    for (const P2& p : pts)
      if (p[0] * p[0] + p[1] * p[1] <= delta * delta * (1 + R("1e-24")) && in_fluid(p))
        out.push_back(p[0]);
    return out;
  }
  // eta of the loci's points on the vertical line xi, and of the circles' centre rows, where a
  // chord just outside a circle passes closest to it (Gamma(x*) nearly singular there: the
  // centre-row split of Setup::add_kink_circle)
  void etas(const R& xi, std::vector<R>& out) const {
    for (const Seg& s : segs)
      if ((s.a[0] < xi && xi < s.b[0]) || (s.b[0] < xi && xi < s.a[0]))
        out.push_back(s.a[1] + (xi - s.a[0]) * (s.b[1] - s.a[1]) / (s.b[0] - s.a[0]));
    for (const P2& c : centres) {
      out.push_back(c[1]);
      const R u = xi - c[0];
      if (abs(u) < delta) {
        const R w = sqrt((delta - u) * (delta + u));
        out.push_back(c[1] - w);
        out.push_back(c[1] + w);
      }
    }
  }
};

// Everything the integrals at one point need.
struct Setup {
  Kernel K;
  Geometry G;
  R x0, y0;
  std::vector<R> outer;  // outer (xi) break points, from -delta to delta
  std::vector<Piece> pieces;
  R tol_outer = g_tol.outer, tol_inner = g_tol.inner;  // volume()'s tanh-sinh tolerances

  Setup(const KernelDef& kd, const SurfaceDef& sd, double px, double py)
      : K(Kernel::make(kd.type, kd.h, kd.b)), G(sd, px, py), x0(px), y0(py) {
    std::vector<R> pts = G.structure();
    auto add = [&](const std::vector<R>& more) { pts.insert(pts.end(), more.begin(), more.end()); };
    add(G.crossings(K.delta));
    if (K.odd_powers()) pts.push_back(R(0));  // kernel centre
    if (K.inner_circle()) {                   // the q = 1 circle
      pts.push_back(-K.h);
      pts.push_back(K.h);
      add(G.crossings(K.h));
    }
    outer = sorted_inside(pts, -K.delta, K.delta);
    pieces = G.pieces(K);
  }

  // A circle concentric with the disc, radius rk, where the integrand is not smooth (the C forms:
  // Gamma(x*) reaches 1 at depth delta, |x* - c| = R - delta): outer splits at its extreme
  // abscissae and its crossings with the support circle, inner splits where it crosses the chord.
  // row: also an inner split at the circle's centre row eta = cy on every chord, where a chord just
  // outside the circle passes closest to it: there Gamma(x*) ~ (dist + eta^2/2rk)^{5/2} is nearly
  // singular, and unsplit the inner tanh-sinh runs to its last level at the outer nodes next to
  // the circle's extreme abscissae (a drop smaller than the support). The R >= delta drops of
  // group bench are written without it.
  R kink = -1;
  bool kink_row = false;
  void add_kink_circle(const R& rk, bool row = false) {
    kink = rk;
    kink_row = row;
    std::vector<R> pts(outer.begin(), outer.end());
    pts.push_back(G.cx - rk);
    pts.push_back(G.cx + rk);
    const R t = G.disc_half_angle(K.delta, rk);
    if (t >= 0 && t <= kPi) {
      pts.push_back(G.cx + rk * cos(G.theta_x - t));
      pts.push_back(G.cx + rk * cos(G.theta_x + t));
    }
    outer = sorted_inside(pts, -K.delta, K.delta);
  }

  // The wave's offset curve (the C forms: Gamma(x*) is not smooth there; WaveOffset): outer
  // splits at its cusps, at the crests' verticals (the swallowtail's self-crossing) and where it
  // crosses the support circle; inner splits at its points on the chord.
  std::shared_ptr<const WaveOffset> offset;
  void add_wave_offset() {
    offset = std::make_shared<const WaveOffset>(G, K.delta);
    std::vector<R> pts(outer.begin(), outer.end());
    for (const auto& more : {offset->cusps(), offset->crests(), offset->circle_crossings()})
      pts.insert(pts.end(), more.begin(), more.end());
    outer = sorted_inside(pts, -K.delta, K.delta);
  }

  // A polygon's loci (the C forms: Gamma(x*) is not smooth there; PolygonLoci).
  std::shared_ptr<const PolygonLoci> loci;
  void add_polygon_loci() {
    loci = std::make_shared<const PolygonLoci>(G, K.delta);
    std::vector<R> pts(outer.begin(), outer.end());
    const auto more = loci->outer_splits();
    pts.insert(pts.end(), more.begin(), more.end());
    outer = sorted_inside(pts, -K.delta, K.delta);
  }

  std::vector<R> inner_splits(const R& xi) const {
    std::vector<R> s;
    if (offset) offset->etas(xi, s);
    if (loci) loci->etas(xi, s);
    if (kink > 0 && abs(xi - G.cx) < kink) {
      const R u = xi - G.cx, c = sqrt((kink - u) * (kink + u));
      s.push_back(G.cy - c);
      s.push_back(G.cy + c);
    }
    if (kink > 0 && kink_row) s.push_back(G.cy);
    if (K.odd_powers()) s.push_back(R(0));
    if (K.inner_circle() && abs(xi) < K.h) {
      const R c = sqrt((K.h - xi) * (K.h + xi));
      s.push_back(-c);
      s.push_back(c);
    }
    return s;
  }

  // ∫_{Omega_*} f(xi, eta, s) dV*, s = delta^2 - xi^2 - eta^2.  Error: per outer piece, the outer
  // estimate + piece length x the largest inner estimate (sum over the strip's intervals).
  template <class F>
  Res volume(F&& f) const {
    Quads& q = quads();
    const R& delta = K.delta;
    const R tiny = R("1e-28") * delta;  // pieces narrower than this: see ts_piece
    Res total;
    std::vector<Iv> ivs;
    for (std::size_t i = 0; i + 1 < outer.size(); ++i) {
      const R a_o = outer[i], b_o = outer[i + 1];
      R max_inner = 0;
      auto F_xi = [&](const R& xi, const R& c) -> R {
        // Y^2 = (delta - xi)(delta + xi) with both factors from the distance c to the nearer piece
        // end (exact at the ends +-delta, and smooth at the rounding level on any piece)
        const R dm = c > 0 ? R((delta - b_o) + c) : R((delta - a_o) + c);  // delta - xi
        const R dp = c > 0 ? R((delta + b_o) - c) : R((delta + a_o) - c);  // delta + xi
        const R Y2 = dm * dp;
        if (!(Y2 > 0)) return R(0);
        const R Y = sqrt(Y2);
        ivs.clear();
        G.section(xi, Y, ivs);
        const auto splits = inner_splits(xi);
        R sum = 0, err = 0;
        for (const Iv& iv : ivs) {
          auto g = [&](const R& eta, const R& ce, const R& a, const R& b) -> R {
            // delta^2 - r^2 = (Y - eta)(Y + eta), both factors from the distance ce to the nearer
            // piece end (exact at the circle ends -Y, Y)
            const R ym = ce > 0 ? R((Y - b) + ce) : R((Y - a) + ce);  // Y - eta
            const R yp = ce > 0 ? R((Y + b) - ce) : R((Y + a) - ce);  // Y + eta
            return f(xi, eta, ym * yp);
          };
          const Res in = integrate_pieces(q.inner, g, iv.lo, iv.hi, splits, tol_inner, tiny);
          sum += in.val;
          err += in.err;
        }
        if (err > max_inner) max_inner = err;
        return sum;
      };
      long n = 0;
      const double t0 = g_debug ? now_s() : 0;
      const Res piece = ts_piece(
          q.outer,
          [&](const R& xi, const R& c) {
            ++n;
            return F_xi(xi, c);
          },
          a_o, b_o, tol_outer, tiny);
      if (g_debug)
        std::fprintf(stderr,
                     "  outer [%s, %s]: %ld nodes, err %s, l1 %s, max inner err %s, %.2f s\n",
                     fmt(a_o, "%.8Qg").c_str(), fmt(b_o, "%.8Qg").c_str(), n,
                     fmt(piece.err, "%.2Qe").c_str(), fmt(piece.l1, "%.2Qe").c_str(),
                     fmt(max_inner, "%.2Qe").c_str(), now_s() - t0);
      total.val += piece.val;
      total.err += piece.err + (b_o - a_o) * max_inner;
      total.l1 += piece.l1;
    }
    return total;
  }

  // ∫_{∂Omega ∩ B} f(xi, eta, nx, ny, s) with (nx, ny) = n* dS/dt.
  template <class F>
  Res surface(F&& f) const {
    Quads& q = quads();
    const R d2 = K.delta * K.delta;
    Res total;
    for (const Piece& p : pieces) {
      auto g = [&](const R& t, const R&, const R&, const R&) -> R {
        R xi, eta, nx, ny;
        p.at(t, xi, eta, nx, ny);
        return f(xi, eta, nx, ny, d2 - xi * xi - eta * eta);
      };
      total = total + integrate_pieces(q.inner, g, p.a, p.b, p.splits, g_tol.inner, R(0));
    }
    return total;
  }

  R r2(const R& xi, const R& eta) const { return xi * xi + eta * eta; }
  R W(const R& xi, const R& eta, const R& s) const { return K.W(r2(xi, eta), s); }
  R G_(const R& xi, const R& eta, const R& s) const { return K.G(r2(xi, eta), s); }
};

// ------------------------------------------------------------------------------------------
// Gamma(x*) of a drop (fluid inside a disc of radius R >= delta), for the C forms
// ------------------------------------------------------------------------------------------
// By rotational symmetry Gamma(x*) depends on the depth D = R - |x* - c| only; it is 1 for
// D >= delta (the support lies inside the drop). Below, by the radial integral over the circles of
// radius r about x*:
//   1 - Gamma(D) = ∫_D^delta r W(r) omega(r) dr,
// omega(r) the angle of that circle outside the drop: with rho = |x* - c| = R - D, the circle
// point at angle theta from the outward direction lies outside iff cos theta > (R^2 - rho^2 - r^2)/
// (2 rho r) = 1 - w, w = (r - D)(r + rho + R)/(2 rho r) (factored: no cancellation as r -> D), so
// omega = 2 acos(1 - w) = 4 asin(sqrt(w/2)); a 1-D tanh-sinh in float128 (r - D and delta - r from
// the endpoint complements). The nested C-form integrals need it at ~10^6 nodes, so it is
// interpolated: 1 - Gamma = t^5 x (analytic in t^2) in t = sqrt(delta - D) (the support circle
// tangent to the drop's at D = delta; nothing happens at D = 0, where Gamma is the convolution of
// an analytic kernel with a smooth domain), a Chebyshev series of n_terms terms in t on
// [0, sqrt(delta)], its nearest singularity t^2 = 2 delta (tangency from outside). Checked when
// built: against the direct integral at n_check other depths (the table's error bound is twice the
// largest difference plus the direct estimates), and, when the group is written, against the 2-D
// strip Gamma (Setup::volume, an independent algorithm) at every point of a c_forms case (the
// header's "gamma_star check").
//
// A drop smaller than the support (R < delta) has no depth at which Gamma = 1; Gamma(x*) is a
// function of rho = |x* - c| in [0, R], by the same radial integral written for the inside:
//   Gamma(rho) = pi C [h^2 (1 - e^{-D^2/h^2}) - e^{-b^2} D^2]
//                + ∫_D^{min(R + rho, delta)} r W(r) omega_in(r) dr,
// the first term the full circles r < D = R - rho (closed form), omega_in = 2 pi - omega =
// 4 asin sqrt(q_in), q_in = 1 - w/2 = (R + rho - r)(r + D)/(4 rho r) (factored: no cancellation
// as r -> R + rho, where the circle about x* leaves the drop; near r = D, 2 pi - 4 asin sqrt(w/2)).
// Where x*'s support holds the whole drop (R + rho <= delta, i.e. rho <= rho_k = delta - R),
// Gamma = ∫_drop W(x* - y) dy with the Gaussian's analytic continuation beyond delta never
// reached: an entire function of x*; past rho_k the drop pokes out of the support circle
// (internally tangent at rho_k) and Gamma loses (rho - rho_k)^{5/2} x analytic. So two Chebyshev
// series: in rho on [0, min(rho_k, R)] and, when rho_k < R, in s = sqrt(rho - rho_k) on
// [0, sqrt(R - rho_k)] (analytic in s), each of n_terms terms at its Chebyshev nodes from the
// direct integral and checked against it at n_check midpoints of an equispaced grid of its
// variable (the same bound as above). The nested integrals get the kink circle rho = rho_k
// (add_kink_circle) when 0 < rho_k < R.
struct ChebyshevFit {  // a Chebyshev series on [lo, hi] from values at the first-kind nodes
  R lo = 0, hi = 1;
  std::vector<R> coef;
  template <class F>
  void fit(F&& f, const R& a, const R& b, int n) {
    lo = a;
    hi = b;
    std::vector<R> v(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) v[std::size_t(i)] = f(node(i, n));
    coef = chebyshev_coefficients(v);
  }
  R node(int i, int n) const { return lo + (hi - lo) * (1 + chebyshev_node(i, n)) / 2; }
  R operator()(const R& t) const { return chebyshev_sum(coef, (2 * t - lo - hi) / (hi - lo)); }
};

struct DiscGammaStar {
  static constexpr int n_terms = 96, n_check = 41;
  const Kernel& K;
  R cx, cy, rad, tmax;  // the centre relative to the point x, the radius, sqrt(delta)
  std::vector<R> coef;
  R max_err = 0, check_diff = 0, min_gamma = 1;  // the table's bound, its check, Gamma at D = 0
  // R < delta: Gamma(rho) from `inner` on [0, min(rho_k, R)] and `outer` in sqrt(rho - rho_k)
  bool small = false;
  R rho_k = -1;
  ChebyshevFit inner, outer;

  DiscGammaStar(const Kernel& k, const Geometry& g)
      : K(k), cx(g.cx), cy(g.cy), rad(g.rad), tmax(sqrt(k.delta)) {
    tanh_sinh<R> quad(g_tol.max_levels, g_tol.min_complement);
    if (rad < K.delta) {
      build_small(quad);
      return;
    }
    std::vector<R> f(n_terms);
    R direct_err = 0;
    for (int i = 0; i < n_terms; ++i) {  // Chebyshev nodes of the first kind in t
      const R t = tmax * (1 + chebyshev_node(i, n_terms)) / 2;
      const auto [v, e] = complement(quad, K.delta - t * t);
      f[std::size_t(i)] = v;
      direct_err = std::max(direct_err, e);
    }
    coef = chebyshev_coefficients(f);
    for (int i = 0; i < n_check; ++i) {  // other depths: the midpoints of an equispaced t grid
      const R t = tmax * (i + R(0.5)) / n_check;
      const auto [v, e] = complement(quad, K.delta - t * t);
      check_diff = std::max(check_diff, R(abs(series(t) - v)));
      direct_err = std::max(direct_err, e);
    }
    max_err = 2 * check_diff + direct_err;
    min_gamma = 1 - series(tmax);
  }

  // {1 - Gamma, error estimate} at depth D in [0, delta) by the radial integral
  std::pair<R, R> complement(tanh_sinh<R>& quad, const R& D) const {
    const R delta = K.delta, rho = rad - D;
    auto f = [&](const R& r, const R& c) -> R {
      const R rmD = c < 0 ? R(-c) : R((delta - D) - c);  // r - D
      const R dmr = c > 0 ? c : R((delta - D) + c);      // delta - r
      const R w = rmD * (r + rho + rad) / (2 * rho * r);
      const R half = w / 2 < 1 ? R(w / 2) : R(1);
      return r * K.W(r * r, dmr * (delta + r)) * 4 * asin(sqrt(half));
    };
    R err = 0, l1 = 0;
    const R v = ts_integrate(quad, f, D, delta, g_tol.inner, &err, &l1);
    return {v, err + 4 * std::numeric_limits<R>::epsilon() * abs(v)};
  }
  // the Chebyshev series at t
  R series(const R& t) const { return chebyshev_sum(coef, 2 * t / tmax - 1); }
  // the depth of x* = x + (xi, eta) (< 0: outside the drop)
  R depth(const R& xi, const R& eta) const {
    const R u = xi - cx, v = eta - cy;
    return rad - sqrt(u * u + v * v);
  }
  // R < delta: the two series, checked against gamma_small at n_check points each
  void build_small(tanh_sinh<R>& quad) {
    small = true;
    rho_k = K.delta - rad;
    R direct_err = 0;
    auto gam = [&](const R& rho) {
      const auto [v, e] = gamma_small(quad, rho);
      direct_err = std::max(direct_err, e);
      min_gamma = std::min(min_gamma, v);
      return v;
    };
    const R a_end = rho_k < rad ? rho_k : rad;
    inner.fit(gam, R(0), a_end, n_terms);
    for (int i = 0; i < n_check; ++i) {
      const R rho = a_end * (i + R(0.5)) / n_check;
      check_diff = std::max(check_diff, R(abs(inner(rho) - gam(rho))));
    }
    if (rho_k < rad) {
      auto gs = [&](const R& t) { return gam(rho_k + t * t); };
      const R smax = sqrt(rad - rho_k);
      outer.fit(gs, R(0), smax, n_terms);
      for (int i = 0; i < n_check; ++i) {
        const R t = smax * (i + R(0.5)) / n_check;
        check_diff = std::max(check_diff, R(abs(outer(t) - gs(t))));
      }
    }
    min_gamma = std::min(min_gamma, gam(rad));  // the surface (Gamma decreases outwards)
    max_err = 2 * check_diff + direct_err;
  }
  // {Gamma, error estimate} at rho = |x* - c| in [0, R] of a drop with R < delta (see above)
  std::pair<R, R> gamma_small(tanh_sinh<R>& quad, const R& rho) const {
    const R delta = K.delta, D = rad - rho;
    R v = kPi * K.C * (-K.h2 * expm1(-D * D / K.h2) - K.eb2 * D * D);  // the circles r < D
    R err = 4 * std::numeric_limits<R>::epsilon() * abs(v);
    if (rho > 0) {
      const R top = rad + rho < delta ? R(rad + rho) : delta;
      auto f = [&](const R& r, const R& c) -> R {
        const R rmD = c < 0 ? R(-c) : R((top - D) - c);  // r - D
        const R tmr = c > 0 ? c : R((top - D) + c);      // top - r
        // the fractions of the circle inside and outside the drop, both factored (they add to 1):
        // the smaller one goes into asin, so that neither end loses digits
        const R q_in = ((rad + rho - top) + tmr) * (r + D) / (4 * rho * r);
        const R q_out = rmD * (r + rho + rad) / (4 * rho * r);
        const R angle =
            q_in <= q_out ? R(4 * asin(sqrt(q_in))) : R(2 * kPi - 4 * asin(sqrt(q_out)));
        return r * K.W(r * r, ((delta - top) + tmr) * (delta + r)) * angle;
      };
      R e = 0, l1 = 0;
      v += ts_integrate(quad, f, D, top, g_tol.inner, &e, &l1);
      err += e + 4 * std::numeric_limits<R>::epsilon() * l1;
    }
    return {v, err};
  }
  // Gamma at x* = x + (xi, eta) in the drop (a node; depth < 0 only by rounding)
  R at(const R& xi, const R& eta) const {
    if (small) {
      const R u = xi - cx, w = eta - cy;
      R rho = sqrt(u * u + w * w);
      if (rho > rad) rho = rad;
      if (rho_k < rad && rho > rho_k) return outer(sqrt(rho - rho_k));
      return inner(rho);
    }
    const R D = depth(xi, eta);
    if (D >= K.delta) return R(1);
    const R t = D > 0 ? R(sqrt(K.delta - D)) : tmax;
    return 1 - series(t);
  }
};

// ------------------------------------------------------------------------------------------
// Gamma(x*) under a wave, for the C forms: vertical lines with the Gaussian's erf
// ------------------------------------------------------------------------------------------
// Gamma(x*) = 1 - ∫ dt ∫_{lo(t)}^{Y(t)} W dη over the dry part [lo, Y] = [max(eta_s(t), -Y), Y] of
// the chord t of x*'s support disc (coordinates about x*; the kernel's integral over the disc is 1
// by its normalisation), the inner integral in closed form for the Gaussian,
//   C [ e^{-t^2/h^2} (sqrt(pi) h/2) (erf(Y/h) - erf(lo/h)) - e^{-b^2} (Y - lo) ],
// erfq in float128; the outer one by tanh-sinh at tolerance `tol` between the crossings of the
// surface with x*'s support circle (Geometry::wave_roots: cannot miss one), where the chord's
// structure changes; exactly 1 when there is none and the circle's top lies below the surface.
// Each value is memoised by its node (the C forms' five integrals share their
// nodes). Error: the largest tanh-sinh estimate over the nodes plus 4 eps (max_err); min_gamma is
// the smallest value met (the error propagation of compute_c_forms). Checked, when the group is
// written, against the 2-D strip Gamma(x) (Setup::volume) at every point of a wave c_forms case.
// WaveGammaStar integrates every piece between the crossings it finds, whether or not it holds a
// dry part (a column without one is 0 before any erf, so this costs ~81 cheap nodes a piece). The
// crossings make the integrand smooth on each piece, and skipping pieces on a sample of the
// surface (the rule of the committed bench rows, --wave-legacy-pieces: no crossing and the top
// of the circle below the surface gives 1, and a piece counts as dry by its midpoint) is wrong
// wherever the surface meets the circle within rounding: at a near-tangency at the midpoint (x*
// on a crest's vertical delta below it, the circle touching the crest from below, the dry crescent
// 2.1e-8 wide about it) and at a crossing so flat that the root search misses it (x* at a cusp
// of the offset curve, where the circle osculates the surface: g ~ (t - t0)^3 lies below long
// double's rounding over ~1e-7, the bound test takes the noise for a proof, and the dry region
// 1.4e-7 beyond the flat crossing is skipped). Integrated, such a piece has only a high-order
// kink where the dry part is thinner than the rounding.
bool g_wave_legacy_pieces = false;

struct WaveGammaStar {
  const Kernel& K;
  Geometry G;
  R tol;
  long double tol_ld;
  mutable R max_err = 0, min_gamma = 1, spot_diff = 0, legacy_spot_diff = 0;
  mutable long spots = 0;
  R check_diff = 0;  // (the drop's table check; none here)
  struct Key {
    R xi, eta;
    bool operator==(const Key& o) const { return xi == o.xi && eta == o.eta; }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      unsigned long long w[4];
      std::memcpy(w, &k.xi.backend().value(), 16);
      std::memcpy(w + 2, &k.eta.backend().value(), 16);
      return std::hash<unsigned long long>()(w[0] ^ (w[1] * 0x9E3779B97F4A7C15ull) ^
                                             (w[2] * 0xC2B2AE3D27D4EB4Full) ^
                                             (w[3] * 0x165667B19E3779F9ull));
    }
  };
  mutable std::unordered_map<Key, R, Hash> memo;

  WaveGammaStar(const Kernel& k, const Geometry& g, const R& t, long double t_ld)
      : K(k), G(g), tol(t), tol_ld(t_ld) {}

  // Gamma at x* = x + (xi, eta): long double, every 256th new node also in float128 (spot check)
  R at(const R& xi, const R& eta) const {
    const auto it = memo.find({xi, eta});
    if (it != memo.end()) return it->second;
    const long double X = (G.x0 + xi).convert_to<long double>(),
                      Y = (G.y0 + eta).convert_to<long double>();
    const auto [g, e] = at_ld(X, Y);
    max_err = std::max(max_err, R(e));
    min_gamma = std::min(min_gamma, R(g));
    if (memo.size() % 256 == 0) {
      const R g128 = at_f128(xi, eta);
      spot_diff = std::max(spot_diff, R(abs(g128 - R(g))));
      // the committed bench rows' rule at the same node (--wave-legacy-pieces), for the record
      const long double g_legacy = g_wave_legacy_pieces ? g : at_ld(X, Y, true).first;
      legacy_spot_diff = std::max(legacy_spot_diff, R(abs(g128 - R(g_legacy))));
      if (abs(g128 - R(g)) > R("1e-14") ||
          abs(g128 - R(g_legacy)) > R("1e-14"))  // the node, for --wave-probe
        std::fprintf(stderr,
                     "spot outlier: x0 %s y0 %s xi %s eta %s ld %.21Le (est %.2Le) legacy %.21Le "
                     "f128 %s node %zu\n",
                     fmt(G.x0, "%.17Qg").c_str(), fmt(G.y0, "%.17Qg").c_str(),
                     fmt(xi, "%.36Qe").c_str(), fmt(eta, "%.36Qe").c_str(), g, e, g_legacy,
                     fmt(g128, "%.34Qe").c_str(), memo.size());
      ++spots;
    }
    memo.emplace(Key{xi, eta}, R(g));
    return R(g);
  }

  // {Gamma, estimate} at the absolute point (X, Y) in long double (the float128 algorithm of
  // at_f128 with the same steps; tolerance tol_ld, eps 1.1e-19)
  std::pair<long double, long double> at_ld(long double X, long double Y,
                                            bool legacy = g_wave_legacy_pieces) const {
    using L = long double;
    static thread_local tanh_sinh<L> quad(10, 1e-18L);
    const L A = G.A.convert_to<L>(), k = G.k.convert_to<L>(), phi = G.phi.convert_to<L>();
    const L delta = K.delta.convert_to<L>(), h = K.h.convert_to<L>(), h2 = h * h;
    const L C = K.C.convert_to<L>(), eb2 = K.eb2.convert_to<L>();
    const L half_root_pi_h = std::sqrt(std::numbers::pi_v<L>) * h / 2;
    auto eta_s = [&](L t) { return A * std::sin(k * (X + t) + phi) - Y; };
    auto slope = [&](L t) { return A * k * std::cos(k * (X + t) + phi); };
    auto g = [&](L t) {
      const L e = eta_s(t);
      return e * e + (t - delta) * (t + delta);
    };
    auto gp = [&](L t) { return 2 * eta_s(t) * slope(t) + 2 * t; };
    const L M = 2 * (A * A * k * k + (std::abs(A) + std::abs(Y)) * std::abs(A) * k * k +
                     1);  // as wave_roots
    const auto roots = bound_roots_t<L>(g, gp, M, -delta, delta, delta, 62, 1e-15L);
    if (g_probe) {
      std::fprintf(stderr, "  at_ld: X %.21Le Y %.21Le, %zu roots:", X, Y, roots.size());
      for (L r : roots) std::fprintf(stderr, " %.21Le (g %.3Le)", r, g(r));
      std::fprintf(stderr, "\n");
    }
    if (legacy && roots.empty() && eta_s(0) > delta) return {1.0L, 0.0L};
    std::vector<L> cuts{-delta};
    for (L r : roots)
      if (r > cuts.back() && r < delta) cuts.push_back(r);
    cuts.push_back(delta);
    L above = 0, err = 0;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      const L a = cuts[i], b = cuts[i + 1], m = (a + b) / 2;
      if (legacy && !(eta_s(m) < std::sqrt((delta - m) * (delta + m)))) continue;
      auto column = [&](L t, L c) -> L {
        const L dm = c > 0 ? (delta - b) + c : (delta - a) + c;
        const L dp = c > 0 ? (delta + b) - c : (delta + a) - c;
        const L Y2 = dm * dp;
        if (!(Y2 > 0)) return 0;
        const L Yc = std::sqrt(Y2), e = eta_s(t);
        const L lo = e > -Yc ? e : -Yc;
        if (!(Yc > lo)) return 0;
        return C * (std::exp(-t * t / h2) * half_root_pi_h * (std::erf(Yc / h) - std::erf(lo / h)) -
                    eb2 * (Yc - lo));
      };
      L e = 0, l1 = 0;
      std::size_t lv = 0;
      const L piece = quad.integrate(column, a, b, tol_ld, &e, &l1, &lv);
      above += piece;
      err += e * (b - a) / 2;  // Boost 1.74 does not scale the estimate (ts_integrate)
      if (g_probe)
        std::fprintf(stderr, "  at_ld piece [%.21Le, %.21Le]: %.21Le, err %.2Le, levels %zu\n", a,
                     b, piece, e * (b - a) / 2, lv);
    }
    return {1 - above, err + 8 * std::numeric_limits<L>::epsilon()};
  }

  // Gamma at x* = x + (xi, eta) in float128
  R at_f128(const R& xi, const R& eta, bool legacy = g_wave_legacy_pieces) const {
    static thread_local tanh_sinh<R> quad(g_tol.max_levels, g_tol.min_complement);
    Geometry gs = G;  // the geometry seen from x*
    gs.x0 = G.x0 + xi;
    gs.y0 = G.y0 + eta;
    const R delta = K.delta, h = K.h, half_root_pi_h = sqrt(kPi) * h / 2;
    auto erf_ = [](const R& v) { return R(erfq(v.backend().value())); };
    const auto roots = gs.wave_roots(delta);
    if (g_probe) {
      std::fprintf(stderr, "  at_f128: %zu roots:", roots.size());
      for (const R& r : roots) std::fprintf(stderr, " %s", fmt(r, "%.30Qe").c_str());
      std::fprintf(stderr, "\n");
    }
    if (legacy && roots.empty() && gs.wave_eta(R(0)) > delta) return R(1);
    const auto cuts = sorted_inside(roots, -delta, delta);
    R above = 0, err = 0;  // the integral over the support above the surface: Gamma = 1 - above
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      const R a = cuts[i], b = cuts[i + 1];
      const R m = (a + b) / 2;
      if (legacy && !(gs.wave_eta(m) < sqrt((delta - m) * (delta + m)))) continue;
      auto column = [&](const R& t, const R& c) -> R {
        const R dm =
            c > 0 ? R((delta - b) + c) : R((delta - a) + c);  // delta - t (as in Setup::volume)
        const R dp = c > 0 ? R((delta + b) - c) : R((delta + a) - c);  // delta + t
        const R Y2 = dm * dp;
        if (!(Y2 > 0)) return R(0);
        const R Y = sqrt(Y2), e = gs.wave_eta(t);
        const R lo = e > -Y ? e : R(-Y);  // the dry part [max(eta_s, -Y), Y] of the chord
        if (!(Y > lo)) return R(0);
        return K.C * (exp(-t * t / K.h2) * half_root_pi_h * (erf_(Y / h) - erf_(lo / h)) -
                      K.eb2 * (Y - lo));
      };
      R e = 0, l1 = 0;
      const R piece = ts_integrate(quad, column, a, b, tol, &e, &l1);
      above += piece;
      err += e;
      if (g_probe)
        std::fprintf(stderr, "  at_f128 piece [%s, %s]: %s, err %s\n", fmt(a, "%.30Qe").c_str(),
                     fmt(b, "%.30Qe").c_str(), fmt(piece, "%.30Qe").c_str(),
                     fmt(e, "%.2Qe").c_str());
    }
    return 1 - above;
  }
};

// ------------------------------------------------------------------------------------------
// Gamma(x*) inside a polygon, for the C forms: vertical lines with the Gaussian's erf
// ------------------------------------------------------------------------------------------
// As WaveGammaStar: Gamma(x*) = 1 - ∫ dt ∫_dry W dη, the dry part of the chord t of x*'s support
// disc (coordinates about x*) the complement in [-Y, Y] of the fluid intervals that the
// polygon's edge crossings cut out of the vertical line (half-open rule at the vertices), each dry
// interval [lo, hi] in closed form,
//   C [ e^{-t^2/h^2} (sqrt(pi) h/2) (erf(hi/h) - erf(lo/h)) - e^{-b^2} (hi - lo) ],
// the erf difference as an erfc difference when both ends have the same sign (no cancellation
// near the support circle, where both are near +-erf(b)). The outer integral by tanh-sinh between
// the vertices' abscissae and the crossings of the sides with x*'s support circle (stable
// quadratic, so none is missed): between them the crossings are linear in t and the chord's
// structure is fixed, so the integrand is analytic inside each piece and the midpoint tells whether
// it has a dry part. Exactly 1 when no side meets the circle and no vertex lies inside it.
// Precision: long double for cost (~10^5-10^6 nodes a point; float128 is far slower), every 256th
// new node also in float128 (tolerance `tol`; the largest difference is written to the header),
// or float128 at every node (--cd-gamma-f128, the validation runs). Memoised by node, like the
// wave.
inline long double erf_t(long double v) { return std::erf(v); }
inline long double erfc_t(long double v) { return std::erfc(v); }
inline R erf_t(const R& v) { return R(erfq(v.backend().value())); }
inline R erfc_t(const R& v) { return R(erfcq(v.backend().value())); }
template <class T>
T to_t(const R& v) {
  if constexpr (std::is_same_v<T, R>)
    return v;
  else
    return v.convert_to<T>();
}
// Roots t of |P + t (Q - P)|^2 = rho^2 (Geometry::edge_circle in the type T)
template <class T>
std::vector<T> edge_circle_t(const std::array<T, 2>& P, const std::array<T, 2>& Q, const T& rho) {
  using std::sqrt;
  const T dx = Q[0] - P[0], dy = Q[1] - P[1];
  const T a = dx * dx + dy * dy, bh = P[0] * dx + P[1] * dy,
          c = P[0] * P[0] + P[1] * P[1] - rho * rho;
  const T disc = bh * bh - a * c;
  if (!(disc > 0)) return {};
  const T sq = sqrt(disc);
  const T qq = bh >= 0 ? T(-(bh + sq)) : T(-bh + sq);
  T t1 = qq / a, t2 = qq != 0 ? T(c / qq) : T(-t1);
  if (t1 > t2) std::swap(t1, t2);
  return {t1, t2};
}

struct PolygonGammaStar {
  const Kernel& K;
  std::vector<std::array<R, 2>> v;  // vertices relative to x
  R tol;
  long double tol_ld;
  bool all_f128;
  mutable R max_err = 0, min_gamma = 1, spot_diff = 0;
  mutable long spots = 0;
  R check_diff = 0;  // (the drop's table check; none here)
  mutable std::unordered_map<WaveGammaStar::Key, R, WaveGammaStar::Hash> memo;
  mutable double seconds = 0;                  // FSQ_REF_DEBUG: time in Gamma(x*)
  mutable std::array<long, 16> level_count{};  // FSQ_REF_DEBUG: tanh-sinh levels of the pieces

  PolygonGammaStar(const Kernel& k, const Geometry& g, const R& t, long double t_ld, bool f128)
      : K(k), v(g.v), tol(t), tol_ld(t_ld), all_f128(f128) {}

  R at(const R& xi, const R& eta) const {
    const auto it = memo.find({xi, eta});
    if (it != memo.end()) return it->second;
    R g;
    const double t0 = g_debug ? now_s() : 0;
    if (all_f128) {
      const auto [gv, e] = gamma_t<R>(xi, eta, tol);
      g = gv;
      max_err = std::max(max_err, e);
    } else {
      const auto [gv, e] =
          gamma_t<long double>(to_t<long double>(xi), to_t<long double>(eta), tol_ld);
      g = R(gv);
      max_err = std::max(max_err, R(e));
      if (memo.size() % 256 == 0) {
        const R g128 = gamma_t<R>(xi, eta, tol).first;
        spot_diff = std::max(spot_diff, R(abs(g128 - g)));
        ++spots;
        if (abs(g128 - g) > R("1e-14"))  // far beyond the estimates: the node
          std::fprintf(stderr, "spot outlier: xi %s eta %s long double %s float128 %s\n",
                       fmt(xi, "%.36Qe").c_str(), fmt(eta, "%.36Qe").c_str(),
                       fmt(g, "%.21Qe").c_str(), fmt(g128, "%.34Qe").c_str());
      }
    }
    min_gamma = std::min(min_gamma, g);
    memo.emplace(WaveGammaStar::Key{xi, eta}, g);
    if (g_debug) seconds += now_s() - t0;
    return g;
  }

  // {Gamma, estimate} at x* = x + (X, Y), in the type T
  template <class T>
  std::pair<T, T> gamma_t(const T& X, const T& Y, const T& tolerance) const {
    using std::abs, std::exp, std::sqrt;
    // long double: at most 8 levels. A node next to a locus sees a sliver of dry support along
    // the circle, whose closed form cancels to ~1e-16 relative, so it never meets 1e-17 of its own
    // (tiny) size: 8 levels leave it an estimate of ~1e-26, kept in max_err, where more levels
    // would only multiply the cost of the columns next to a locus.
    static thread_local tanh_sinh<T> quad(
        std::is_same_v<T, R> ? g_tol.max_levels : 8,
        std::is_same_v<T, R> ? T(g_tol.min_complement) : T(1e-18L));
    const T delta = to_t<T>(K.delta), h = to_t<T>(K.h), h2 = h * h, C = to_t<T>(K.C),
            eb2 = to_t<T>(K.eb2);
    const T half_root_pi_h = sqrt(to_t<T>(kPi)) * h / 2;
    const std::size_t n = v.size();
    std::vector<std::array<T, 2>> w(n);
    std::vector<T> cuts;
    bool touches = false;
    for (std::size_t i = 0; i < n; ++i) {
      w[i] = {to_t<T>(v[i][0]) - X, to_t<T>(v[i][1]) - Y};
      if (abs(w[i][0]) < delta) cuts.push_back(w[i][0]);
      if (w[i][0] * w[i][0] + w[i][1] * w[i][1] < delta * delta) touches = true;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const auto& P = w[i];
      const auto& Q = w[(i + 1) % n];
      for (const T& t : edge_circle_t<T>(P, Q, delta))
        if (t >= 0 && t <= 1) {
          cuts.push_back(P[0] + t * (Q[0] - P[0]));
          touches = true;
        }
    }
    if (!touches) return {T(1), T(0)};  // the support disc lies in the fluid
    std::sort(cuts.begin(), cuts.end());
    std::vector<T> pts{-delta};
    for (const T& c : cuts)
      if (c > pts.back() && c < delta) pts.push_back(c);
    pts.push_back(delta);
    std::vector<T> ys;
    // the dry part of the chord t, [-Yc, Yc]: the closed form over each interval (f), or its length
    auto dry = [&](const T& t, const T& Yc, bool length_only) -> T {
      ys.clear();
      for (std::size_t i = 0; i < n; ++i) {
        const auto& P = w[i];
        const auto& Q = w[(i + 1) % n];
        if ((P[0] <= t) != (Q[0] <= t))
          ys.push_back(P[1] + (t - P[0]) * (Q[1] - P[1]) / (Q[0] - P[0]));
      }
      std::sort(ys.begin(), ys.end());
      T sum = 0, cur = -Yc;
      const T gt = exp(-t * t / h2) * half_root_pi_h;
      auto add = [&](const T& lo, const T& hi) {
        if (!(hi > lo)) return;
        if (length_only) {
          sum += hi - lo;
          return;
        }
        const T de = lo >= 0 ? T(erfc_t(T(lo / h)) - erfc_t(T(hi / h)))
                             : (hi <= 0 ? T(erfc_t(T(-hi / h)) - erfc_t(T(-lo / h)))
                                        : T(erf_t(T(hi / h)) - erf_t(T(lo / h))));
        sum += C * (gt * de - eb2 * (hi - lo));
      };
      for (std::size_t i = 0; i + 1 < ys.size(); i += 2) {
        const T l = ys[i] > -Yc ? ys[i] : T(-Yc), u = ys[i + 1] < Yc ? ys[i + 1] : Yc;
        if (!(u > l)) continue;
        if (l > cur) add(cur, l);
        if (u > cur) cur = u;
      }
      add(cur, Yc);
      return sum;
    };
    T above = 0, err = 0;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const T a = pts[i], b = pts[i + 1], m = (a + b) / 2;
      if (!(dry(m, sqrt((delta - m) * (delta + m)), true) > 0)) continue;
      auto column = [&](const T& t, const T& c) -> T {
        const T dm =
            c > 0 ? T((delta - b) + c) : T((delta - a) + c);  // delta - t (as in Setup::volume)
        const T dp = c > 0 ? T((delta + b) - c) : T((delta + a) - c);  // delta + t
        const T Y2 = dm * dp;
        if (!(Y2 > 0)) return T(0);
        return dry(t, sqrt(Y2), false);
      };
      T e = 0, l1 = 0;
      std::size_t lv = 0;
      above += quad.integrate(column, a, b, tolerance, &e, &l1, &lv);
      err += e * (b - a) / 2;  // Boost 1.74 does not scale the estimate (ts_integrate)
      if (g_debug && !std::is_same_v<T, R>) ++level_count[std::min<std::size_t>(lv, 15)];
    }
    return {1 - above, err + 8 * std::numeric_limits<T>::epsilon()};
  }
};

// ------------------------------------------------------------------------------------------
// Quantities
// ------------------------------------------------------------------------------------------
struct Row {
  std::string fields, quantity, component;
  Res r;
};

// Field-independent quantities: Gamma (eq. 10), gradGamma volume and surface (eq. 16).
std::vector<Row> compute_geo(const Setup& S) {
  const Res gam = S.volume([&](const R& xi, const R& eta, const R& s) { return S.W(xi, eta, s); });
  const Res ggx =
      S.volume([&](const R& xi, const R& eta, const R& s) { return -S.G_(xi, eta, s) * xi; });
  const Res ggy =
      S.volume([&](const R& xi, const R& eta, const R& s) { return -S.G_(xi, eta, s) * eta; });
  // gradGamma_surface = - ∫ W n* dS*
  const Res gsx = -S.surface([&](const R& xi, const R& eta, const R& nx, const R&, const R& s) {
    return S.W(xi, eta, s) * nx;
  });
  const Res gsy = -S.surface([&](const R& xi, const R& eta, const R&, const R& ny, const R& s) {
    return S.W(xi, eta, s) * ny;
  });
  return {{"none", "Gamma", "0", gam},
          {"none", "gradGamma", "x", ggx},
          {"none", "gradGamma", "y", ggy},
          {"none", "gradGamma_surface", "x", gsx},
          {"none", "gradGamma_surface", "y", gsy}};
}

// The C forms and gradp_D (eqs. 39, 43, 44), each its own integral with Gamma(x*) from gs at
// every node, on a Setup whose kink circle is |x* - c| = R - delta (add_kink_circle); Gamma(x) is
// the strip integral at x (as rounded to double, x may lie just outside the drop: d/h = 0 of group
// bench is 7.6e-18 outside). Error: the quadrature's, plus the Gamma(x*) table bound propagated
// (L1 x bound / smallest Gamma), plus Gamma(x)'s estimate propagated likewise.
template <class GammaStar>
std::vector<Row> compute_c_forms(const Setup& S, const GammaStar& gs, FType f) {
  const std::string fn = field_name(f);
  const R x0 = S.x0, y0 = S.y0;
  const R p0 = field_p(f, x0, y0);
  R u0x, u0y;
  field_u(f, x0, y0, u0x, u0y);
  const Res gam = S.volume([&](const R& xi, const R& eta, const R& s) { return S.W(xi, eta, s); });
  const R gx = gam.val;  // Gamma(x)
  using V = const R&;
  auto P = [&](V xi, V eta) { return field_p(f, x0 + xi, y0 + eta); };
  auto Gs = [&](V xi, V eta) { return gs.at(xi, eta); };
  auto along = [](int c, V xi, V eta) { return c == 0 ? xi : eta; };
  auto with_gamma_error = [&](Res r) {
    r.err += r.l1 * (gs.max_err + gam.err) / gs.min_gamma;  // |d(1/G)| <= (1/G) e/G at every node
    return r;
  };
  std::vector<Row> out;
  for (int c = 0; c < 2; ++c) {
    const Res C = S.volume([&](V xi, V eta, V s) {
      return -(P(xi, eta) / gx + p0 / Gs(xi, eta)) * S.G_(xi, eta, s) * along(c, xi, eta);
    });
    out.push_back({fn, "gradp_C", c == 0 ? "x" : "y", with_gamma_error(C)});
  }
  for (int c = 0; c < 2; ++c) {
    const Res Dd = S.volume([&](V xi, V eta, V s) {
      return -(P(xi, eta) / Gs(xi, eta) + p0 / gx) * S.G_(xi, eta, s) * along(c, xi, eta);
    });
    out.push_back({fn, "gradp_D", c == 0 ? "x" : "y", with_gamma_error(Dd)});
  }
  const Res dc = S.volume([&](V xi, V eta, V s) {
    R ux, uy;
    field_u(f, x0 + xi, y0 + eta, ux, uy);
    return -S.G_(xi, eta, s) * ((ux - u0x) * xi + (uy - u0y) * eta) / Gs(xi, eta);
  });
  out.push_back({fn, "divu_C", "0", with_gamma_error(dc)});
  if (g_debug)
    std::fprintf(stderr,
                 "  C forms (%s): Gamma(x*) table bound %s (check %s), Gamma at the surface %s\n",
                 fn.c_str(), fmt(gs.max_err, "%.1Qe").c_str(), fmt(gs.check_diff, "%.1Qe").c_str(),
                 fmt(gs.min_gamma, "%.6Qf").c_str());
  return out;
}

// Field quantities; the ones divided by Gamma(x) (S, D forms) are formed in finish_rows().
std::vector<Row> compute_fields(const Setup& S, FType f) {
  const std::string fn = field_name(f);
  const R x0 = S.x0, y0 = S.y0;
  const R p0 = field_p(f, x0, y0);
  R u0x, u0y;
  field_u(f, x0, y0, u0x, u0y);
  auto P = [&](const R& xi, const R& eta) { return field_p(f, x0 + xi, y0 + eta); };
  auto udotgradW = [&](const R& xi, const R& eta, const R& s, bool subtract) {
    R ux, uy;
    field_u(f, x0 + xi, y0 + eta, ux, uy);
    if (subtract) {
      ux -= u0x;
      uy -= u0y;
    }
    return -S.G_(xi, eta, s) * (ux * xi + uy * eta);  // gradW = G (-xi, -eta)
  };
  auto udotn = [&](const R& xi, const R& eta, const R& nx, const R& ny, bool subtract) {
    R ux, uy;
    field_u(f, x0 + xi, y0 + eta, ux, uy);
    if (subtract) {
      ux -= u0x;
      uy -= u0y;
    }
    return ux * nx + uy * ny;
  };
  using V = const R&;
  const Res pmean = S.volume([&](V xi, V eta, V s) { return P(xi, eta) * S.W(xi, eta, s); });
  const Res stdx = S.volume([&](V xi, V eta, V s) { return -P(xi, eta) * S.G_(xi, eta, s) * xi; });
  const Res stdy = S.volume([&](V xi, V eta, V s) { return -P(xi, eta) * S.G_(xi, eta, s) * eta; });
  const Res surfx =
      S.surface([&](V xi, V eta, V nx, V, V s) { return P(xi, eta) * S.W(xi, eta, s) * nx; });
  const Res surfy =
      S.surface([&](V xi, V eta, V, V ny, V s) { return P(xi, eta) * S.W(xi, eta, s) * ny; });
  const Res Bx =
      S.volume([&](V xi, V eta, V s) { return -(P(xi, eta) + p0) * S.G_(xi, eta, s) * xi; });
  const Res By =
      S.volume([&](V xi, V eta, V s) { return -(P(xi, eta) + p0) * S.G_(xi, eta, s) * eta; });
  const Res raw_vol = S.volume([&](V xi, V eta, V s) { return udotgradW(xi, eta, s, false); });
  const Res raw_surf = S.surface([&](V xi, V eta, V nx, V ny, V s) {
    return udotn(xi, eta, nx, ny, false) * S.W(xi, eta, s);
  });
  const Res dsurf = S.surface(
      [&](V xi, V eta, V nx, V ny, V s) { return udotn(xi, eta, nx, ny, true) * S.W(xi, eta, s); });
  const Res divB = S.volume([&](V xi, V eta, V s) { return udotgradW(xi, eta, s, true); });
  return {{fn, "p_mean", "0", pmean},
          {fn, "gradp_std", "x", stdx},
          {fn, "gradp_std", "y", stdy},
          {fn, "gradp_surface", "x", surfx},
          {fn, "gradp_surface", "y", surfy},
          {fn, "gradp_full", "x", stdx + surfx},
          {fn, "gradp_full", "y", stdy + surfy},
          {fn, "gradp_B", "x", Bx},
          {fn, "gradp_B", "y", By},
          {fn, "divu_raw", "0", raw_vol + raw_surf},
          {fn, "divu_surface", "0", dsurf},
          {fn, "divu_B", "0", divB},
          {fn, "divu_full", "0", divB + dsurf}};
}

// Append the forms divided by Gamma(x) (eqs. 37, 38, 44) and put the rows in the flat files' order
// (the C forms and gradp_D where computed: compute_c_forms).
std::vector<Row> finish_rows(const std::vector<Row>& rows, const Res& gam) {
  auto quot = [&](const Res& a) { return over_gamma(a, gam); };
  auto find = [&](const std::string& fn, const std::string& q, const std::string& c) -> const Res& {
    for (const Row& r : rows)
      if (r.fields == fn && r.quantity == q && r.component == c) return r.r;
    throw std::logic_error("missing row " + q);
  };
  std::vector<Row> out;
  for (const Row& r : rows)
    if (r.fields == "none") out.push_back(r);
  for (FType f : {FType::Linear, FType::Quadratic}) {
    const std::string fn = field_name(f);
    auto put = [&](const std::string& q, const std::string& c) {
      out.push_back({fn, q, c, find(fn, q, c)});
    };
    put("p_mean", "0");
    for (const char* q : {"gradp_std", "gradp_surface", "gradp_full", "gradp_B"}) {
      put(q, "x");
      put(q, "y");
    }
    out.push_back({fn, "gradp_S", "x", quot(find(fn, "gradp_std", "x"))});
    out.push_back({fn, "gradp_S", "y", quot(find(fn, "gradp_std", "y"))});
    const bool c_forms =
        std::any_of(rows.begin(), rows.end(), [](const Row& r) { return r.quantity == "divu_C"; });
    if (c_forms)
      for (const char* q : {"gradp_C", "gradp_D"}) {
        put(q, "x");
        put(q, "y");
      }
    for (const char* q : {"divu_raw", "divu_surface", "divu_B", "divu_full"}) put(q, "0");
    out.push_back({fn, "divu_S", "0", quot(find(fn, "divu_full", "0"))});
    if (c_forms) put("divu_C", "0");
    out.push_back({fn, "divu_D", "0", quot(find(fn, "divu_B", "0"))});
  }
  return out;
}

// ------------------------------------------------------------------------------------------
// The cases (points computed in double from the definitions; the float128 computation uses
// exactly these doubles)
// ------------------------------------------------------------------------------------------
constexpr double kDeg = std::numbers::pi / 180;

SurfaceDef disc(double cx, double cy, double R0, bool inside) {
  SurfaceDef s;
  s.type = SType::Disc;
  s.cx = cx;
  s.cy = cy;
  s.radius = R0;
  s.inside = inside;
  return s;
}
SurfaceDef polygon(std::vector<std::array<double, 2>> v) {
  SurfaceDef s;
  s.type = SType::Polygon;
  s.vertices = std::move(v);
  return s;
}
SurfaceDef rectangle(double x0, double x1, double y0, double y1) {
  return polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}
SurfaceDef wave(double A, double k, double phi) {
  SurfaceDef s;
  s.type = SType::Wave;
  s.A = A;
  s.k = k;
  s.phi = phi;
  return s;
}
KernelDef gaussian(double h, double b = 3) { return {KType::Gaussian, h, b}; }

// points c + (R -+ s delta)(cos a, sin a): s = distance into the fluid in units of delta
CaseDef radial_case(const std::string& name, const KernelDef& k, const SurfaceDef& s, double angle,
                    const std::vector<double>& depths) {
  CaseDef c{name, k, s, {}};
  const double delta = k.delta();
  for (double d : depths) {
    const double r = s.inside ? s.radius - d * delta : s.radius + d * delta;
    c.points.push_back({s.cx + r * std::cos(angle), s.cy + r * std::sin(angle)});
  }
  return c;
}

// The drop of most disc groups (and of group bench): centre (0.1, -0.2), R = 1, fluid inside.
const SurfaceDef kDrop = disc(0.1, -0.2, 1, true);

// Discs: the drop and the cavity with every kernel, tiny and large h, small and large b; discs
// smaller than the support.
void add_disc_groups(std::vector<Group>& G) {
  const SurfaceDef cavity = disc(0.1, -0.2, 1, false);
  const std::vector<double> s10 = {0, 1e-12, 1e-6, 0.01, 0.25, 0.5, 0.9, 0.99, 1, 1.25};
  const std::vector<double> s4 = {0, 0.25, 0.5, 0.99};
  const KernelDef g01 = gaussian(0.1);
  G.push_back({"drop",
               "disc centre (0.1,-0.2) R=1 fluid inside, points c+(R-s delta)(cos .7, sin .7)",
               {radial_case("drop", g01, kDrop, 0.7, s10)}});
  G.push_back({"cavity",
               "disc centre (0.1,-0.2) R=1 fluid outside, points c+(R+s delta)(cos .7, sin .7)",
               {radial_case("cavity", g01, cavity, 0.7, s10)}});
  G.push_back({"drop_wendland",
               "the drop with wendland_c2 h=0.15",
               {radial_case("drop_wendland", {KType::Wendland, 0.15, 2}, kDrop, 0.7, s4)}});
  G.push_back({"drop_cubic",
               "the drop with cubic_spline h=0.15",
               {radial_case("drop_cubic", {KType::Cubic, 0.15, 2}, kDrop, 0.7, s4)}});
  G.push_back({"drop_tiny_h",
               "the drop with gaussian b=3, h=1e-6 and h=1e-3",
               {radial_case("drop_tiny_h_1e-6", gaussian(1e-6), kDrop, 0.7, {0, 0.5}),
                radial_case("drop_tiny_h_1e-3", gaussian(1e-3), kDrop, 0.7, {0, 0.5})}});
  G.push_back({"drop_b1",
               "the drop with gaussian h=0.1 b=1",
               {radial_case("drop_b1", gaussian(0.1, 1), kDrop, 0.7, {0, 0.5, 0.99})}});
  G.push_back({"drop_b8",
               "the drop with gaussian h=0.1 b=8",
               {radial_case("drop_b8", gaussian(0.1, 8), kDrop, 0.7, {0, 0.5, 0.99})}});
  {
    const double a = 0.7;
    CaseDef c{"drop_h1", gaussian(1), kDrop, {}};
    for (double t : {0.0, 0.5, 1.0})
      c.points.push_back({0.1 + t * std::cos(a), -0.2 + t * std::sin(a)});
    G.push_back({"drop_h1", "the drop with gaussian h=1 b=3 (support covers the whole drop)", {c}});
  }
  G.push_back({"small_drop",
               "discs smaller than the support: centre (0,0) R=0.2 and R=0.05, gaussian h=0.1 b=3",
               {CaseDef{"small_drop",
                        g01,
                        disc(0, 0, 0.2, true),
                        {{0, 0},
                         {0.05, 0.03},
                         {0.2 * std::cos(1.0), 0.2 * std::sin(1.0)},
                         {0.19 * std::cos(1.0), 0.19 * std::sin(1.0)}}},
                CaseDef{"tiny_drop",
                        g01,
                        disc(0, 0, 0.05, true),
                        {{0, 0}, {0.01, -0.02}, {0.05 * std::cos(2.0), 0.05 * std::sin(2.0)}}}}});
}

// Polygons: a square's vertex, diagonal and edge; wedges of 5 and 355 degrees; slabs thinner than
// 2 delta.
void add_polygon_groups(std::vector<Group>& G) {
  const KernelDef g01 = gaussian(0.1);
  const double d01 = g01.delta();
  {
    CaseDef c{"square", g01, rectangle(-1, 1, -1, 1), {{1, 1}}};
    for (double t : {1e-9, 0.1, 0.5, 1.0, 1.5}) {
      const double o = t * d01 / std::sqrt(2.0);
      c.points.push_back({1 - o, 1 - o});
    }
    c.points.push_back({0, 1});
    c.points.push_back({0, 1 - 0.5 * d01});
    c.points.push_back({1 - 0.3 * d01, 1 - 0.8 * d01});
    G.push_back(
        {"square", "polygon square [-1,1]^2, gaussian h=0.1 b=3: vertex, diagonal, edge", {c}});
  }
  {
    const double t = 5 * std::tan(2.5 * kDeg);
    G.push_back(
        {"wedge5",
         "polygon (0,0),(5,-5 tan 2.5deg),(5,5 tan 2.5deg): interior angle 5 deg at the origin",
         {CaseDef{"wedge5",
                  g01,
                  polygon({{0, 0}, {5, -t}, {5, t}}),
                  {{0, 0}, {0.01 * d01, 0}, {0.5 * d01, 0}, {0.5 * d01, 0.01 * d01}}}}});
    G.push_back(
        {"wedge355",
         "polygon with interior angle 355 deg at the origin (square [-5,5]^2 minus a 5 deg wedge)",
         {CaseDef{"wedge355",
                  g01,
                  polygon({{0, 0}, {5, t}, {5, 5}, {-5, 5}, {-5, -5}, {5, -5}, {5, -t}}),
                  {{0, 0},
                   {-0.01 * d01, 0},
                   {-0.5 * d01, 0},
                   {0.5 * d01, 0.1 * d01},
                   {0.5 * d01, -0.1 * d01}}}}});
  }
  G.push_back({"slab_thin",
               "polygon rectangle [-3,3]x[-0.02,0] (thickness 0.2 h), gaussian h=0.1 b=3",
               {CaseDef{"slab_thin",
                        g01,
                        rectangle(-3, 3, -0.02, 0),
                        {{0.1, -0.01}, {0.1, 0}, {0.1, -0.02}, {0.1, -0.005}}}}});
  G.push_back({"slab",
               "polygon rectangle [-3,3]x[-0.4,0] (thinner than 2 delta), gaussian h=0.1 b=3",
               {CaseDef{"slab",
                        g01,
                        rectangle(-3, 3, -0.4, 0),
                        {{0.1, -0.2}, {0.1, -0.05}, {0.1, 0}, {0.1, -0.4}}}}});
}

// Waves: y = 0.04 sin(10 x + 0.3) with two h and a point with four crossings; a wave far taller
// than the support.
void add_wave_groups(std::vector<Group>& G) {
  {
    const double A = 0.04, k = 10, phi = 0.3;
    auto ys = [&](double x) { return A * std::sin(k * x + phi); };
    std::vector<CaseDef> cs;
    for (double h : {0.1, 0.02}) {
      const KernelDef kd = gaussian(h);
      const double d = kd.delta();
      const double xs = 0.2, xc = (std::numbers::pi / 2 - phi) / k,
                   xt = (3 * std::numbers::pi / 2 - phi) / k;
      cs.push_back({h == 0.1 ? "wave_h0.1" : "wave_h0.02",
                    kd,
                    wave(A, k, phi),
                    {{xs, ys(xs)},
                     {xs, ys(xs) - 0.5 * d},
                     {xc, ys(xc)},
                     {xc, ys(xc) - 0.1 * d},
                     {xt, ys(xt)},
                     {xt, ys(xt) - d}}});
    }
    // With A << delta the points above cross the support circle only
    // twice; 1.002 delta below the crest the support's top arc grazes the crest and the wave dips
    // into the disc in two caps: four crossings (xi = +-0.046, +-0.118).
    {
      const KernelDef kd = gaussian(0.1);
      const double xc = (std::numbers::pi / 2 - phi) / k;
      cs.push_back(
          {"wave_h0.1_4crossings", kd, wave(A, k, phi), {{xc, ys(xc) - 1.002 * kd.delta()}}});
    }
    G.push_back({"wave",
                 "wave y = 0.04 sin(10 x + 0.3) fluid below, gaussian b=3 h=0.1 and h=0.02 (+ one "
                 "point with four "
                 "crossings)",
                 cs});
  }
  {
    // A wave much taller than the support (A = 9.5 delta, steepness A k = 0.3, a wavelength of 200
    // h): its height is known to eps |A| only if formed carelessly, far more than the support's
    // own rounding; fsq's estimates must hold without growing with A.
    const KernelDef kd = gaussian(0.01);
    const double d = kd.delta(), k = 2 * std::numbers::pi / 6, A = 0.3 / k, phi = 0.3, xs = 0.123;
    auto ys = [&](double x) { return A * std::sin(k * x + phi); };
    G.push_back({"wave_tall",
                 "wave y = 0.2865 sin(1.047 x + 0.3) fluid below (A = 9.5 delta, A k = 0.3), "
                 "gaussian b=3 h=0.01",
                 {{"wave_tall",
                   kd,
                   wave(A, k, phi),
                   {{xs, ys(xs) - 0.2 * d}, {xs, ys(xs) - 0.7 * d}, {xs, ys(xs)}}}}});
  }
}

// The work-precision study's curved points (group bench).
void add_bench_group(std::vector<Group>& G) {
  {
    // The work-precision study's curved points (bench/): gaussian h 0.1 b 3 at depths
    // d/h in {0, 0.5, 1, 2, 2.99}: the drop along the angle 0.7 (radius R - d), the wave below
    // x = 0.2 (vertical distance d). Written with --out to a scratch directory and kept as
    // reference_data/bench_curved_gaussian_h0.1_b3.csv (tools/reference/BENCH.md).
    const double A = 0.04, k = 10, phi = 0.3, h = 0.1, a = 0.7, xw = 0.2;
    CaseDef dc{"bench_drop", gaussian(h), kDrop, {}, true},
        wc{"bench_wave", gaussian(h), wave(A, k, phi), {}, true};
    for (double dh : {0.0, 0.5, 1.0, 2.0, 2.99}) {
      const double r = 1 - dh * h;
      dc.points.push_back({0.1 + r * std::cos(a), -0.2 + r * std::sin(a)});
      wc.points.push_back({xw, A * std::sin(k * xw + phi) - dh * h});
    }
    G.push_back({"bench",
                 "work-precision study: drop and wave points at d/h 0, 0.5, 1, 2, 2.99",
                 {dc, wc}});
  }
}

// The C and D forms off the flat surface (groups cd_*).
void add_cd_groups(std::vector<Group>& G) {
  const KernelDef g01 = gaussian(0.1);
  const double d01 = g01.delta();
  {
    // The C and D forms off the flat surface (gradp_C, gradp_D, divu_C, Gamma(x*) at every node),
    // gaussian h 0.1 b 3: a 90 degree corner (the square's (1, 1)), a 270 degree one (an L's
    // re-entrant corner at the origin), a slab thinner than delta (both sides in every support),
    // drops smaller than the support (R = 0.2: x*'s support holds the whole drop inside
    // |x* - c| = delta - R; R = 0.05: everywhere) and one 1000 delta large far from the origin.
    const double r2 = std::sqrt(2.0);
    CaseDef c90{"cd_corner90", g01, rectangle(-1, 1, -1, 1), {{1, 1}}, true};
    for (double t : {0.1, 0.5, 1.0}) c90.points.push_back({1 - t * d01 / r2, 1 - t * d01 / r2});
    c90.points.push_back({1 - 0.5 * d01, 1});              // on the top side near the corner
    c90.points.push_back({1 - 0.3 * d01, 1 - 0.8 * d01});  // within delta of both sides
    c90.points.push_back(
        {1 - 1.5 * d01, 1 - 0.5 * d01});  // the corner beyond the support, within 2 delta
    G.push_back(
        {"cd_corner90",
         "C and D forms at a 90 degree corner: square [-1,1]^2 near (1,1), gaussian h=0.1 b=3",
         {c90}});
    CaseDef c270{"cd_corner270",
                 g01,
                 polygon({{-1, -1}, {1, -1}, {1, 0}, {0, 0}, {0, 1}, {-1, 1}}),
                 {{0, 0}},
                 true};
    c270.points.push_back({0.5 * d01, 0});  // on the side y = 0 near the corner
    for (double t : {0.1, 0.5, 1.0}) c270.points.push_back({-t * d01 / r2, -t * d01 / r2});
    c270.points.push_back({0.3 * d01, -0.4 * d01});
    c270.points.push_back({-0.4 * d01, 0.6 * d01});
    G.push_back({"cd_corner270",
                 "C and D forms at a 270 degree corner: the L [-1,1]^2 minus [0,1]^2, re-entrant "
                 "corner (0,0), gaussian "
                 "h=0.1 b=3",
                 {c270}});
    G.push_back({"cd_slab_thin",
                 "C and D forms in the slab [-3,3]x[-0.02,0] (thickness 0.2 h), gaussian h=0.1 b=3",
                 {CaseDef{"cd_slab_thin",
                          g01,
                          rectangle(-3, 3, -0.02, 0),
                          {{0.1, -0.01}, {0.1, 0}, {0.1, -0.02}, {0.1, -0.005}},
                          true}}});
    G.push_back({"cd_small_drops",
                 "C and D forms in drops smaller than the support: centre (0,0) R=0.2 and R=0.05, "
                 "gaussian h=0.1 b=3",
                 {CaseDef{"cd_small_drop",
                          g01,
                          disc(0, 0, 0.2, true),
                          {{0, 0},
                           {0.05, 0.03},
                           {0.2 * std::cos(1.0), 0.2 * std::sin(1.0)},
                           {0.19 * std::cos(1.0), 0.19 * std::sin(1.0)},
                           {0.12 * std::cos(1.0), 0.12 * std::sin(1.0)},
                           {0.1 * std::cos(1.0), 0.1 * std::sin(1.0)}},
                          true},
                  CaseDef{"cd_tiny_drop",
                          g01,
                          disc(0, 0, 0.05, true),
                          {{0, 0}, {0.01, -0.02}, {0.05 * std::cos(2.0), 0.05 * std::sin(2.0)}},
                          true}}});
    CaseDef big = radial_case("cd_big_drop", g01, disc(1e3, -2e3, 300, true), 0.7,
                              {0, 0.25, 0.5, 0.99, 1.25});
    big.c_forms = true;
    G.push_back({"cd_big_drop",
                 "C and D forms in a drop of R = 300 (1000 delta) centred at (1e3,-2e3), gaussian "
                 "h=0.1 b=3",
                 {big}});
  }
}

// Every group, in the order of --list, --all and curved_cases.json.
std::vector<Group> all_groups() {
  std::vector<Group> G;
  add_disc_groups(G);
  add_polygon_groups(G);
  add_wave_groups(G);
  add_bench_group(G);
  add_cd_groups(G);
  return G;
}

// ------------------------------------------------------------------------------------------
// Output
// ------------------------------------------------------------------------------------------
std::string kernel_json(const KernelDef& k) {
  std::string s = "{\"type\": \"";
  s.append(kernel_name(k.type)).append("\", \"h\": ").append(fmt17(k.h));
  if (k.type == KType::Gaussian) s.append(", \"b\": ").append(fmt17(k.b));
  return s.append("}");
}
std::string surface_json(const SurfaceDef& s) {
  std::string j;
  switch (s.type) {
    case SType::Disc:
      j.append("{\"type\": \"disc\", \"center\": [")
          .append(fmt17(s.cx))
          .append(", ")
          .append(fmt17(s.cy));
      j.append("], \"radius\": ").append(fmt17(s.radius)).append(", \"fluid\": \"");
      j.append(s.inside ? "inside" : "outside").append("\"}");
      break;
    case SType::Polygon:
      j.append("{\"type\": \"polygon\", \"vertices\": [");
      for (std::size_t i = 0; i < s.vertices.size(); ++i) {
        if (i) j.append(", ");
        j.append("[")
            .append(fmt17(s.vertices[i][0]))
            .append(", ")
            .append(fmt17(s.vertices[i][1]))
            .append("]");
      }
      j.append("]}");
      break;
    case SType::Wave:
      j.append("{\"type\": \"wave\", \"amplitude\": ")
          .append(fmt17(s.A))
          .append(", \"wavenumber\": ");
      j.append(fmt17(s.k)).append(", \"phase\": ").append(fmt17(s.phi)).append("}");
      break;
  }
  return j;
}
std::string cases_json(const std::vector<Group>& groups) {
  std::string j = "[\n";
  bool first = true;
  for (const Group& g : groups)
    for (const CaseDef& c : g.cases) {
      if (!first) j.append(",\n");
      first = false;
      j.append("  {\"case\": \"")
          .append(c.name)
          .append("\", \"group\": \"")
          .append(g.name)
          .append("\",\n");
      j.append("   \"kernel\": ").append(kernel_json(c.kernel)).append(",\n");
      j.append("   \"surface\": ").append(surface_json(c.surface)).append(",\n");
      j.append("   \"points\": [");
      for (std::size_t i = 0; i < c.points.size(); ++i) {
        if (i) j.append(", ");
        j.append("[")
            .append(fmt17(c.points[i][0]))
            .append(", ")
            .append(fmt17(c.points[i][1]))
            .append("]");
      }
      j.append("]}");
    }
  return j.append("\n]\n");
}

std::string g_extra_args;  // non-default options, echoed in the "# command:" header line
std::string g_out_dir = "reference_data";
int g_only_point = -1;    // development aid
std::string g_only_case;  // development aid

// What one task (a point's geometry, linear or quadratic rows) adds to its group's file: its rows
// and, with the C forms, the checks of Gamma(x*) that the header reports.
struct TaskResult {
  std::vector<Row> rows;
  R drop_check = 0, table_check = 0;  // a drop: table - strip Gamma(x) at x; the table's own check
  R line_check = 0,
    line_err = 0;   // a wave or a polygon: vertical lines - strip Gamma(x) at x; estimate
  R line_spot = 0;  // the largest |long double - float128| Gamma(x*) of the spot checks
  long line_nodes = 0, line_spots = 0;
};

struct GroupTask {
  int ci, pi, kind;  // kind 0: geometry, 1: linear, 2: quadratic
};

// Gamma(x*) by vertical lines (a wave or a polygon): the geometry task checks it at x against the
// strip Gamma(x); the linear task computes the C forms of both field sets, which share its memo.
template <class LineStar>
void line_star_c_forms(const Setup& SC, const LineStar& gs, int kind, TaskResult& r) {
  if (kind == 0) {
    r.line_check = gs.at(R(0), R(0)) - r.rows[0].r.val;
  } else if (kind == 1) {
    for (FType f : {FType::Linear, FType::Quadratic}) {
      const auto cf = compute_c_forms(SC, gs, f);
      r.rows.insert(r.rows.end(), cf.begin(), cf.end());
    }
    r.line_err = gs.max_err;
    r.line_spot = gs.spot_diff;
    r.line_spots = gs.spots;
    r.line_nodes = static_cast<long>(gs.memo.size());
  }
}

void wave_c_forms(const Setup& S, int kind, TaskResult& r) {
  if (S.K.type != KType::Gaussian)
    throw std::logic_error("the wave's c_forms need the Gaussian (erf columns)");
  Setup SC = S;
  SC.add_wave_offset();
  SC.tol_outer = g_wave_c_tol.outer;
  SC.tol_inner = g_wave_c_tol.inner;
  const WaveGammaStar gs(SC.K, SC.G, g_wave_c_tol.gamma, g_wave_c_tol.gamma_ld);
  line_star_c_forms(SC, gs, kind, r);
  if (kind == 1)
    std::fprintf(stderr,
                 "  wave C forms: %zu Gamma(x*) nodes, largest estimate %s, smallest Gamma %s, "
                 "%ld spot checks within "
                 "%s (the legacy piece rule at those nodes: within %s)\n",
                 gs.memo.size(), fmt(gs.max_err, "%.1Qe").c_str(),
                 fmt(gs.min_gamma, "%.6Qf").c_str(), gs.spots, fmt(gs.spot_diff, "%.1Qe").c_str(),
                 fmt(gs.legacy_spot_diff, "%.1Qe").c_str());
}

void polygon_c_forms(const Setup& S, int kind, TaskResult& r) {
  if (S.K.type != KType::Gaussian)
    throw std::logic_error("a polygon's c_forms need the Gaussian (erf columns)");
  Setup SC = S;
  SC.add_polygon_loci();
  SC.tol_outer = g_cd_tol.outer;
  SC.tol_inner = g_cd_tol.inner;
  const PolygonGammaStar gs(SC.K, SC.G, g_cd_tol.gamma, g_cd_tol.gamma_ld, g_cd_tol.all_f128);
  line_star_c_forms(SC, gs, kind, r);
  if (kind == 1 && g_debug) {
    std::fprintf(stderr,
                 "  polygon C forms: %zu Gamma(x*) nodes (%.1f s), largest estimate %s, "
                 "smallest Gamma %s, %ld spot checks within %s; levels:",
                 gs.memo.size(), gs.seconds, fmt(gs.max_err, "%.1Qe").c_str(),
                 fmt(gs.min_gamma, "%.6Qf").c_str(), gs.spots, fmt(gs.spot_diff, "%.1Qe").c_str());
    for (std::size_t l = 0; l < gs.level_count.size(); ++l)
      if (gs.level_count[l]) std::fprintf(stderr, " %zu:%ld", l, gs.level_count[l]);
    std::fprintf(stderr, "\n");
  }
}

// A drop's C forms, Gamma(x*) from DiscGammaStar's table, on a Setup split on its kink circle.
void drop_c_forms(const Setup& S, const CaseDef& c, int kind, TaskResult& r) {
  if (c.surface.type != SType::Disc || !c.surface.inside)
    throw std::logic_error("c_forms needs a drop, a polygon or a wave");
  Setup SC = S;
  const DiscGammaStar gs(SC.K, SC.G);
  if (!gs.small) {
    SC.add_kink_circle(SC.G.rad - SC.K.delta);
  } else if (gs.rho_k < SC.G.rad) {  // R < delta: x*'s support holds the whole drop inside rho_k
    SC.add_kink_circle(gs.rho_k, true);
  }
  r.table_check = gs.check_diff;
  if (kind == 0) {  // the points inside the drop (the table's domain)
    if (gs.depth(R(0), R(0)) >= 0) r.drop_check = gs.at(R(0), R(0)) - r.rows[0].r.val;
  } else {
    const auto cf = compute_c_forms(SC, gs, kind == 1 ? FType::Linear : FType::Quadratic);
    r.rows.insert(r.rows.end(), cf.begin(), cf.end());
  }
}

TaskResult run_task(const Group& grp, const GroupTask& T) {
  const CaseDef& c = grp.cases[T.ci];
  const Setup S(c.kernel, c.surface, c.points[T.pi][0], c.points[T.pi][1]);
  TaskResult r;
  r.rows = T.kind == 0 ? compute_geo(S)
                       : compute_fields(S, T.kind == 1 ? FType::Linear : FType::Quadratic);
  if (!c.c_forms) return r;
  if (c.surface.type == SType::Wave)
    wave_c_forms(S, T.kind, r);
  else if (c.surface.type == SType::Polygon)
    polygon_c_forms(S, T.kind, r);
  else
    drop_c_forms(S, c, T.kind, r);
  return r;
}

bool any_c_forms(const Group& grp, SType type) {
  return std::any_of(grp.cases.begin(), grp.cases.end(),
                     [type](const CaseDef& c) { return c.c_forms && c.surface.type == type; });
}

// The header line of the drops' Gamma(x*) checks (the table against the radial integral and
// against the strip Gamma(x)), when the group has drops with the C forms.
void write_drop_star_check(std::FILE* fp, const Group& grp, const std::vector<TaskResult>& res) {
  R max_star = 0, max_table = 0;
  for (const TaskResult& r : res) max_star = std::max(max_star, R(abs(r.drop_check)));
  for (const TaskResult& r : res) max_table = std::max(max_table, r.table_check);
  const bool any_small = std::any_of(grp.cases.begin(), grp.cases.end(), [](const CaseDef& c) {
    return c.c_forms && c.surface.type == SType::Disc && c.surface.radius < c.kernel.delta();
  });
  const bool any_disc_c = any_c_forms(grp, SType::Disc);
  if (any_small)
    std::fprintf(
        fp,
        "# gamma_star check: the C forms (gradp_C, gradp_D, divu_C) take Gamma(x*) from %d-term "
        "Chebyshev "
        "series of the 1-D radial integral (DiscGammaStar, CURVED_SPEC.md): for a drop smaller "
        "than the "
        "support (R < delta) two series, in rho = |x* - c| where x*'s support holds the whole drop "
        "(rho <= delta - R) and in sqrt(rho - (delta - R)) beyond (the nested integrals split on "
        "that "
        "kink circle), for R >= delta one in sqrt(delta - depth); against that integral at %d "
        "other "
        "points of each series they differ by at most %s; at every point of those cases inside the "
        "drop "
        "(as rounded to double) they differ from the 2-D strip Gamma(x) above by at most %s\n",
        DiscGammaStar::n_terms, DiscGammaStar::n_check, fmt(max_table, "%.2Qe").c_str(),
        fmt(max_star, "%.2Qe").c_str());
  else if (any_disc_c)
    std::fprintf(fp,
                 "# gamma_star check: the C forms (gradp_C, gradp_D, divu_C; cases with them only) "
                 "take Gamma(x*) "
                 "from a %d-term Chebyshev series in sqrt(delta - depth) of the 1-D radial "
                 "integral of 1 - Gamma "
                 "(DiscGammaStar, CURVED_SPEC.md); against that integral at %d other depths it "
                 "differs by at most "
                 "%s; at every point of those cases inside the drop (as rounded to double) it "
                 "differs from the 2-D strip "
                 "Gamma(x) above by at most %s\n",
                 DiscGammaStar::n_terms, DiscGammaStar::n_check, fmt(max_table, "%.2Qe").c_str(),
                 fmt(max_star, "%.2Qe").c_str());
}

// The Gamma(x*) checks of the tasks with vertical lines, summed up for the header.
struct LineStarSummary {
  R check = 0, err = 0, spot = 0;
  long nodes = 0, spots = 0;
};
LineStarSummary summarise_line_stars(const std::vector<TaskResult>& res) {
  LineStarSummary s;
  for (const TaskResult& r : res) {
    s.check = std::max(s.check, R(abs(r.line_check)));
    s.err = std::max(s.err, r.line_err);
    s.spot = std::max(s.spot, r.line_spot);
    s.nodes += r.line_nodes;
    s.spots += r.line_spots;
  }
  return s;
}

void write_wave_star_check(std::FILE* fp, const LineStarSummary& s) {
  std::fprintf(fp,
               "# wave gamma_star check: the wave's C forms take Gamma(x*) at every node from a "
               "1-D tanh-sinh "
               "in long double (tolerance %.0Le; float128 cost 30x more) of closed-form erf "
               "columns over the dry "
               "part of x*'s support (WaveGammaStar, CURVED_SPEC.md), %ld distinct nodes; their "
               "nested integrals in "
               "float128 at tolerances outer %s inner %s, split on the lower offset curve (its "
               "cusps, the crests' "
               "verticals, its crossings with the support circle); largest Gamma(x*) estimate %s; "
               "at %ld nodes "
               "(every 256th) the same algorithm in float128 (tolerance %s) differs by at most %s; "
               "at every point of "
               "those cases Gamma(x*) differs from the 2-D strip Gamma(x) above by at most %s\n",
               g_wave_c_tol.gamma_ld, s.nodes, fmt(g_wave_c_tol.outer, "%.0Qe").c_str(),
               fmt(g_wave_c_tol.inner, "%.0Qe").c_str(), fmt(s.err, "%.1Qe").c_str(), s.spots,
               fmt(g_wave_c_tol.gamma, "%.0Qe").c_str(), fmt(s.spot, "%.1Qe").c_str(),
               fmt(s.check, "%.2Qe").c_str());
}

void write_polygon_star_check(std::FILE* fp, const LineStarSummary& s) {
  if (g_cd_tol.all_f128)
    std::fprintf(
        fp,
        "# polygon gamma_star check: the C forms take Gamma(x*) at every node from a 1-D "
        "tanh-sinh in "
        "float128 (tolerance %s) of closed-form erf columns over the dry part of x*'s support "
        "(PolygonGammaStar, CURVED_SPEC.md), %ld distinct nodes; ",
        fmt(g_cd_tol.gamma, "%.0Qe").c_str(), s.nodes);
  else
    std::fprintf(fp,
                 "# polygon gamma_star check: the C forms take Gamma(x*) at every node from a "
                 "1-D tanh-sinh in "
                 "long double (tolerance %.0Le) of closed-form erf columns over the dry part of "
                 "x*'s support "
                 "(PolygonGammaStar, CURVED_SPEC.md), %ld distinct nodes; at %ld nodes (every "
                 "256th) the same "
                 "algorithm in float128 (tolerance %s) differs by at most %s; ",
                 g_cd_tol.gamma_ld, s.nodes, s.spots, fmt(g_cd_tol.gamma, "%.0Qe").c_str(),
                 fmt(s.spot, "%.1Qe").c_str());
  std::fprintf(fp,
               "their nested integrals in float128 at tolerances outer %s inner %s, split on the "
               "loci where "
               "Gamma(x*) is not smooth (the sides moved by delta, the circles of radius delta "
               "about the vertices: "
               "their ends, extreme abscissae, crossings with each other, the sides and the "
               "support circle; "
               "PolygonLoci); largest Gamma(x*) estimate %s; at every point of those cases "
               "Gamma(x*) differs from "
               "the 2-D strip Gamma(x) above by at most %s\n",
               fmt(g_cd_tol.outer, "%.0Qe").c_str(), fmt(g_cd_tol.inner, "%.0Qe").c_str(),
               fmt(s.err, "%.1Qe").c_str(), fmt(s.check, "%.2Qe").c_str());
}

// A point's row of the group's file.
struct GroupRow {
  const CaseDef* c;
  int pi;
  Row row;
};

// Every point's rows in the files' order (finish_rows), their largest error estimate and the
// largest difference of the two forms of gradGamma (eq. 16).
std::vector<GroupRow> group_rows(const Group& grp, const std::vector<GroupTask>& tasks,
                                 const std::vector<TaskResult>& res, R& maxerr, R& max_eq16) {
  std::vector<GroupRow> out;
  for (std::size_t t = 0; t < tasks.size();
       t += 3) {  // a point's geometry, linear, quadratic tasks
    std::vector<Row> all = res[t].rows;
    all.insert(all.end(), res[t + 1].rows.begin(), res[t + 1].rows.end());
    all.insert(all.end(), res[t + 2].rows.begin(), res[t + 2].rows.end());
    const Res gam = res[t].rows[0].r;
    for (const Row& r : finish_rows(all, gam)) {
      out.push_back({&grp.cases[tasks[t].ci], tasks[t].pi, r});
      maxerr = std::max(maxerr, r.r.err);
    }
    const std::vector<Row>& geo = res[t].rows;
    for (int c = 0; c < 2; ++c)
      max_eq16 = std::max(max_eq16, R(abs(geo[1 + c].r.val - geo[3 + c].r.val)));
  }
  return out;
}

int write_group(const Group& grp, int threads, const std::vector<GroupTask>& tasks,
                const std::vector<TaskResult>& res, double elapsed) {
  R maxerr = 0, max_eq16 = 0;
  const std::vector<GroupRow> out = group_rows(grp, tasks, res, maxerr, max_eq16);
  const std::string path = g_out_dir + "/curved_" + grp.name + ".csv";
  std::FILE* fp = std::fopen(path.c_str(), "w");
  if (!fp) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    return 1;
  }
  std::fprintf(fp, "# what: curved/composite free-surface reference values for fsq, group %s: %s\n",
               grp.name.c_str(), grp.what.c_str());
  std::fprintf(fp,
               "# how: vertical strips (outer xi = x*-x0, inner eta = y*-y0 over the exact fluid "
               "intervals of each "
               "support chord), nested Boost tanh_sinh in boost::multiprecision::float128, outer "
               "split at the "
               "crossings of the free surface with the support circle (and the q=1 circle), "
               "polygon vertices, disc "
               "extremes, xi=+-delta (and xi=0, +-h for the polynomial kernels), inner split at "
               "eta=0 / the q=1 circle "
               "(polynomial kernels); surface integrals along the parametrised free surface; "
               "tolerances outer %s "
               "inner %s (relative); independent of lib/ (tools/reference/CURVED_SPEC.md); points "
               "and surfaces in "
               "reference_data/curved_cases.json (the doubles used); b column = delta/h\n",
               fmt(g_tol.outer, "%.0Qe").c_str(), fmt(g_tol.inner, "%.0Qe").c_str());
  std::fprintf(fp,
               "# command: nice -n 10 build/release/tools/reference/fsq_curved_reference --group "
               "%s --threads %d%s\n",
               grp.name.c_str(), threads, g_extra_args.c_str());
  std::fprintf(fp,
               "# precision: largest error estimate over the file %s (absolute; per value: outer "
               "tanh-sinh estimate "
               "+ piece length x largest inner estimate, summed over pieces; pessimistic: |I_k - "
               "I_{k-1}|); largest "
               "|gradGamma - gradGamma_surface| (eq. 16, two independent integrals) %s\n",
               fmt(maxerr, "%.2Qe").c_str(), fmt(max_eq16, "%.2Qe").c_str());
  write_drop_star_check(fp, grp, res);
  if (any_c_forms(grp, SType::Wave)) write_wave_star_check(fp, summarise_line_stars(res));
  if (any_c_forms(grp, SType::Polygon)) write_polygon_star_check(fp, summarise_line_stars(res));
  std::fprintf(fp,
               "# run time: %.0f s wall on %d threads (2-core shared machine, Release, GCC 12)\n",
               elapsed, threads);
  std::fprintf(fp, "case,kernel,h,b,fields,x,y,quantity,component,value,error\n");
  for (const GroupRow& o : out) {
    const KernelDef& k = o.c->kernel;
    const double bcol = k.type == KType::Gaussian ? k.b : 2.0;
    std::fprintf(fp, "%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n", o.c->name.c_str(), kernel_name(k.type),
                 shortest(k.h).c_str(), shortest(bcol).c_str(), o.row.fields.c_str(),
                 fmt17(o.c->points[o.pi][0]).c_str(), fmt17(o.c->points[o.pi][1]).c_str(),
                 o.row.quantity.c_str(), o.row.component.c_str(),
                 csv_value(o.row.r.val == 0 ? R(0) : o.row.r.val).c_str(),
                 csv_error(o.row.r.err).c_str());
  }
  std::fclose(fp);
  std::fprintf(stderr, "[%s] wrote %s: %.1f s, max error estimate %s, max |eq. 16 difference| %s\n",
               grp.name.c_str(), path.c_str(), elapsed, fmt(maxerr, "%.2Qe").c_str(),
               fmt(max_eq16, "%.2Qe").c_str());
  return 0;
}

// One group: tasks = (point, {geometry, linear, quadratic}), OpenMP over tasks.
int run_group(const Group& grp, int threads) {
  const double t0 = now_s();
  std::vector<GroupTask> tasks;
  for (int ci = 0; ci < static_cast<int>(grp.cases.size()); ++ci)
    for (int pi = 0; pi < static_cast<int>(grp.cases[ci].points.size()); ++pi)
      if ((g_only_point < 0 || pi == g_only_point) &&
          (g_only_case.empty() || grp.cases[ci].name == g_only_case))
        for (int kind = 0; kind < 3; ++kind) tasks.push_back({ci, pi, kind});
  const int nt = static_cast<int>(tasks.size());
  std::vector<TaskResult> res(nt);
  std::fprintf(stderr, "[%s] %d tasks on %d threads\n", grp.name.c_str(), nt, threads);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int t = 0; t < nt; ++t) {
    const double ts = now_s();
    const GroupTask& T = tasks[t];
    res[t] = run_task(grp, T);
    std::fprintf(stderr, "[%s]   %s point %d %s done in %.1f s (%.1f s)\n", grp.name.c_str(),
                 grp.cases[T.ci].name.c_str(), T.pi,
                 T.kind == 0 ? "geometry" : (T.kind == 1 ? "linear" : "quadratic"), now_s() - ts,
                 now_s() - t0);
  }
  return write_group(grp, threads, tasks, res, now_s() - t0);
}

int write_json(const std::vector<Group>& groups) {
  const std::string path = g_out_dir + "/curved_cases.json";
  std::ofstream f(path);
  if (!f) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    return 1;
  }
  f << cases_json(groups);
  std::fprintf(stderr, "wrote %s\n", path.c_str());
  return 0;
}

// ------------------------------------------------------------------------------------------
// Fig. 3, lower row: Gamma of the Gaussian (h = 1, b = 3) at x = (0, -d), d = 3 i/(n-1),
// near a drop and a cavity of radius 2 delta = 6 (surface point (0, 0), inward normal -y) and
// along the bisector (-y) of 90 and 270 degree corners with their vertex at (0, 0); the flat
// curve as a square [-1000, 1000] x [-1000, 0] (its other sides are beyond every support, so
// within the support it is the flat surface y = 0). Curves in fsq's order
// (lib/fsq/paper/figures.cpp): panel 3 flat, drop, cavity; panel 4 flat, 90, 270 degrees (the flat
// curve computed once).
// ------------------------------------------------------------------------------------------
struct Fig3Curve {
  int panel;
  std::string geometry;  // as fsq's Curve::geometry() words it
  SurfaceDef surface;
  int same_as = -1;  // an earlier curve with the same values
};

std::string geometry_words(const SurfaceDef& s) {
  auto g = [](double v) {  // %g, as fsq writes it
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  // appends, not "literal" + std::string: GCC 12 warns falsely (-Wrestrict) there
  auto pt = [&](double x, double y) {
    return std::string("(").append(g(x)).append(", ").append(g(y)).append(")");
  };
  if (s.type == SType::Disc)
    return std::string("disc centre ")
        .append(pt(s.cx, s.cy))
        .append(" R ")
        .append(g(s.radius))
        .append(s.inside ? " fluid inside" : " fluid outside");
  std::string t = "polygon";
  for (const auto& v : s.vertices) t.append(" ").append(pt(v[0], v[1]));
  return t;
}

std::vector<Fig3Curve> fig3_curves() {
  const double R0 = 6, far = 10;  // R = 2 delta; far sides 10 > d + delta for every d <= 3
  const SurfaceDef drop = disc(0, -R0, R0, true), cavity = disc(0, R0, R0, false);
  const SurfaceDef c90 = polygon({{0, 0}, {-far, -far}, {far, -far}});
  const SurfaceDef c270 = polygon({{0, 0}, {-far, far}, {-far, -far}, {far, -far}, {far, far}});
  const SurfaceDef flat = rectangle(-1000, 1000, -1000, 0);
  return {
      {3, "flat", flat},    {3, geometry_words(drop), drop}, {3, geometry_words(cavity), cavity},
      {4, "flat", flat, 0}, {4, geometry_words(c90), c90},   {4, geometry_words(c270), c270}};
}

// fig03_curved_reference.csv: the header, one '# curve k' line per curve, the rows.
int write_fig3(const std::vector<Fig3Curve>& curves, const std::vector<double>& abs_y,
               const std::vector<Res>& res, double extent, double elapsed, int threads) {
  const int points = static_cast<int>(abs_y.size());
  R maxerr = 0;
  for (const Res& r : res) maxerr = std::max(maxerr, r.err);
  const std::string path = g_out_dir + "/fig03_curved_reference.csv";
  std::FILE* fp = std::fopen(path.c_str(), "w");
  if (!fp) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    return 1;
  }
  std::fprintf(
      fp,
      "# what: independent high-precision reference for fsq's Fig. 3 curves, lower row: Gamma near "
      "a drop, a cavity and corners (Colagrossi, Antuono & Le Touze, Phys. Rev. E 79, 056701 "
      "(2009), Fig. 3); "
      "the upper row is fig03_reference.csv\n");
  std::fprintf(fp,
               "# geometry: points x = (0, -|y|), |y| = %s * i / %d (i = 0..%d, in double, as fsq "
               "computes them; d = "
               "delta = 3 is the last); drop and cavity: the disc R = 6 = 2 delta touching (0, 0), "
               "fluid inside / "
               "outside, x runs along the inward normal; corners: vertex (0, 0), fluid below, x "
               "runs along the "
               "bisector, the far sides beyond every support; flat: the square [-1000, 1000] x "
               "[-1000, 0] (the "
               "flat surface y = 0 within every support), its values written for both panels\n",
               shortest(extent).c_str(), points - 1, points - 1);
  std::fprintf(
      fp,
      "# how: tools/reference/fsq_curved_reference (no lib/ code, tools/reference/CURVED_SPEC.md): "
      "vertical "
      "strips over the exact fluid intervals of each support chord, nested Boost tanh_sinh in "
      "boost::multiprecision::float128, tolerances outer %s inner %s; run time %.0f s wall on %d "
      "threads "
      "(values do not depend on the thread count)\n",
      fmt(g_tol.outer, "%.0Qe").c_str(), fmt(g_tol.inner, "%.0Qe").c_str(), elapsed, threads);
  std::fprintf(fp,
               "# command: nice -n 10 build/release/tools/reference/fsq_curved_reference --figure3 "
               "--points %d --threads %d%s\n",
               points, threads, g_extra_args.c_str());
  std::fprintf(fp,
               "# precision: largest error estimate %s absolute (Gamma <= 1: also relative to each "
               "curve's scale)\n",
               fmt(maxerr, "%.1Qe").c_str());
  std::fprintf(
      fp,
      "# layout: one '# curve k' line per curve, then rows curve,abs_y,value,error (all curves)\n");
  for (std::size_t c = 0; c < curves.size(); ++c)
    std::fprintf(fp,
                 "# curve %zu: panel %d | quantity=Gamma | component=0 | field=- | kernel=gaussian "
                 "(B1) | h=1 | b=3 | "
                 "delta=3 | surface=%s | abs_y in [0, %s] | points=%d\n",
                 c, curves[c].panel, curves[c].geometry.c_str(), shortest(extent).c_str(), points);
  std::fprintf(fp, "curve,abs_y,value,error\n");
  for (std::size_t c = 0; c < curves.size(); ++c)
    for (int i = 0; i < points; ++i) {
      const Res& r = res[c * std::size_t(points) + std::size_t(i)];
      std::fprintf(fp, "%zu,%s,%s,%s\n", c, fmt17(abs_y[std::size_t(i)]).c_str(),
                   csv_value(r.val).c_str(), csv_error(r.err).c_str());
    }
  std::fclose(fp);
  std::fprintf(stderr, "wrote %s: %d points x %zu curves, %.1f s, max error estimate %s\n",
               path.c_str(), points, curves.size(), elapsed, fmt(maxerr, "%.2Qe").c_str());
  return 0;
}

// Gamma at every point of every curve (a curve with same_as copies an earlier one).
std::vector<Res> fig3_values(const KernelDef& k, const std::vector<Fig3Curve>& curves,
                             const std::vector<double>& abs_y, int threads) {
  const int points = static_cast<int>(abs_y.size());
  struct Task {
    int c, i;
  };
  std::vector<Task> tasks;
  for (int c = 0; c < static_cast<int>(curves.size()); ++c)
    if (curves[std::size_t(c)].same_as < 0)
      for (int i = 0; i < points; ++i) tasks.push_back({c, i});
  const int nt = static_cast<int>(tasks.size());
  std::vector<Res> res(std::size_t(curves.size() * std::size_t(points)));
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int t = 0; t < nt; ++t) {
    const Task& T = tasks[std::size_t(t)];
    const Setup S(k, curves[std::size_t(T.c)].surface, 0.0, -abs_y[std::size_t(T.i)]);
    res[std::size_t(T.c * points + T.i)] =
        S.volume([&](const R& xi, const R& eta, const R& s) { return S.W(xi, eta, s); });
  }
  for (std::size_t c = 0; c < curves.size(); ++c)
    if (curves[c].same_as >= 0)
      for (int i = 0; i < points; ++i)
        res[c * std::size_t(points) + std::size_t(i)] =
            res[std::size_t(curves[c].same_as * points + i)];
  return res;
}

int run_fig3(int points, int threads) {
  const double t0 = now_s();
  const KernelDef k = gaussian(1.0, 3.0);
  const double extent = 3.0;  // fsq: max(b, 2) h
  const auto curves = fig3_curves();
  std::vector<double> abs_y(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i) abs_y[std::size_t(i)] = extent * double(i) / double(points - 1);
  const std::vector<Res> res = fig3_values(k, curves, abs_y, threads);
  const double elapsed = now_s() - t0;
  return write_fig3(curves, abs_y, res, extent, elapsed, threads);
}

// ------------------------------------------------------------------------------------------
// Self-checks
// ------------------------------------------------------------------------------------------
struct Check {
  R worst = 0;
  void report(const std::string& what, const R& diff, const R& est) {
    std::printf("  %-72s %s  (err est %s)\n", what.c_str(), fmt(diff, "%+.3Qe").c_str(),
                fmt(est, "%.1Qe").c_str());
    std::fflush(stdout);
    worst = std::max(worst, R(abs(diff)));
  }
};

// (1) a huge square with its top side on y = 0 against the flat reference file
// A flat reference file's rows by depth (its d_over_delta column) and the point of each depth.
struct FlatRow {
  std::string fields, quantity, component;
  R value, error;
};
struct FlatFile {
  std::map<std::string, std::vector<FlatRow>> by_depth;
  std::map<std::string, std::array<double, 2>> point;
};
bool read_flat_csv(const std::string& path, FlatFile& flat) {
  std::ifstream in(path);
  if (!in) return false;
  auto& by_depth = flat.by_depth;
  auto& point = flat.point;
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      header = true;
      continue;
    }
    std::stringstream ss(line);
    std::string f[11];
    for (auto& s : f) std::getline(ss, s, ',');
    by_depth[f[6]].push_back({f[3], f[7], f[8], R(f[9]), R(f[10])});
    point[f[6]] = {std::strtod(f[4].c_str(), nullptr), std::strtod(f[5].c_str(), nullptr)};
  }
  return true;
}

void check_flat(const std::string& flat_csv, Check& chk) {
  std::printf("(1) polygon [-1000,1000]x[-1000,0] vs %s (gaussian h=1 b=3)\n", flat_csv.c_str());
  FlatFile flat;
  if (!read_flat_csv(flat_csv, flat)) {
    std::printf("  cannot read %s\n", flat_csv.c_str());
    chk.worst = 1;
    return;
  }
  const SurfaceDef sq = rectangle(-1000, 1000, -1000, 0);
  for (const char* dep : {"0", "0.01", "0.5", "0.99", "1.25"}) {
    const auto& p = flat.point.at(dep);
    const Setup S(gaussian(1), sq, p[0], p[1]);
    std::vector<Row> rows = compute_geo(S);
    for (FType f : {FType::Linear, FType::Quadratic}) {
      const auto fr = compute_fields(S, f);
      rows.insert(rows.end(), fr.begin(), fr.end());
    }
    rows = finish_rows(rows, rows[0].r);
    // the flat file prints 20 significant digits: agreement to all of them is |diff| <= 0.5 unit
    // (values below 1e-6 are zero up to quadrature noise: compared in absolute terms only)
    R worst = 0, worst_est = 0, worst_units = 0, worst_zero = 0;
    std::string worst_q, worst_uq;
    int n = 0;
    for (const FlatRow& fr : flat.by_depth.at(dep))
      for (const Row& r : rows)
        if (r.fields == fr.fields && r.quantity == fr.quantity && r.component == fr.component) {
          ++n;
          const R d = abs(r.r.val - fr.value);
          if (abs(fr.value) >= R("1e-6")) {
            const R unit = pow(R(10), floor(log10(abs(fr.value))) - 19);  // 20th significant digit
            if (d / unit > worst_units) {
              worst_units = d / unit;
              worst_uq =
                  r.fields + " " + r.quantity + " " + r.component + " = " + fmt(fr.value, "%.6Qe");
            }
          } else {
            worst_zero = std::max(worst_zero, d);
          }
          if (d >= worst) {
            worst = d;
            worst_est = r.r.err + fr.error;
            worst_q = r.fields + " " + r.quantity + " " + r.component;
          }
        }
    chk.report("d/delta = " + std::string(dep) + ": largest |diff| over " + std::to_string(n) +
                   " values (" + worst_q + ")",
               worst, worst_est);
    std::printf(
        "    largest |diff| in units of the 20th printed digit %s (%s); values < 1e-6: largest "
        "|diff| %s\n",
        fmt(worst_units, "%.2Qf").c_str(), worst_uq.c_str(), fmt(worst_zero, "%.1Qe").c_str());
  }
}

// (2) Gamma at a polygon vertex whose other edges lie beyond the support = alpha / (2 pi)
void check_vertices(Check& chk) {
  std::printf("(2) Gamma at a polygon vertex = alpha/(2 pi)\n");
  const double t = 5 * std::tan(2.5 * kDeg);
  struct V {
    std::string name;
    SurfaceDef s;
    std::size_t vi;
  };
  const std::vector<V> vs = {
      {"square (1,1)", rectangle(-1, 1, -1, 1), 2},
      {"wedge5 (0,0)", polygon({{0, 0}, {5, -t}, {5, t}}), 0},
      {"wedge355 (0,0)", polygon({{0, 0}, {5, t}, {5, 5}, {-5, 5}, {-5, -5}, {5, -5}, {5, -t}}),
       0}};
  for (const KernelDef& k :
       {gaussian(0.1), KernelDef{KType::Wendland, 0.15, 2}, KernelDef{KType::Cubic, 0.15, 2}})
    for (const V& v : vs) {
      const auto& P = v.s.vertices;
      const std::size_t n = P.size();
      const auto& A = P[v.vi];
      const auto& Nx = P[(v.vi + 1) % n];
      const auto& Pv = P[(v.vi + n - 1) % n];
      const R ax = R(Nx[0]) - A[0], ay = R(Nx[1]) - A[1], bx = R(Pv[0]) - A[0],
              by = R(Pv[1]) - A[1];
      R alpha = atan2(ax * by - ay * bx, ax * bx + ay * by);
      if (alpha < 0) alpha += 2 * kPi;
      const Setup S(k, v.s, A[0], A[1]);
      const Res g =
          S.volume([&](const R& xi, const R& eta, const R& s) { return S.W(xi, eta, s); });
      chk.report(std::string(kernel_name(k.type)) + " " + v.name + ": Gamma - alpha/(2 pi)",
                 g.val - alpha / (2 * kPi), g.err);
    }
}

// (3) eq. (16) at every point of every group; (4) integration by parts with the analytic
// derivatives at one point per case: gradp_full = ∫ W grad p, divu_raw = ∫ W div u (quadratic)
void check_identities(const std::vector<Group>& groups, int threads, Check& chk16, Check& chkibp) {
  std::printf("(3) gradGamma (volume) - gradGamma_surface (eq. 16), every point\n");
  struct Job {
    const CaseDef* c;
    int pi;
  };
  std::vector<Job> jobs;
  for (const Group& g : groups)
    for (const CaseDef& c : g.cases)
      for (int i = 0; i < static_cast<int>(c.points.size()); ++i) jobs.push_back({&c, i});
  const int n = static_cast<int>(jobs.size());
  std::vector<std::array<R, 4>> out(n);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int j = 0; j < n; ++j) {
    const Setup S(jobs[j].c->kernel, jobs[j].c->surface, jobs[j].c->points[jobs[j].pi][0],
                  jobs[j].c->points[jobs[j].pi][1]);
    const auto g = compute_geo(S);
    out[j] = {g[1].r.val - g[3].r.val, g[2].r.val - g[4].r.val, g[1].r.err + g[3].r.err,
              g[2].r.err + g[4].r.err};
  }
  for (int j = 0; j < n; ++j) {
    const std::string w = jobs[j].c->name + " point " + std::to_string(jobs[j].pi);
    chk16.report(w + " x", out[j][0], out[j][2]);
    chk16.report(w + " y", out[j][1], out[j][3]);
  }

  std::printf(
      "(4) integration by parts (quadratic fields): gradp_full - ∫W grad p, divu_raw - ∫W div u\n");
  std::vector<Job> ibp;
  for (const Group& g : groups)
    for (const CaseDef& c : g.cases)
      ibp.push_back({&c, static_cast<int>(c.points.size() > 1 ? 1 : 0)});
  const int m = static_cast<int>(ibp.size());
  std::vector<std::array<R, 6>> o2(m);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int j = 0; j < m; ++j) {
    const Setup S(ibp[j].c->kernel, ibp[j].c->surface, ibp[j].c->points[ibp[j].pi][0],
                  ibp[j].c->points[ibp[j].pi][1]);
    const FType f = FType::Quadratic;
    const auto rows = compute_fields(S, f);
    auto get = [&](const char* q, const char* c) {
      for (const Row& r : rows)
        if (r.quantity == q && r.component == c) return r.r;
      return Res{};
    };
    using V = const R&;
    const Res wpx = S.volume([&](V xi, V eta, V s) {
      R px, py;
      field_grad_p(f, S.x0 + xi, S.y0 + eta, px, py);
      return px * S.W(xi, eta, s);
    });
    const Res wpy = S.volume([&](V xi, V eta, V s) {
      R px, py;
      field_grad_p(f, S.x0 + xi, S.y0 + eta, px, py);
      return py * S.W(xi, eta, s);
    });
    const Res wdu = S.volume(
        [&](V xi, V eta, V s) { return field_div_u(f, S.x0 + xi, S.y0 + eta) * S.W(xi, eta, s); });
    const Res fx = get("gradp_full", "x"), fy = get("gradp_full", "y"), dr = get("divu_raw", "0");
    o2[j] = {fx.val - wpx.val, fy.val - wpy.val, dr.val - wdu.val,
             fx.err + wpx.err, fy.err + wpy.err, dr.err + wdu.err};
  }
  for (int j = 0; j < m; ++j) {
    const std::string w = ibp[j].c->name + " point " + std::to_string(ibp[j].pi);
    chkibp.report(w + " gradp_full x", o2[j][0], o2[j][3]);
    chkibp.report(w + " gradp_full y", o2[j][1], o2[j][4]);
    chkibp.report(w + " divu_raw", o2[j][2], o2[j][5]);
  }
}

// (5) closed form: a disc inside the support, point at its centre:
// Gamma = [1 - exp(-R^2/h^2) - (R^2/h^2) exp(-b^2)] / P(2, b^2)
void check_closed_form(Check& chk) {
  std::printf("(5) Gamma at the centre of a disc inside the support (closed form)\n");
  struct C {
    double cx, cy, rad, h;
  };
  for (const C& c : {C{0.1, -0.2, 1, 1}, C{0, 0, 0.2, 0.1}, C{0, 0, 0.05, 0.1}}) {
    const Setup S(gaussian(c.h), disc(c.cx, c.cy, c.rad, true), c.cx, c.cy);
    const Res g = S.volume([&](const R& xi, const R& eta, const R& s) { return S.W(xi, eta, s); });
    const R bb = S.K.delta * S.K.delta / S.K.h2, rr = R(c.rad) * R(c.rad) / S.K.h2;
    const R exact = (-expm1(-rr) - rr * S.K.eb2) / boost::math::gamma_p(R(2), bb);
    chk.report("R=" + shortest(c.rad) + " h=" + shortest(c.h) + ": Gamma - closed form",
               g.val - exact, g.err);
  }
}

int selfcheck(const std::vector<Group>& groups, int threads, const std::string& flat_csv,
              bool quick) {
  const double t0 = now_s();
  Check c1, c2, c3, c4, c5;
  check_closed_form(c5);
  check_vertices(c2);
  check_flat(flat_csv, c1);
  if (!quick) check_identities(groups, threads, c3, c4);
  std::printf("summary (largest |difference|):\n");
  std::printf("  (1) flat file            %s\n", fmt(c1.worst, "%.2Qe").c_str());
  std::printf("  (2) vertex alpha/2pi     %s\n", fmt(c2.worst, "%.2Qe").c_str());
  if (!quick) {
    std::printf("  (3) eq. 16, all points   %s\n", fmt(c3.worst, "%.2Qe").c_str());
    std::printf("  (4) integration by parts %s\n", fmt(c4.worst, "%.2Qe").c_str());
  }
  std::printf("  (5) closed-form Gamma    %s\n", fmt(c5.worst, "%.2Qe").c_str());
  std::printf("selfcheck time %.0f s on %d threads\n", now_s() - t0, threads);
  return 0;
}

// n pseudo-random double points x* within delta of the point (px, py) of S that lie in the fluid
// (xorshift64*, seeded by the point's index pi).
std::vector<std::array<double, 2>> nearby_fluid_points(const Setup& S, double px, double py,
                                                       double d, std::size_t pi, int n) {
  unsigned long long state = 0x9E3779B97F4A7C15ull + pi;
  auto uniform = [&]() {  // in [-1, 1)
    state ^= state >> 12;
    state ^= state << 25;
    state ^= state >> 27;
    return double((state * 0x2545F4914F6CDD1Dull) >> 11) / double(1ull << 52) - 1;
  };
  std::vector<std::array<double, 2>> out;
  std::vector<Iv> ivs;
  while (static_cast<int>(out.size()) < n) {
    const double u = uniform(), v = uniform();
    if (u * u + v * v >= 1) continue;
    const double qx = px + d * u, qy = py + d * v;
    ivs.clear();
    S.G.section(R(qx) - S.x0, R(2),
                ivs);  // x* in the fluid: on a fluid interval of its vertical line
    const R e = R(qy) - S.y0;
    if (std::any_of(ivs.begin(), ivs.end(), [&](const Iv& iv) { return iv.lo < e && e < iv.hi; }))
      out.push_back({qx, qy});
  }
  return out;
}

// gamma_check at point pi of case c: the largest |Gamma(x*) - strip Gamma| over its n points.
R gamma_check_point(const CaseDef& c, std::size_t pi, int n) {
  const double px = c.points[pi][0], py = c.points[pi][1], d = c.kernel.delta();
  const Setup S(c.kernel, c.surface, px, py);
  std::unique_ptr<PolygonGammaStar> pg;
  std::unique_ptr<DiscGammaStar> dg;
  if (c.surface.type == SType::Polygon)
    pg = std::make_unique<PolygonGammaStar>(S.K, S.G, g_cd_tol.gamma, g_cd_tol.gamma_ld,
                                            g_cd_tol.all_f128);
  else
    dg = std::make_unique<DiscGammaStar>(S.K, S.G);
  R worst_pt = 0, worst_ld = 0;
  double t_ld = 0, t_128 = 0;
  for (const auto& [qx, qy] : nearby_fluid_points(S, px, py, d, pi, n)) {
    const Setup Q(c.kernel, c.surface, qx, qy);
    const R strip =
        Q.volume([&](const R& xi, const R& eta, const R& s) { return Q.W(xi, eta, s); }).val;
    const R xi = R(qx) - S.x0, eta = R(qy) - S.y0;
    R g;
    double t0 = now_s();
    if (pg) {
      const auto ld = pg->gamma_t<long double>(to_t<long double>(xi), to_t<long double>(eta),
                                               g_cd_tol.gamma_ld);
      t_ld += now_s() - t0;
      t0 = now_s();
      g = pg->gamma_t<R>(xi, eta, g_cd_tol.gamma).first;
      worst_ld = std::max(worst_ld, R(abs(R(ld.first) - strip)));
    } else {
      g = dg->at(xi, eta);
    }
    t_128 += now_s() - t0;
    worst_pt = std::max(worst_pt, R(abs(g - strip)));
  }
  if (pg)
    std::printf(
        "%s point %zu: %d nodes, largest |Gamma* - strip Gamma| %s (float128), %s (long "
        "double); "
        "%.1f us a node (float128), %.1f us (long double)\n",
        c.name.c_str(), pi, n, fmt(worst_pt, "%.2Qe").c_str(), fmt(worst_ld, "%.2Qe").c_str(),
        1e6 * t_128 / n, 1e6 * t_ld / n);
  else
    std::printf(
        "%s point %zu: %d nodes, largest |Gamma* - strip Gamma| %s (float128 table), %.1f us a "
        "node\n",
        c.name.c_str(), pi, n, fmt(worst_pt, "%.2Qe").c_str(), 1e6 * t_128 / n);
  std::fflush(stdout);
  return std::max(worst_pt, worst_ld);
}

// Gamma(x*) of the C forms (PolygonGammaStar, DiscGammaStar) against the 2-D strip Gamma
// (Setup::volume, an independent algorithm) at n pseudo-random double points x* within delta of
// each point of the group's c_forms cases (polygons and drops), with the time a node costs.
int gamma_check(const Group& grp, int n) {
  R worst = 0;
  for (const CaseDef& c : grp.cases) {
    if (!c.c_forms || c.surface.type == SType::Wave) continue;
    for (std::size_t pi = 0; pi < c.points.size(); ++pi)
      if (g_only_point < 0 || static_cast<int>(pi) == g_only_point)
        worst = std::max(worst, gamma_check_point(c, pi, n));
  }
  std::printf("largest difference %s\n", fmt(worst, "%.2Qe").c_str());
  return 0;
}

/// The case of that name in the groups, or none (the development aids' --only-case lookup).
const CaseDef* find_case(const std::vector<Group>& groups, const std::string& name) {
  for (const Group& g : groups)
    for (const CaseDef& c : g.cases)
      if (c.name == name) return &c;
  return nullptr;
}

// development aid (--wave-scan): the wave's Gamma(x*) in long double with the legacy piece rule
// (the committed bench rows) and integrating every piece, against float128 (every piece), at the
// points of the lower offset curve on the crests' verticals in the support of x (where nodes of
// both an outer and an inner split meet), shifted by small steps in xi and eta
int wave_scan(const std::vector<Group>& groups, const std::string& name, int pi) {
  const CaseDef* found = find_case(groups, name);
  if (found == nullptr) return 2;
  const CaseDef& c = *found;
  const Setup S(c.kernel, c.surface, c.points[pi][0], c.points[pi][1]);
  const WaveGammaStar gs(S.K, S.G, g_wave_c_tol.gamma, g_wave_c_tol.gamma_ld);
  const WaveOffset off(S.G, S.K.delta);
  R worst_old = 0, worst_new = 0;
  std::vector<std::pair<std::string, R>> verticals;
  for (const R& v : off.crests()) verticals.push_back({"crest", v});
  for (const R& v : off.cusps()) verticals.push_back({"cusp", v});
  for (const R& v : off.circle_crossings()) verticals.push_back({"offset x support circle", v});
  for (const auto& [what, xc] : verticals) {
    std::vector<R> etas;
    off.etas(xc, etas);
    for (const R& ec : etas) {
      std::printf("%s vertical xi %s, offset point eta %s\n", what.c_str(),
                  fmt(xc, "%.36Qe").c_str(), fmt(ec, "%.36Qe").c_str());
      for (const char* dx : {"0", "1e-19", "-1e-19", "1e-17", "-1e-17", "1e-15", "-1e-15", "1e-12",
                             "-1e-12", "1e-9", "-1e-9"})
        for (const char* dy :
             {"0", "1e-22", "-1e-22", "1e-20", "-1e-20", "1e-18", "-1e-18", "1e-16", "-1e-16"}) {
          const R xi = xc + R(dx), eta = ec + R(dy);
          const long double X = (S.G.x0 + xi).convert_to<long double>(),
                            Y = (S.G.y0 + eta).convert_to<long double>();
          const long double old_ld = gs.at_ld(X, Y, true).first;
          const long double new_ld = gs.at_ld(X, Y, false).first;
          const R f = gs.at_f128(xi, eta, false);
          const R d_old = abs(R(old_ld) - f), d_new = abs(R(new_ld) - f);
          worst_old = std::max(worst_old, d_old);
          worst_new = std::max(worst_new, d_new);
          if (d_old > R("1e-15") || d_new > R("1e-15")) {
            std::printf(
                "  dxi %6s deta %6s: Gamma %s, legacy - float128 %s, every piece - float128 "
                "%s\n",
                dx, dy, fmt(f, "%.20Qe").c_str(), fmt(R(old_ld) - f, "%.2Qe").c_str(),
                fmt(R(new_ld) - f, "%.2Qe").c_str());
            static int traced = 0;
            if (traced++ < 2) {  // the roots and pieces of the first two
              std::fflush(stdout);
              g_probe = true;
              std::fprintf(stderr, "  xi %s eta %s\n", fmt(xi, "%.36Qe").c_str(),
                           fmt(eta, "%.36Qe").c_str());
              gs.at_ld(X, Y, true);
              gs.at_f128(xi, eta, false);
              g_probe = false;
            }
          }
        }
    }
  }
  std::printf("largest |long double - float128|: legacy pieces %s, every piece %s\n",
              fmt(worst_old, "%.2Qe").c_str(), fmt(worst_new, "%.2Qe").c_str());
  return 0;
}

// development aid (--wave-probe XI ETA): the wave's Gamma(x*) at x* = x + (XI, ETA), x a point of a
// wave case, in long double and float128 with their roots and pieces, and the 2-D strip Gamma at x*
// (Setup::volume about x*, an independent algorithm)
int wave_probe(const std::vector<Group>& groups, const std::string& name, int pi, const R& xi,
               const R& eta) {
  const CaseDef* found = find_case(groups, name);
  if (found == nullptr) return 2;
  const CaseDef& c = *found;
  const Setup S(c.kernel, c.surface, c.points[pi][0], c.points[pi][1]);
  const WaveGammaStar gs(S.K, S.G, g_wave_c_tol.gamma, g_wave_c_tol.gamma_ld);
  g_probe = true;
  const auto [gl, el] =
      gs.at_ld((S.G.x0 + xi).convert_to<long double>(), (S.G.y0 + eta).convert_to<long double>());
  const R g128 = gs.at_f128(xi, eta);
  g_probe = false;
  // the strip Gamma about x*: the Setup of the nearest double point, moved to x* exactly
  Setup Q = S;
  Q.G.x0 = S.G.x0 + xi;
  Q.G.y0 = S.G.y0 + eta;
  Q.x0 = Q.G.x0;
  Q.y0 = Q.G.y0;
  std::vector<R> pts = Q.G.crossings(Q.K.delta);
  Q.outer = sorted_inside(pts, -Q.K.delta, Q.K.delta);
  const Res strip = Q.volume([&](const R& a, const R& b, const R& s) { return Q.W(a, b, s); });
  std::printf(
      "x* = (%s, %s)\n  long double %.21Le (est %.2Le)\n  float128    %s\n  strips      %s "
      "(est %s)\n",
      fmt(Q.x0, "%.36Qe").c_str(), fmt(Q.y0, "%.36Qe").c_str(), gl, el, fmt(g128, "%.34Qe").c_str(),
      fmt(strip.val, "%.34Qe").c_str(), fmt(strip.err, "%.2Qe").c_str());
  return 0;
}

// development aid: the outer break points and the sections near them, for one point
int probe(const std::vector<Group>& groups, const std::string& name, int pi) {
  const CaseDef* found = find_case(groups, name);
  if (found == nullptr) return 2;
  const CaseDef& c = *found;
  const Setup S(c.kernel, c.surface, c.points[pi][0], c.points[pi][1]);
  std::vector<Iv> ivs;
  for (std::size_t i = 0; i + 1 < S.outer.size(); ++i) {
    const R a = S.outer[i], b = S.outer[i + 1];
    std::printf("outer piece [%s, %s]\n", fmt(a, "%.30Qe").c_str(), fmt(b, "%.30Qe").c_str());
    for (const R& f :
         {R("1e-30"), R("1e-20"), R("1e-10"), R("0.5"), R(1) - R("1e-10"), R(1) - R("1e-30")}) {
      const R xi = a + f * (b - a);
      const R Y = sqrt((S.K.delta - xi) * (S.K.delta + xi));
      ivs.clear();
      S.G.section(xi, Y, ivs);
      std::printf("  xi = a + %s (b-a): Y %s:", fmt(f, "%.0Qe").c_str(), fmt(Y, "%.6Qe").c_str());
      for (const Iv& iv : ivs)
        std::printf(" [%s, %s] (len %s)", fmt(iv.lo, "%.6Qe").c_str(), fmt(iv.hi, "%.6Qe").c_str(),
                    fmt(iv.hi - iv.lo, "%.3Qe").c_str());
      std::printf("\n");
    }
  }
  for (const Piece& p : S.pieces)
    std::printf("surface piece [%s, %s], %zu splits\n", fmt(p.a, "%.20Qe").c_str(),
                fmt(p.b, "%.20Qe").c_str(), p.splits.size());
  return 0;
}

void usage() {
  std::fprintf(stderr,
               "usage: fsq_curved_reference --group NAME [--threads N] [--out DIR]   writes "
               "DIR/curved_NAME.csv\n"
               "       fsq_curved_reference --all [--threads N] [--out DIR]          every group + "
               "curved_cases.json\n"
               "       fsq_curved_reference --json [--out DIR]                        only "
               "DIR/curved_cases.json\n"
               "       fsq_curved_reference --list\n"
               "       fsq_curved_reference --figure3 [--points N] [--threads N] [--out DIR]   "
               "DIR/fig03_curved_reference.csv\n"
               "       fsq_curved_reference --selfcheck [--quick] [--flat FILE] [--threads N]\n"
               "options: --tol-outer X --tol-inner X --max-levels N\n"
               "development: --only-point I, --only-case NAME, --wave-c-tol OUTER INNER GAMMA, "
               "--probe CASE [--only-point I] (break points and sections),\n"
               "             --cd-tol OUTER INNER GAMMA (a polygon's C forms),\n"
               "             --cd-gamma-f128 (a polygon's Gamma(x*) in float128 everywhere),\n"
               "             --group NAME --gamma-check N (Gamma(x*) against strips),\n"
               "             --wave-legacy-pieces (the wave's Gamma(x*) as in bench's rows),\n"
               "             --wave-scan, --wave-probe XI ETA (the wave's Gamma(x*)),\n"
               "             FSQ_REF_DEBUG=1 (trace of the outer pieces)\n"
               "DIR defaults to reference_data (run from the repository root)\n");
}

// The command line: what to run and with which options (the tolerances and development aids
// go straight into the globals they set).
struct Cli {
  std::string group, flat_csv = "reference_data/flat_gaussian_h1_b3.csv", probe_case;
  int threads = 1;
  bool all = false, list = false, check = false, json = false, quick = false, fig3 = false;
  int fig3_points = 241, gamma_check_n = 0;
  bool wave_scan_mode = false;
  std::string wave_probe_xi;
  std::string wave_probe_eta;
};

// -1 when the command line is complete, else the exit code (0 after --help, 2 on an error).
int parse_cli(int argc, char** argv, Cli& cli) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        usage();
        std::exit(2);
      }
      return argv[++i];
    };
    if (a.rfind("--tol-", 0) == 0 || a == "--max-levels")
      g_extra_args.append(" ").append(a).append(" ").append(i + 1 < argc ? argv[i + 1] : "");
    if (a == "--wave-c-tol" || a == "--cd-tol")
      for (int j = 0; j < 4 && i + j < argc; ++j) g_extra_args.append(" ").append(argv[i + j]);
    if (a == "--cd-gamma-f128" || a == "--wave-legacy-pieces") g_extra_args.append(" ").append(a);
    if (a == "--group")
      cli.group = next();
    else if (a == "--all")
      cli.all = true;
    else if (a == "--json")
      cli.json = true;
    else if (a == "--list")
      cli.list = true;
    else if (a == "--figure3")
      cli.fig3 = true;
    else if (a == "--points")
      cli.fig3_points = std::atoi(next().c_str());
    else if (a == "--selfcheck")
      cli.check = true;
    else if (a == "--quick")
      cli.quick = true;
    else if (a == "--flat")
      cli.flat_csv = next();
    else if (a == "--threads")
      cli.threads = std::atoi(next().c_str());
    else if (a == "--out")
      g_out_dir = next();
    else if (a == "--tol-outer")
      g_tol.outer = R(next());
    else if (a == "--tol-inner")
      g_tol.inner = R(next());
    else if (a == "--max-levels")
      g_tol.max_levels = std::strtoul(next().c_str(), nullptr, 10);
    else if (a == "--only-point")
      g_only_point = std::atoi(next().c_str());
    else if (a == "--only-case")
      g_only_case = next();
    else if (a == "--wave-c-tol") {  // development: outer, inner and Gamma(x*) tolerances of the
                                     // wave's C forms
      g_wave_c_tol.outer = R(next());
      g_wave_c_tol.inner = R(next());
      g_wave_c_tol.gamma_ld = std::strtold(next().c_str(), nullptr);
    } else if (a == "--cd-tol") {  // a polygon's C forms: outer, inner, Gamma(x*) (long double)
      g_cd_tol.outer = R(next());
      g_cd_tol.inner = R(next());
      g_cd_tol.gamma_ld = std::strtold(next().c_str(), nullptr);
    } else if (a == "--cd-gamma-f128")
      g_cd_tol.all_f128 = true;  // validation
    else if (a == "--gamma-check")
      cli.gamma_check_n = std::atoi(next().c_str());
    else if (a == "--wave-legacy-pieces")
      g_wave_legacy_pieces = true;
    else if (a == "--wave-scan")
      cli.wave_scan_mode = true;
    else if (a == "--wave-probe") {
      cli.wave_probe_xi = next();
      cli.wave_probe_eta = next();
    } else if (a == "--probe")
      cli.probe_case = next();
    else if (a == "-h" || a == "--help") {
      usage();
      return 0;
    } else {
      usage();
      return 2;
    }
  }
  return -1;
}

void list_groups(const std::vector<Group>& groups) {
  for (const Group& g : groups) {
    std::size_t n = 0;
    for (const CaseDef& c : g.cases) n += c.points.size();
    std::printf("%-14s %2zu points  %s\n", g.name.c_str(), n, g.what.c_str());
  }
}

int run(Cli cli) {
  if (cli.threads < 1) cli.threads = 1;
  const auto groups = all_groups();
  if (cli.list) {
    list_groups(groups);
    return 0;
  }
  if (cli.check) return selfcheck(groups, cli.threads, cli.flat_csv, cli.quick);
  if (cli.fig3) return run_fig3(std::max(cli.fig3_points, 2), cli.threads);
  if (!cli.probe_case.empty()) return probe(groups, cli.probe_case, std::max(g_only_point, 0));
  if (cli.wave_scan_mode)
    return wave_scan(groups, g_only_case.empty() ? "bench_wave" : g_only_case,
                     std::max(g_only_point, 0));
  if (!cli.wave_probe_xi.empty())
    return wave_probe(groups, g_only_case.empty() ? "bench_wave" : g_only_case,
                      std::max(g_only_point, 0), R(cli.wave_probe_xi), R(cli.wave_probe_eta));
  if (cli.json) return write_json(groups);
  if (cli.all) {
    int rc = write_json(groups);
    for (const Group& g : groups) rc |= run_group(g, cli.threads);
    return rc;
  }
  for (const Group& g : groups)
    if (g.name == cli.group)
      return cli.gamma_check_n > 0 ? gamma_check(g, cli.gamma_check_n) : run_group(g, cli.threads);
  std::fprintf(stderr, "unknown group '%s' (use --list)\n", cli.group.c_str());
  usage();
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Cli cli;
  const int rc = parse_cli(argc, argv, cli);
  return rc >= 0 ? rc : run(cli);
}
