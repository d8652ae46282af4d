// A polygon, vertices counter-clockwise, fluid inside: seen from x through its frame
// (polygon_frame.hpp), every side's offsets from the exact inputs; its loci of Gamma(x*) are the
// offset segments and the circles about the vertices.
#include <optional>

#include "fsq/geometry/detail/surfaces.hpp"
#include "fsq/numerics/exact_offsets.hpp"

namespace fsq {
namespace detail {
namespace {

/// The sign of (b - a) x (c - a), exact (exact_offsets.hpp): a polygon far from the origin
/// or with long sides is judged as the same polygon at the origin.
int orientation(Vec2 a, Vec2 b, Vec2 c) {
  const double o = cross(exact_offset(b, a), exact_offset(c, a)).hi;
  return (o > 0) - (o < 0);
}

bool segments_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const int d1 = orientation(a, b, c), d2 = orientation(a, b, d);
  const int d3 = orientation(c, d, a), d4 = orientation(c, d, b);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  auto on = [](Vec2 p, Vec2 q, Vec2 r, int o) {  // r on segment pq, given collinear (o = 0)
    return o == 0 && std::min(p[0], q[0]) <= r[0] && r[0] <= std::max(p[0], q[0]) &&
           std::min(p[1], q[1]) <= r[1] && r[1] <= std::max(p[1], q[1]);
  };
  return on(a, b, c, d1) || on(a, b, d, d2) || on(c, d, a, d3) || on(c, d, b, d4);
}

/// Twice the signed area, from the exact offsets of the vertices from the first one.
double signed_area(const PolygonSurface& p) {
  DoubleDouble a;
  const std::size_t n = p.vertices.size();
  const Vec2 o = p.vertices[0];
  for (std::size_t i = 1; i + 1 < n; ++i)
    a = a + cross(exact_offset(p.vertices[i], o), exact_offset(p.vertices[i + 1], o));
  return a.value();
}

/// Why adjacent sides at vertex k fold back on each other (a 0 or 360 degree corner), or nothing.
std::optional<std::string> fold_back(const PolygonSurface& p, std::size_t k) {
  const std::size_t n = p.vertices.size();
  const Vec2 v = p.vertices[k], prev = p.vertices[(k + n - 1) % n], next = p.vertices[(k + 1) % n];
  if (orientation(v, prev, next) == 0 && dot(sub(prev, v), sub(next, v)) > 0)
    return "sides meeting at vertex " + std::to_string(k) + " fold back on each other";
  return std::nullopt;
}

/// The interior angle at the vertex where side `in` ends and side `out` starts: from out's
/// direction counter-clockwise to in's reversed (their unit vectors in *from and *to).
double frame_corner(const FrameSide& in, const FrameSide& out, Vec2* from, Vec2* to) {
  *from = out.line.e;
  *to = {-in.line.e[0], -in.line.e[1]};
  double alpha = std::atan2(cross(*from, *to), dot(*from, *to));
  if (alpha <= 0) alpha += 2 * kPi;
  return alpha;
}

/// On the boundary at p: at a corner (its sector the interior angle) or on a side (a half-turn).
void boundary_sector(const PolygonFrame& frame, Vec2 p, const FrameNearest& near, double snap,
                     Location& loc) {
  loc.kind = Location::Kind::boundary;
  const int n = int(frame.vertex_count());
  for (const FrameSide& out : frame.sides()) {
    const double to_start = std::hypot(out.s0 - out.s_at(p), out.c_at(p));
    const FrameSide* in = frame.side((out.index + n - 1) % n);
    if (to_start <= snap && in != nullptr) {
      loc.vertex = out.index;
      loc.distance = to_start;
      loc.sector_angle = frame_corner(*in, out, &loc.sector_from, &loc.sector_to);
      return;
    }
  }
  loc.edge = near.side->index;
  loc.sector_from = near.side->line.e;
  loc.sector_to = {-loc.sector_from[0], -loc.sector_from[1]};
  loc.sector_angle = kPi;
}

/// locate() at p in a polygon's frame: every distance from the exact inputs, so that only a
/// point within 1e-14 delta of the boundary is snapped onto it; one outside by at most
/// `rounding` (its coordinates' rounding) is on the surface at its exact position.
Location frame_location(const std::shared_ptr<const PolygonFrame>& frame, Vec2 p, double delta,
                        double rounding) {
  Location loc;
  loc.polygon = frame;
  const bool origin = is_centre(p);
  const FrameNearest near = origin ? frame->origin_nearest() : frame->nearest(p);
  auto inside = [&] { return origin ? frame->origin_inside() : frame->inside(p); };
  if (near.side == nullptr || !(near.distance < frame->reach() - norm(p))) {
    loc.distance = near.side == nullptr ? frame->far_distance() : near.distance;
    loc.kind = inside() ? Location::Kind::inside : Location::Kind::outside;
    return loc;
  }
  loc.distance = near.distance;
  const double snap = 1e-14 * delta;
  if (near.distance > snap) {
    if (inside()) return loc;
    // (a point meant to be on a slanted side; the moments are those of its exact position,
    // winding number 0 around it)
    loc.kind = near.distance <= rounding ? Location::Kind::boundary : Location::Kind::outside;
    loc.resolved_outside = near.distance <= rounding;
    return loc;
  }
  boundary_sector(*frame, p, near, snap, loc);
  return loc;
}

/// The rounding of the centre's and its nearest side's coordinates: what a point meant to be on
/// that side misses it by (a far vertex does not blur the distance).
double centre_rounding(const PolygonSurface& s, const PolygonFrame& frame, Vec2 x, double delta) {
  const FrameNearest& near = frame.origin_nearest();
  double scale = 0.0;
  if (near.side != nullptr) {
    const std::size_t n = s.vertices.size(), i = std::size_t(near.side->index);
    const Vec2 a = s.vertices[i], b = s.vertices[(i + 1) % n];
    scale = std::max({std::abs(a[0]), std::abs(a[1]), std::abs(b[0]), std::abs(b[1])});
  }
  return snap_distance(x, scale, delta);
}

/// A side of the frame seen from p (its corner's sides start exactly at a corner p sits on).
CurvePiece frame_piece(const FrameSide& side, Vec2 centre, const Location& where, bool on, int n) {
  const int i = side.index, j = (i + 1) % n;
  const bool at_vertex = where.vertex >= 0;
  const double c = side.c_at(centre), s = side.s_at(centre);
  const bool touches = i == where.edge || i == where.vertex || j == where.vertex;
  CurvePiece piece;
  piece.shape = SegmentPiece{side.line.e, on && touches ? 0.0 : c};
  piece.t0 = on && i == where.vertex ? 0.0 : side.s0 - s;
  piece.t1 = on && j == where.vertex ? 0.0 : side.s1 - s;
  piece.anchor_distance = std::abs(std::get<SegmentPiece>(piece.shape).c);
  if (piece.t0 < 0 && piece.t1 > 0 && !(on && touches && at_vertex)) piece.nearest = {0.0};
  return piece;
}

std::vector<CurvePiece> frame_pieces(const PolygonFrame& frame, Vec2 p, double delta,
                                     const Location& where) {
  const bool on = where.kind == Location::Kind::boundary && !where.resolved_outside;
  const Vec2 centre = where.vertex >= 0 ? frame.vertex(where.vertex) : p;
  std::vector<CurvePiece> out;
  for (const FrameSide& side : frame.sides()) {
    const double c = side.c_at(centre), s = side.s_at(centre);
    const double t0 = side.s0 - s, t1 = side.s1 - s;
    const double distance = t0 > 0 ? std::hypot(t0, c) : t1 < 0 ? std::hypot(t1, c) : std::abs(c);
    if (distance >= delta) continue;
    out.push_back(frame_piece(side, centre, where, on, int(frame.vertex_count())));
  }
  return out;
}

// ---- the loci of Gamma(x*) -----------------------------------------------------------------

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

/// The loci where Gamma(x*) is not smooth, and the sides, near x: everything in x's frame.
struct Loci {
  std::vector<Segment> segments;  ///< the sides and the offset segments within delta of x
  std::vector<Circle> circles;    ///< the circles about the vertices near x
  std::vector<Vec2> event_points;
};

/// The sides, and for every radius rho (delta, the kernel's breakpoints) the offset segments and
/// the circles about the vertices, from the frame at x: only those within delta of x matter. A
/// side is cut to the frame's reach: its parts beyond lie outside every support met here, and its
/// local ends stay offsets of the support's size.
Loci polygon_loci(const PolygonFrame& frame, std::span<const double> radii, double delta,
                  bool convex) {
  Loci out;
  const Vec2 x{0.0, 0.0};
  const double lim = frame.reach();
  for (const FrameSide& side : frame.sides()) {
    const double s0 = std::max(side.s0, -lim), s1 = std::min(side.s1, lim);
    if (!(s1 > s0)) continue;
    const Segment local{side.point(s0), side.point(s1)};
    const bool vertex = side.s0 >= -lim;  // the side's start is its vertex, not a cut
    if (distance_to_segment(x, local) <= delta) out.segments.push_back(local);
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
std::vector<double> angular_events(Loci& loci, std::span<const double> radii, double delta) {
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

// ---- the view ------------------------------------------------------------------------------

class PolygonView final : public LocalSurface {
 public:
  PolygonView(const PolygonSurface& polygon, const Surface& any, Vec2 x, double delta)
      : LocalSurface(any, x, delta),
        polygon_(polygon),
        frame_(std::make_shared<const PolygonFrame>(polygon.vertices, x,
                                                    kPolygonFrameReach * delta)) {}

  Location locate(Vec2 p) const override {
    const double delta = support();
    const double rounding = is_centre(p) ? centre_rounding(polygon_, *frame_, centre(), delta)
                                         : 8 * kEps * (norm(p) + delta);
    return frame_location(frame_, p, delta, rounding);
  }
  std::vector<CurvePiece> pieces(Vec2 p, const Location& where) const override {
    return frame_pieces(*frame_, p, support(), where);
  }
  bool in_band(Vec2 p) const override {
    const FrameNearest near = frame_->nearest(p);
    return near.side != nullptr && near.distance < support() && frame_->inside(p);
  }
  BandLoci band_loci(std::span<const double> radii) const override {
    const double delta = support();
    Loci loci = polygon_loci(*frame_, radii, delta, convex_fluid(polygon_));
    BandLoci out;
    out.events = angular_events(loci, radii, delta);
    out.crossings = [loci = std::move(loci), delta](Vec2 e, std::vector<double>& cuts) {
      const Vec2 origin{0.0, 0.0};
      for (const Segment& s : loci.segments) ray_crossings(origin, e, s, delta, cuts);
      for (const Circle& c : loci.circles) ray_crossings(origin, e, c, delta, cuts);
    };
    return out;
  }

 private:
  const PolygonSurface& polygon_;
  std::shared_ptr<const PolygonFrame> frame_;
};

}  // namespace

std::unique_ptr<const LocalSurface> seen_from(const PolygonSurface& s, const Surface& any, Vec2 x,
                                              double delta) {
  return std::make_unique<const PolygonView>(s, any, x, delta);
}

void pass_view(const PolygonSurface& s, const Surface& any, Vec2 x, double delta,
               const ViewCallback& f) {
  f(PolygonView(s, any, x, delta));
}

bool in_fluid(const PolygonSurface& s, Vec2 x, double delta) {
  const auto frame =
      std::make_shared<const PolygonFrame>(s.vertices, x, kPolygonFrameReach * delta);
  const double rounding = centre_rounding(s, *frame, x, delta);
  return frame_location(frame, {0.0, 0.0}, delta, rounding).kind != Location::Kind::outside;
}

bool convex_fluid(const PolygonSurface& s) {
  const std::size_t n = s.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = s.vertices[i], b = s.vertices[(i + 1) % n], c = s.vertices[(i + 2) % n];
    if (orientation(a, b, c) < 0) return false;
  }
  return true;
}

double length_scale(const PolygonSurface& s) {
  double m = 0;
  for (const auto& v : s.vertices) m = std::max(m, std::abs(v[0]) + std::abs(v[1]));
  return m;
}

}  // namespace detail

std::string polygon_problem(const PolygonSurface& p) {
  const std::size_t n = p.vertices.size();
  if (n < 3) return "a polygon needs at least 3 vertices, got " + std::to_string(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = p.vertices[i], b = p.vertices[(i + 1) % n];
    if (!std::isfinite(a[0]) || !std::isfinite(a[1]))
      return "vertex " + std::to_string(i) + " is not finite";
    if (a == b)
      return "vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % n) + " coincide";
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) {
        // adjacent sides meet at their common vertex only
        if (auto fold = detail::fold_back(p, j == i + 1 ? j : i)) return *fold;
        continue;
      }
      if (detail::segments_intersect(p.vertices[i], p.vertices[(i + 1) % n], p.vertices[j],
                                     p.vertices[(j + 1) % n]))
        return "sides " + std::to_string(i) + " and " + std::to_string(j) +
               " intersect: the polygon is not simple";
    }
  }
  if (detail::signed_area(p) <= 0)
    return "vertices are clockwise: list them counter-clockwise (fluid inside)";
  return {};
}

}  // namespace fsq
