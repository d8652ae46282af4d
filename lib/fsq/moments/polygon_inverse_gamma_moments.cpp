#include "fsq/moments/polygon_inverse_gamma_moments.hpp"

#include <algorithm>
#include <boost/math/special_functions/owens_t.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>
#include <utility>
#include <vector>

#include "fsq/moments/detail/polar_band_moments.hpp"
#include "fsq/moments/support_moments.hpp"

namespace fsq {
namespace {

constexpr double kPi = std::numbers::pi;

Vec2 add(Vec2 a, Vec2 b) { return {a[0] + b[0], a[1] + b[1]}; }
Vec2 scale(double s, Vec2 a) { return {s * a[0], s * a[1]}; }

struct Segment {
  Vec2 a, b;
};
struct Circle {
  Vec2 c;
  double rho;
};

double distance_to_segment(Vec2 p, const Segment& s) { return edge_foot(s.a, s.b, p).distance; }

void intersect(const Segment& s, const Segment& t, std::vector<Vec2>& out) {
  const Vec2 d = sub(s.b, s.a), e = sub(t.b, t.a), w = sub(t.a, s.a);
  const double den = cross(d, e);
  if (den == 0.0) return;  // parallel: their common points (if any) are endpoints, added anyway
  const double u = cross(w, e) / den, v = cross(w, d) / den;
  if (u >= 0 && u <= 1 && v >= 0 && v <= 1) out.push_back(add(s.a, scale(u, d)));
}

void intersect(const Segment& s, const Circle& c, std::vector<Vec2>& out) {
  const Vec2 d = sub(s.b, s.a), p = sub(s.a, c.c);
  const double A = dot(d, d), B = dot(p, d), C = dot(p, p) - c.rho * c.rho;
  const double disc = B * B - A * C;
  if (disc < 0) return;
  const double q = -B - std::copysign(std::sqrt(disc), B);
  for (double u : {q / A, q != 0.0 ? C / q : 0.0})
    if (u >= 0 && u <= 1) out.push_back(add(s.a, scale(u, d)));
}

void intersect(const Circle& a, const Circle& b, std::vector<Vec2>& out) {
  const Vec2 d = sub(b.c, a.c);
  const double D = norm(d);
  if (D == 0.0 || D > a.rho + b.rho || D < std::abs(a.rho - b.rho)) return;
  const double along = (D * D + a.rho * a.rho - b.rho * b.rho) / (2 * D);
  const double across = std::sqrt(std::max(a.rho * a.rho - along * along, 0.0));
  const Vec2 u = scale(1 / D, d), mid = add(a.c, scale(along, u));
  out.push_back({mid[0] - across * u[1], mid[1] + across * u[0]});
  out.push_back({mid[0] + across * u[1], mid[1] - across * u[0]});
}

// Parameters t in (0, t_max) where x + t e meets the curve.
void ray_crossings(Vec2 x, Vec2 e, const Segment& s, double t_max, std::vector<double>& out) {
  const Vec2 d = sub(s.b, s.a), w = sub(s.a, x);
  const double den = cross(e, d);
  if (den == 0.0) return;
  const double t = cross(w, d) / den, u = cross(w, e) / den;
  if (u >= 0 && u <= 1 && t > 0 && t < t_max) out.push_back(t);
}

void ray_crossings(Vec2 x, Vec2 e, const Circle& c, double t_max, std::vector<double>& out) {
  const Vec2 p = sub(x, c.c);
  const double B = dot(p, e), C = dot(p, p) - c.rho * c.rho, disc = B * B - C;
  if (disc < 0) return;
  const double q = -B - std::copysign(std::sqrt(disc), B);
  for (double t : {q, q != 0.0 ? C / q : 0.0})
    if (t > 0 && t < t_max) out.push_back(t);
}

// 1 - Gamma(x*) inside a polygon for the Gaussian (B1), W = A (e^{-r^2/h^2} - E), E = e^{-b^2}, in
// closed form. The cone decomposition about x* (support_moments.hpp) gives 1 - Gamma = sum over the
// sides of int Rbar_0(rho) dtheta over the part of the side inside the support, Rbar_0(rho) =
// int_rho^delta r W dr = A [h^2/2 (e^{-rho^2/h^2} - E) - E (delta^2 - rho^2)/2]. On a side at
// signed distance c (x* on its fluid side: c > 0), with s along it from the foot of x* and
// phi = atan(s/|c|), rho = |c| sec phi and dtheta = sign(c) dphi, so that
//   int e^{-c^2 sec^2 phi / h^2} dphi = int e^{-(c/h)^2 (1 + a^2)} da / (1 + a^2) = 2 pi [T(sqrt2
//   |c|/h, a)]
// (Owen's T function, Boost) between a = s1/|c| and s2/|c|, and int sec^2 phi dphi = (s2 - s1)/|c|:
//   side = sign(c) A [pi h^2 dT - E/2 ((h^2 + delta^2) dphi - |c| (s2 - s1))].
// Owen's T runs in double (Boost's default promotes a double argument to long double, several
// times slower, and the T values are most of a polygon Gamma). Its error is then absolute: at
// most 7.2e-17 (0.33 eps) over 2e5 random (h, a), |a| from 1e-6 to 50 and h up to 3 sqrt2
// (against float128 Owen's T; the promoted one 1.4e-17), so the bound allows 2 eps absolute a
// T value.
// The error: a rounding bound, 16 eps times the terms' magnitudes plus the two T values' 2 eps
// each, times A pi h^2.
PolygonGammaComplement gaussian_polygon_complement(const GaussianKernel& k,
                                                   const std::vector<FrameSide>& sides, Vec2 p) {
  using OwensPolicy = boost::math::policies::policy<boost::math::policies::promote_double<false>>;
  constexpr double kEps = std::numeric_limits<double>::epsilon(), kOwensTAbs = 2 * kEps;
  const double h = k.h(), delta = k.support(), E = k.tail(), A = k.normalisation();
  const double hT = std::sqrt(2.0) / h;
  double sum = 0.0, magnitude = 0.0, owens = 0.0;
  for (const FrameSide& side : sides) {
    const double c =
        side.c_at(p);  // > 0: p on the left (the fluid side of a counter-clockwise side)
    const double ac = std::abs(c);
    if (!(ac < delta) || ac == 0.0) continue;
    const double half = std::sqrt((delta - ac) * (delta + ac));  // the chord's half length
    const double foot = side.s_at(p);                            // p's foot along the side
    const double s1 = std::max(side.s0 - foot, -half), s2 = std::min(side.s1 - foot, half);
    if (!(s2 > s1)) continue;
    const double a1 = s1 / ac, a2 = s2 / ac;
    const double dT = boost::math::owens_t(hT * ac, a2, OwensPolicy()) -
                      boost::math::owens_t(hT * ac, a1, OwensPolicy());
    const double dphi = std::atan(a2) - std::atan(a1);
    const double t1 = kPi * h * h * dT, t2 = 0.5 * E * (h * h + delta * delta) * dphi,
                 t3 = 0.5 * E * ac * (s2 - s1);
    sum += std::copysign(A * (t1 - t2 + t3), c);
    magnitude += A * (std::abs(t1) + std::abs(t2) + std::abs(t3));
    owens += A * kPi * h * h * 2 * kOwensTAbs;
  }
  return {sum, 16 * kEps * magnitude + owens, magnitude};
}

/// The loci where Gamma(x*) is not smooth, and the sides, near x: everything in x's frame.
struct Loci {
  std::vector<FrameSide> reach;   ///< the sides within 2 delta of x (Gamma(x*) needs no others)
  std::vector<Segment> segments;  ///< the sides and the offset segments within delta of x
  std::vector<Circle> circles;    ///< the circles about the vertices near x
  std::vector<Vec2> event_points;
};

/// The sides, and for every radius rho (delta, the kernel's breakpoints) the offset segments and
/// the circles about the vertices, from the frame at x (polygon_frame.hpp): only those within
/// delta of x matter. A side is cut to the frame's reach: its parts beyond lie outside every
/// support met here, and its local ends stay offsets of the support's size.
Loci polygon_loci(const PolygonFrame& frame, const std::vector<double>& radii, double delta,
                  bool convex) {
  Loci out;
  const Vec2 x{0.0, 0.0};
  const double lim = frame.reach();
  for (const FrameSide& side : frame.sides()) {
    const double s0 = std::max(side.s0, -lim), s1 = std::min(side.s1, lim);
    if (!(s1 > s0)) continue;
    const Segment local{side.point(s0), side.point(s1)};
    const bool vertex = side.s0 >= -lim;  // the side's start is its vertex, not a cut
    const double distance = distance_to_segment(x, local);
    if (distance <= 2 * delta) out.reach.push_back(side);
    if (distance <= delta) out.segments.push_back(local);
    if (vertex && norm(local.a) <= delta) out.event_points.push_back(local.a);
    const Vec2 n{-side.line.e[1], side.line.e[0]};  // inward (counter-clockwise polygon)
    for (double rho : radii) {
      // inward; outward too for a concave polygon, whose fluid also lies behind some sides
      for (double sign : {1.0, -1.0}) {
        if (sign < 0 && convex) continue;
        const Segment offset{add(local.a, scale(sign * rho, n)),
                             add(local.b, scale(sign * rho, n))};
        if (distance_to_segment(x, offset) > delta) continue;
        out.segments.push_back(offset);
        for (Vec2 end : {offset.a, offset.b})
          if (norm(end) <= delta) out.event_points.push_back(end);
      }
      const Circle corner{local.a, rho};
      if (vertex && std::abs(norm(corner.c) - rho) <= delta) out.circles.push_back(corner);
    }
  }
  return out;
}

/// Angular events about x: directions to the event points, to every intersection of two curves,
/// of the tangents to the locus circles, and of the lines through x; sorted, spanning 2 pi.
std::vector<double> angular_events(Loci& loci, const std::vector<double>& radii, double delta) {
  const Vec2 x{0.0, 0.0};
  std::vector<Circle> all_circles = loci.circles;
  for (double r : radii) all_circles.push_back({x, r});
  const auto& segments = loci.segments;
  auto& event_points = loci.event_points;
  for (std::size_t a = 0; a < segments.size(); ++a) {
    for (std::size_t b = a + 1; b < segments.size(); ++b)
      intersect(segments[a], segments[b], event_points);
    for (const Circle& c : all_circles) intersect(segments[a], c, event_points);
  }
  for (std::size_t a = 0; a < all_circles.size(); ++a)
    for (std::size_t b = a + 1; b < all_circles.size(); ++b)
      intersect(all_circles[a], all_circles[b], event_points);
  std::vector<double> events;
  const double near = 1e-14 * delta;
  for (Vec2 p : event_points) {
    const double r = norm(p);
    if (r > near && r <= delta * (1 + 1e-12)) events.push_back(std::atan2(p[1], p[0]));
  }
  for (const Circle& c : loci.circles) {
    const double D = norm(c.c);
    if (D > c.rho && std::sqrt((D - c.rho) * (D + c.rho)) <= delta) {
      const double towards = std::atan2(c.c[1], c.c[0]), half = std::asin(c.rho / D);
      events.push_back(towards - half);
      events.push_back(towards + half);
    }
  }
  for (const Segment& s : segments) {
    const Vec2 d = sub(s.b, s.a);
    if (std::abs(cross(d, sub(x, s.a))) <= near * norm(d)) {
      events.push_back(std::atan2(d[1], d[0]));
      events.push_back(std::atan2(-d[1], -d[0]));
    }
  }
  if (events.empty()) events.push_back(0.0);
  const double theta0 = *std::min_element(events.begin(), events.end());
  for (double& t : events) t = theta0 + std::fmod(t - theta0 + 4 * kPi, 2 * kPi);
  events.push_back(theta0 + 2 * kPi);
  std::sort(events.begin(), events.end());
  return events;
}

/// Above this 1 - Gamma (Gamma below 0.2) the closed form loses more than two bits of Gamma.
constexpr double kClosedFormComplement = 0.8;

template <RadialKernel K>
InverseGammaMoments compute(const K& k, const AnyKernel& kernel, const PolygonSurface& polygon,
                            Vec2 x, const MomentTable& mu_dW, int order, double rel_tol) {
  InverseGammaMoments out;
  out.nu = MomentTable(order);
  const double delta = k.support();
  // everything in x's frame: x* = x + p enters as the offset p
  const std::shared_ptr<const PolygonFrame> frame = locate(polygon, x, delta).polygon;
  std::vector<double> radii{delta};
  for (double r : k.breakpoints()) radii.push_back(r);
  Loci loci = polygon_loci(*frame, radii, delta, convex_fluid(polygon));
  const std::vector<double> events = angular_events(loci, radii, delta);

  // The band integral (polar_band_moments.hpp) with this polygon's crossings, band and Gamma:
  // 1 - Gamma(x*) in closed form for the Gaussian, else by the cone decomposition
  const Vec2 origin{0.0, 0.0};
  PolarBand band;
  band.crossings = [&](Vec2 e, std::vector<double>& cuts) {
    for (const Segment& s : loci.segments) ray_crossings(origin, e, s, delta, cuts);
    for (const Circle& c : loci.circles) ray_crossings(origin, e, c, delta, cuts);
  };
  band.in_band = [&](Vec2 p) {
    const FrameNearest near = frame->nearest(p);
    return near.side != nullptr && near.distance < delta && frame->inside(p);
  };
  auto cone_decomposition = [&](Vec2 p) {
    const SupportMoments g = support_moments(kernel, frame, p, MomentOrders{0, -1, -1}, rel_tol);
    out.evaluations += g.evaluations;
    out.converged = out.converged && g.converged;
    return GammaStar::from_gamma(g.W.value(0, 0), g.W.error(0, 0));
  };
  band.gamma_star = [&](Vec2 p) {
    if constexpr (std::is_same_v<K, GaussianKernel>) {
      const PolygonGammaComplement g = gaussian_polygon_complement(k, loci.reach, p);
      // in a thin wedge or slab the closed form's 1 - Gamma nearly cancels the full disc: Gamma
      // from the cone decomposition's direct form keeps its own digits (phi ~ 1/Gamma)
      if (g.value > kClosedFormComplement) return cone_decomposition(p);
      return GammaStar::from_complement(g.value, g.error);
    } else {
      return cone_decomposition(p);
    }
  };
  polar_band_moments(k, origin, events, band, mu_dW, order, rel_tol, out);
  return out;
}

}  // namespace

PolygonGammaComplement polygon_gamma_complement(const GaussianKernel& kernel,
                                                const PolygonFrame& frame, Vec2 p) {
  return gaussian_polygon_complement(kernel, frame.sides(), p);
}

PolygonGammaComplement polygon_gamma_complement(const GaussianKernel& kernel,
                                                const PolygonSurface& polygon, Vec2 x) {
  return gaussian_polygon_complement(
      kernel, PolygonFrame(polygon.vertices, x, 2 * kernel.support()).sides(), {0.0, 0.0});
}

InverseGammaMoments polygon_inverse_gamma_moments(const AnyKernel& kernel,
                                                  const PolygonSurface& polygon, Vec2 x,
                                                  const MomentTable& mu_dW, int order,
                                                  double rel_tol) {
  return std::visit(
      [&](const auto& k) { return compute(k, kernel, polygon, x, mu_dW, order, rel_tol); }, kernel);
}

}  // namespace fsq
