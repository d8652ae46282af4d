// The flat surface y = 0, fluid y <= 0: a point's distance is its height, its one piece the
// segment of the line within the support.
#include "fsq/geometry/detail/surfaces.hpp"

namespace fsq::detail {
namespace {

/// A side of length |b - a| seen from x, its offsets taken from the end nearer x (make_segment).
CurvePiece segment_from_near_end(Vec2 a, Vec2 b, Vec2 x, bool on_line) {
  const Vec2 d = sub(b, a);
  const double L = norm(d);
  const Vec2 e{d[0] / L, d[1] / L};
  // the offsets from x taken to the side's nearer end: x - a is exact (or nearly) for a centre
  // near a, where c = cross(e, x - a) is small; from the far end it would be a difference of
  // two terms of size |b - a| |e_y| carrying eps |b - a|
  const bool from_b = norm(sub(x, b)) < norm(sub(x, a));
  const Vec2 end = from_b ? b : a;
  const double s_end = dot(e, sub(end, x));
  SegmentPiece seg{e, on_line ? 0.0 : cross(e, sub(x, end))};
  CurvePiece piece;
  piece.shape = seg;
  piece.t0 = from_b ? s_end - L : s_end;
  piece.t1 = from_b ? s_end : s_end + L;
  piece.anchor_distance = std::abs(seg.c);
  if (piece.t0 < 0 && piece.t1 > 0) piece.nearest = {0.0};
  return piece;
}

Location locate_flat(Vec2 x, double delta) {
  if (x[1] > 0) {  // exactly: y > 0 is outside
    Location loc;
    loc.kind = Location::Kind::outside;
    loc.distance = x[1];
    return loc;
  }
  return smooth_location(x[1] < 0, -x[1], {-1.0, 0.0}, snap_distance(x, 0.0, delta));
}

class FlatView final : public LocalSurface {
 public:
  using LocalSurface::LocalSurface;
  Location locate(Vec2 p) const override {
    return locate_flat(offset_point(centre(), p), support());
  }
  std::vector<CurvePiece> pieces(Vec2 p, const Location& where) const override {
    const bool on = where.kind == Location::Kind::boundary && !where.resolved_outside;
    const Vec2 x = offset_point(centre(), p);
    const double delta = support();
    std::vector<CurvePiece> out{
        segment_from_near_end({x[0] + delta, 0.0}, {x[0] - delta, 0.0}, x, on)};
    if (out.back().anchor_distance >= delta) out.clear();
    return out;
  }
};

}  // namespace

std::unique_ptr<const LocalSurface> seen_from(const FlatSurface&, const Surface& any, Vec2 x,
                                              double delta) {
  return std::make_unique<const FlatView>(any, x, delta);
}

void pass_view(const FlatSurface&, const Surface& any, Vec2 x, double delta,
               const ViewCallback& f) {
  f(FlatView(any, x, delta));
}

bool in_fluid(const FlatSurface&, Vec2 x, double delta) {
  return x[1] <= 0 || locate_flat(x, delta).kind != Location::Kind::outside;
}

bool convex_fluid(const FlatSurface&) { return true; }

double length_scale(const FlatSurface&) { return 0.0; }

}  // namespace fsq::detail
