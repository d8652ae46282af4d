// A disc of radius R: a drop (fluid inside) or a cavity (fluid outside). A point's distance is
// |R - D|, D = |x - centre|, formed from R^2 - D^2 in 113 bits; its one piece the whole circle,
// parametrised by the angle from x's direction.
#include "fsq/geometry/detail/surfaces.hpp"

namespace fsq::detail {
namespace {

/// R - D from R^2 - D^2 in 113-bit arithmetic (the differences and squares of doubles are exact
/// there): a centre within a small support of a large drop (h = 1e-6 R) would otherwise see its
/// distance to the surface with an error eps R, not eps |R - D|.
double disc_gap(const DiscSurface& d, Vec2 x, double D) {
  const __float128 dx = __float128(x[0]) - d.centre[0], dy = __float128(x[1]) - d.centre[1];
  const __float128 R = d.radius;
  return double((R * R - (dx * dx + dy * dy)) / (R + __float128(D)));
}

Location locate_disc(const DiscSurface& d, Vec2 x, double delta) {
  const Vec2 r = sub(x, d.centre);
  const double D = norm(r);
  // oriented tangent: counter-clockwise for a drop, clockwise for a cavity
  const Vec2 t = D > 0 ? Vec2{-r[1] / D, r[0] / D} : Vec2{0.0, 1.0};
  const Vec2 tangent = d.fluid_inside ? t : Vec2{-t[0], -t[1]};
  // the distance from the exact inputs (disc_gap) is resolved far below eps |x|: only a centre
  // within 1e-14 delta of the circle is snapped onto it; one outside it by less than its
  // coordinates' rounding is accepted as on the surface at its exact position
  const double gap = disc_gap(d, x, D);
  const bool inside = d.fluid_inside ? gap > 0 : gap < 0;
  Location loc = smooth_location(inside, std::abs(gap), tangent, 1e-14 * delta);
  const double snap = snap_distance(x, length_scale(d), delta);
  if (loc.kind == Location::Kind::outside && loc.distance <= snap) {
    loc = smooth_location(false, loc.distance, tangent, snap);
    loc.resolved_outside = true;
  }
  return loc;
}

class DiscView final : public LocalSurface {
 public:
  DiscView(const DiscSurface& disc, const Surface& any, Vec2 x, double delta)
      : LocalSurface(any, x, delta), disc_(disc) {}
  Location locate(Vec2 p) const override {
    return locate_disc(disc_, offset_point(centre(), p), support());
  }
  std::vector<CurvePiece> pieces(Vec2 p, const Location& where) const override;

 private:
  const DiscSurface& disc_;
};

std::vector<CurvePiece> DiscView::pieces(Vec2 p, const Location& where) const {
  const bool on = where.kind == Location::Kind::boundary && !where.resolved_outside;
  const Vec2 x = offset_point(centre(), p), r = sub(x, disc_.centre);
  const double D = norm(r);
  ArcPiece arc{disc_.radius, D, disc_gap(disc_, x, D), D > 0 ? r[0] / D : 1.0,
               D > 0 ? r[1] / D : 0.0};
  if (on) arc.gap = 0.0, arc.D = disc_.radius;
  if (std::abs(arc.gap) >= support()) return {};
  CurvePiece piece;
  piece.shape = arc;
  piece.t0 = -kPi;
  piece.t1 = kPi;
  piece.orientation = disc_.fluid_inside ? 1.0 : -1.0;
  piece.anchor_distance = std::abs(arc.gap);
  piece.nearest = {0.0};
  return {piece};
}

}  // namespace

std::unique_ptr<const LocalSurface> seen_from(const DiscSurface& s, const Surface& any, Vec2 x,
                                              double delta) {
  return std::make_unique<const DiscView>(s, any, x, delta);
}

void pass_view(const DiscSurface& s, const Surface& any, Vec2 x, double delta,
               const ViewCallback& f) {
  f(DiscView(s, any, x, delta));
}

bool in_fluid(const DiscSurface& s, Vec2 x, double delta) {
  // the cheap test decides outside a band wider than the snapping distance and its own rounding
  const double band = 4 * snap_distance(x, length_scale(s), delta);
  const double gap = norm(sub(x, s.centre)) - s.radius;  // > 0 outside the circle
  if (std::abs(gap) >= band) return (gap < 0) == s.fluid_inside;
  return locate_disc(s, x, delta).kind != Location::Kind::outside;
}

bool convex_fluid(const DiscSurface& s) { return s.fluid_inside; }

double length_scale(const DiscSurface& s) {
  return s.radius + std::abs(s.centre[0]) + std::abs(s.centre[1]);
}

}  // namespace fsq::detail
