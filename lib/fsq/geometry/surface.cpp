#include "fsq/geometry/surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "fsq/numerics/exact_offsets.hpp"

namespace fsq {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = std::numbers::pi;

Vec2 unit(Vec2 a) {
  const double n = norm(a);
  return {a[0] / n, a[1] / n};
}

/// Distance below which a centre counts as on the surface: what double precision cannot
/// resolve for coordinates of size |x| + L, and at least 1e-14 of the support.
double snap_distance(Vec2 x, double scale, double delta) {
  return std::max(8 * kEps * (std::abs(x[0]) + std::abs(x[1]) + scale), 1e-14 * delta);
}

// ---- disc ----------------------------------------------------------------------------------

/// R - D, D = |x - centre|, from R^2 - D^2 in 113-bit arithmetic (the differences and squares of
/// doubles are exact there): a centre within a small support of a large drop (h = 1e-6 R) would
/// otherwise see its distance to the surface with an error eps R, not eps |R - D|.
double disc_gap(const DiscSurface& d, Vec2 x, double D) {
  const __float128 dx = __float128(x[0]) - d.centre[0], dy = __float128(x[1]) - d.centre[1];
  const __float128 R = d.radius;
  return double((R * R - (dx * dx + dy * dy)) / (R + __float128(D)));
}

// ---- polygon -------------------------------------------------------------------------------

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

SegmentPiece segment(Vec2 e, Vec2 a, Vec2 x, double* s0) {
  *s0 = dot(e, sub(a, x));
  return {e, cross(e, sub(x, a))};
}

CurvePiece make_segment_piece(Vec2 a, Vec2 b, Vec2 x, bool on_line) {
  const Vec2 d = sub(b, a);
  const double L = norm(d);
  const Vec2 e{d[0] / L, d[1] / L};
  CurvePiece piece;
  // the offsets from x taken to the side's nearer end: x - a is exact (or nearly) for a centre
  // near a, where c = cross(e, x - a) is small; from the far end it would be a difference of
  // two terms of size |b - a| |e_y| carrying eps |b - a| (1e-12 of c near a sharp corner)
  const bool from_b = norm(sub(x, b)) < norm(sub(x, a));
  double s_end = 0;
  SegmentPiece seg = segment(e, from_b ? b : a, x, &s_end);
  if (on_line) seg.c = 0.0;
  piece.shape = seg;
  piece.t0 = from_b ? s_end - L : s_end;
  piece.t1 = from_b ? s_end : s_end + L;
  piece.anchor_distance = std::abs(seg.c);
  if (piece.t0 < 0 && piece.t1 > 0) piece.nearest = {0.0};
  return piece;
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

/// locate() at p in a polygon's frame: every distance from the exact inputs, so that only a
/// point within 1e-14 delta of the boundary is snapped onto it; one outside by at most
/// `rounding` (its coordinates' rounding) is on the surface at its exact position.
Location frame_location(std::shared_ptr<const PolygonFrame> frame, Vec2 p, double delta,
                        double rounding) {
  Location loc;
  loc.polygon = frame;
  const bool origin = p[0] == 0.0 && p[1] == 0.0;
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
  loc.kind = Location::Kind::boundary;
  const int n = int(frame->vertex_count());
  for (const FrameSide& out : frame->sides()) {
    const double to_start = std::hypot(out.s0 - out.s_at(p), out.c_at(p));
    const FrameSide* in = frame->side((out.index + n - 1) % n);
    if (to_start <= snap && in != nullptr) {
      loc.vertex = out.index;
      loc.distance = to_start;
      loc.sector_angle = frame_corner(*in, out, &loc.sector_from, &loc.sector_to);
      return loc;
    }
  }
  loc.edge = near.side->index;
  loc.sector_from = near.side->line.e;
  loc.sector_to = {-loc.sector_from[0], -loc.sector_from[1]};
  loc.sector_angle = kPi;
  return loc;
}

Location locate_polygon(const PolygonSurface& p, Vec2 x, double delta) {
  auto frame = std::make_shared<const PolygonFrame>(p.vertices, x, kPolygonFrameReach * delta);
  // the rounding of x's and the nearest side's coordinates: what a point meant to be on it misses
  // by
  const FrameNearest& near = frame->origin_nearest();
  double scale = 0.0;
  if (near.side != nullptr) {
    const std::size_t n = p.vertices.size(), i = std::size_t(near.side->index);
    const Vec2 a = p.vertices[i], b = p.vertices[(i + 1) % n];
    scale = std::max({std::abs(a[0]), std::abs(a[1]), std::abs(b[0]), std::abs(b[1])});
  }
  return frame_location(std::move(frame), {0.0, 0.0}, delta, snap_distance(x, scale, delta));
}

// ---- wave ----------------------------------------------------------------------------------

struct WaveLocal {
  CurvePiece piece;
  double distance;  ///< to the curve (over the window)
};

/// The wave over the window |X - x0| <= reach, anchored at its point nearest x (the piece's
/// parameter is the offset from there).
WaveLocal wave_local(const WaveSurface& s, Vec2 x, double reach) {
  WavePiece w{s.amplitude, s.wavenumber, s.phase, s.level};
  w.set_anchor(x[0], x);
  const double a = -reach, b = reach;  // offsets from x0
  std::vector<WaveInterval> partition;
  std::vector<double> minima = wave_nearest_points(w, a, b, &partition);
  double best = std::hypot(w.anchor[0], w.anchor[1]), best_t = 0.0;
  for (double t : minima) {
    const CurvePoint p = w.at(t);
    const double r = std::hypot(p.v[0], p.v[1]);
    if (r < best) best = r, best_t = t;
  }
  // re-anchor at the nearest point: offsets stay exact there, where a close centre needs them
  w.set_anchor(x[0] + best_t, x);
  CurvePiece piece;
  piece.shape = w;
  piece.t0 = a - best_t;
  piece.t1 = b - best_t;
  piece.orientation = -1.0;  // fluid below: traversed in -X
  piece.anchor_distance = std::hypot(w.anchor[0], w.anchor[1]);
  for (double t : minima) piece.nearest.push_back(t == best_t ? 0.0 : t - best_t);
  for (const WaveInterval& iv : partition)
    piece.partition.push_back({iv.a - best_t, iv.b - best_t});
  return {piece, piece.anchor_distance};
}

/// The piece of a wider window cut to the offsets |X - x0| <= reach: the same anchor (the point
/// nearest x over the wider window; where it lies outside this one, every point of this one is
/// farther from x than reach, and the piece is dropped as out of the support), its nearest points
/// and partition restricted.
CurvePiece wave_window(const CurvePiece& wide, Vec2 x, double reach) {
  const double best_t = std::get<WavePiece>(wide.shape).X_anchor - x[0];
  CurvePiece piece = wide;
  piece.t0 = -reach - best_t;
  piece.t1 = reach - best_t;
  piece.nearest.clear();
  for (double t : wide.nearest)
    if (t > piece.t0 && t < piece.t1) piece.nearest.push_back(t);
  piece.partition.clear();
  for (const WaveInterval& iv : wide.partition) {
    const double a = std::max(iv.a, piece.t0), b = std::min(iv.b, piece.t1);
    if (b > a) piece.partition.push_back({a, b});
  }
  return piece;
}

}  // namespace

std::vector<CurvePiece> pieces_in_frame(const PolygonFrame& frame, Vec2 p, double delta,
                                        const Location& where) {
  const bool on = where.kind == Location::Kind::boundary && !where.resolved_outside;
  const bool at_vertex = where.vertex >= 0;
  const Vec2 centre = at_vertex ? frame.vertex(where.vertex) : p;
  const int n = int(frame.vertex_count());
  std::vector<CurvePiece> out;
  for (const FrameSide& side : frame.sides()) {
    const int i = side.index, j = (i + 1) % n;
    const double c = side.c_at(centre), s = side.s_at(centre);
    const double t0 = side.s0 - s, t1 = side.s1 - s;
    const double distance = t0 > 0 ? std::hypot(t0, c) : t1 < 0 ? std::hypot(t1, c) : std::abs(c);
    if (distance >= delta) continue;
    const bool touches = i == where.edge || i == where.vertex || j == where.vertex;
    CurvePiece piece;
    piece.shape = SegmentPiece{side.line.e, on && touches ? 0.0 : c};
    piece.t0 = on && i == where.vertex ? 0.0 : t0;  // a corner's sides start exactly at it
    piece.t1 = on && j == where.vertex ? 0.0 : t1;
    piece.anchor_distance = std::abs(std::get<SegmentPiece>(piece.shape).c);
    if (piece.t0 < 0 && piece.t1 > 0 && !(on && touches && at_vertex)) piece.nearest = {0.0};
    out.push_back(piece);
  }
  return out;
}

Location locate_in_frame(std::shared_ptr<const PolygonFrame> frame, Vec2 p, double delta) {
  return frame_location(std::move(frame), p, delta, 8 * kEps * (norm(p) + delta));
}

double wave_height(const WaveSurface& w, double X) {
  return w.level + w.amplitude * sin_cos(reduced_phase(w.wavenumber, X, w.phase)).sin;
}

std::string surface_name(const Surface& s) {
  static const char* names[] = {"flat", "disc", "polygon", "wave"};
  return names[s.index()];
}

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
        // adjacent sides meet at their common vertex only: fold-back (a 0 or 360 degree corner)
        const std::size_t k = j == i + 1 ? j : i;  // the shared vertex
        const Vec2 v = p.vertices[k], prev = p.vertices[(k + n - 1) % n],
                   next = p.vertices[(k + 1) % n];
        const Vec2 a = sub(prev, v), b = sub(next, v);
        if (orientation(v, prev, next) == 0 && dot(a, b) > 0)
          return "sides meeting at vertex " + std::to_string(k) + " fold back on each other";
        continue;
      }
      if (segments_intersect(p.vertices[i], p.vertices[(i + 1) % n], p.vertices[j],
                             p.vertices[(j + 1) % n]))
        return "sides " + std::to_string(i) + " and " + std::to_string(j) +
               " intersect: the polygon is not simple";
    }
  }
  if (signed_area(p) <= 0)
    return "vertices are clockwise: list them counter-clockwise (fluid inside)";
  return {};
}

double length_scale(const Surface& s) {
  if (const auto* d = std::get_if<DiscSurface>(&s))
    return d->radius + std::abs(d->centre[0]) + std::abs(d->centre[1]);
  if (const auto* p = std::get_if<PolygonSurface>(&s)) {
    double m = 0;
    for (const auto& v : p->vertices) m = std::max(m, std::abs(v[0]) + std::abs(v[1]));
    return m;
  }
  if (const auto* w = std::get_if<WaveSurface>(&s))
    return std::abs(w->amplitude) + std::abs(w->level);
  return 0.0;
}

Location locate(const Surface& s, Vec2 x, double delta) {
  Location loc;
  // polygons: the scale of the nearest side's vertices (a far vertex does not blur a distance)
  const double snap =
      snap_distance(x, std::holds_alternative<PolygonSurface>(s) ? 0.0 : length_scale(s), delta);
  auto finish = [&](bool inside, double distance, Vec2 tangent, double snap_here) {
    loc.distance = distance;
    if (distance <= snap_here) {
      loc.kind = Location::Kind::boundary;
      loc.sector_from = tangent;  // fluid on the left of the oriented boundary
      loc.sector_to = {-tangent[0], -tangent[1]};
      loc.sector_angle = kPi;
    } else {
      loc.kind = inside ? Location::Kind::inside : Location::Kind::outside;
    }
    return loc;
  };
  if (std::holds_alternative<FlatSurface>(s)) {
    if (x[1] > 0) return loc = {Location::Kind::outside, x[1]}, loc;  // exactly: y > 0 is outside
    return finish(x[1] < 0, -x[1], {-1.0, 0.0}, snap);
  }
  if (const auto* d = std::get_if<DiscSurface>(&s)) {
    const Vec2 r = sub(x, d->centre);
    const double D = norm(r);
    // oriented tangent: counter-clockwise for a drop, clockwise for a cavity
    const Vec2 t = D > 0 ? Vec2{-r[1] / D, r[0] / D} : Vec2{0.0, 1.0};
    // the distance from the exact inputs (disc_gap) is resolved far below eps |x|: only a
    // centre within 1e-14 delta of the circle is snapped onto it; one outside it by less than
    // its coordinates' rounding is accepted as on the surface at its exact position
    const double gap = disc_gap(*d, x, D);
    const bool inside = d->fluid_inside ? gap > 0 : gap < 0;
    finish(inside, std::abs(gap), d->fluid_inside ? t : Vec2{-t[0], -t[1]}, 1e-14 * delta);
    if (loc.kind == Location::Kind::outside && loc.distance <= snap) {
      loc = finish(false, loc.distance, d->fluid_inside ? t : Vec2{-t[0], -t[1]}, snap);
      loc.resolved_outside = true;
    }
    return loc;
  }
  if (const auto* w = std::get_if<WaveSurface>(&s)) {
    const double reach = std::max(delta, 4 * std::abs(w->amplitude));
    const WaveLocal local = wave_local(*w, x, reach);
    // kept for pieces_near (the same point's geometry, not found again)
    loc.wave = std::make_shared<const WaveGeometry>(WaveGeometry{local.piece, x, reach});
    const auto& wp = std::get<WavePiece>(local.piece.shape);
    const double slope = wp.A * wp.k * wp.cos_anchor;  // y' at the nearest point
    return finish(x[1] < wave_height(*w, x[0]), local.distance, unit({-1.0, -slope}), snap);
  }
  return locate_polygon(std::get<PolygonSurface>(s), x, delta);
}

bool in_fluid(const Surface& s, Vec2 x, double delta) {
  // the cheap test decides outside a band wider than the snapping distance and its own rounding
  const double band = 4 * snap_distance(x, length_scale(s), delta);
  if (std::holds_alternative<FlatSurface>(s))
    return x[1] <= 0 || locate(s, x, delta).kind != Location::Kind::outside;
  if (const auto* w = std::get_if<WaveSurface>(&s)) {
    // the vertical gap bounds the distance from above and, over sqrt(1 + (A k)^2), from below
    const double gap = x[1] - wave_height(*w, x[0]);
    const double slope = std::hypot(1.0, w->amplitude * w->wavenumber);
    if (gap <= -band * slope) return true;
    if (gap >= band * slope) return false;
  } else if (const auto* d = std::get_if<DiscSurface>(&s)) {
    const double gap = norm(sub(x, d->centre)) - d->radius;  // > 0 outside the circle
    if (std::abs(gap) >= band) return (gap < 0) == d->fluid_inside;
  }
  return locate(s, x, delta).kind != Location::Kind::outside;
}

bool convex_fluid(const Surface& s) {
  if (std::holds_alternative<FlatSurface>(s)) return true;
  if (const auto* d = std::get_if<DiscSurface>(&s)) return d->fluid_inside;
  if (const auto* p = std::get_if<PolygonSurface>(&s)) {
    const std::size_t n = p->vertices.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 a = p->vertices[i], b = p->vertices[(i + 1) % n], c = p->vertices[(i + 2) % n];
      if (orientation(a, b, c) < 0) return false;
    }
    return true;
  }
  return false;
}

std::vector<CurvePiece> pieces_near(const Surface& s, Vec2 x, double delta, const Location& where) {
  const bool on = where.kind == Location::Kind::boundary && !where.resolved_outside;
  std::vector<CurvePiece> out;
  if (std::holds_alternative<FlatSurface>(s)) {
    out.push_back(make_segment_piece({x[0] + delta, 0.0}, {x[0] - delta, 0.0}, x, on));
    if (out.back().anchor_distance >= delta) out.clear();
    return out;
  }
  if (const auto* d = std::get_if<DiscSurface>(&s)) {
    const Vec2 r = sub(x, d->centre);
    const double D = norm(r);
    const double gap = disc_gap(*d, x, D);
    ArcPiece arc{d->radius, D, gap, D > 0 ? r[0] / D : 1.0, D > 0 ? r[1] / D : 0.0};
    if (on) arc.gap = 0.0, arc.D = d->radius;
    if (std::abs(arc.gap) >= delta) return out;
    CurvePiece piece;
    piece.shape = arc;
    piece.t0 = -kPi;
    piece.t1 = kPi;
    piece.orientation = d->fluid_inside ? 1.0 : -1.0;
    piece.anchor_distance = std::abs(arc.gap);
    piece.nearest = {0.0};
    out.push_back(piece);
    return out;
  }
  if (const auto* w = std::get_if<WaveSurface>(&s)) {
    const bool known = where.wave && where.wave->x == x && where.wave->reach >= delta;
    WaveLocal local =
        known ? WaveLocal{wave_window(where.wave->piece, x, delta), 0.0} : wave_local(*w, x, delta);
    if (on) {
      auto& wp = std::get<WavePiece>(local.piece.shape);
      wp.anchor = {0.0, 0.0};
      local.piece.anchor_distance = 0.0;
    }
    if (local.piece.anchor_distance < delta) out.push_back(local.piece);
    return out;
  }
  const auto& p = std::get<PolygonSurface>(s);
  if (where.polygon) return pieces_in_frame(*where.polygon, {0.0, 0.0}, delta, where);
  return pieces_in_frame(PolygonFrame(p.vertices, x, kPolygonFrameReach * delta), {0.0, 0.0}, delta,
                         where);
}

}  // namespace fsq
