// A polygon seen from a kernel centre x: its sides within reach of x, in x's frame.
//
// Each side is its line's unit direction e, the signed distance c of x from the line (> 0 on
// its left, the fluid side of a counter-clockwise side) and the positions s0 < s1 of its ends
// along e from x's foot, all formed from the exact input doubles (exact_offsets.hpp): each is
// right to a few eps of itself, plus 2^-100 of x's distance from the side's ends (the
// double-double products' rounding: 1e-24 delta for a side 10^6 delta long), however long the
// side and wherever the polygon lies. A point p
// near x (an offset from x: x* in the C and D forms, or x itself) is located, and its pieces
// found, from p's own offsets c + n.p and e.p, which carry eps (|c| + |p|): every result then
// depends on the polygon inside the support, not on the size or the position of the scene.
//
// Locating p uses the feature of the boundary nearest to it: p is in the fluid when it lies on
// the left of that side's line, or, when the nearest point is a vertex, on the left of both
// sides there (a convex vertex) or of either (a reflex one). A point whose nearest side is
// farther than reach - |p| shares x's side of the boundary, which, when no side is within
// reach at all, comes from the winding number with exact orientation signs.
#pragma once

#include <cstddef>
#include <vector>

#include "fsq/geometry/curve.hpp"

namespace fsq {

struct FrameSide {
  int index = 0;  ///< the side from vertex index to vertex index + 1
  /// gamma(s) = x + s e - c n, n = (-e_y, e_x): the side's line as a cone-decomposition piece
  SegmentPiece line{};
  double s0 = 0.0, s1 = 0.0;  ///< the side's ends along e, from x's foot
  bool convex_start = true;   ///< the vertex at s0 turns left or goes straight on
  /// p's signed distance from the line (> 0 on the fluid side), p an offset from x.
  double c_at(Vec2 p) const { return line.c + (line.e[0] * p[1] - line.e[1] * p[0]); }
  /// p's foot along e, from x's foot.
  double s_at(Vec2 p) const { return dot(line.e, p); }
  /// The end at s (s0 or s1) as an offset from x.
  Vec2 point(double s) const { return line.at(s).v; }
};

/// The part of the boundary nearest to a point: a side's inside (end = -1) or one of its ends.
struct FrameNearest {
  double distance = 0.0;
  const FrameSide* side = nullptr;  ///< nullptr: no side within the frame's reach
  int end = -1;                     ///< -1 inside the side, 0 its start (s0), 1 its end (s1)
};

class PolygonFrame {
 public:
  /// The sides within reach of x (in the polygon's order) and x's side of the boundary.
  PolygonFrame(const std::vector<Vec2>& vertices, Vec2 x, double reach);

  const std::vector<FrameSide>& sides() const { return sides_; }
  double reach() const { return reach_; }
  std::size_t vertex_count() const { return vertex_count_; }
  /// The side with this index, or nullptr when it is beyond reach.
  const FrameSide* side(int index) const;
  /// The nearest boundary point to p among the sides within reach.
  FrameNearest nearest(Vec2 p) const;
  /// The same for x itself (found once, when the frame is built).
  const FrameNearest& origin_nearest() const { return origin_nearest_; }
  /// Whether x (not on the boundary) is in the fluid.
  bool origin_inside() const { return origin_inside_; }
  /// Whether p (not on the boundary) is in the fluid.
  bool inside(Vec2 p) const;
  /// Vertex k as an offset from x (k the start of a side within reach).
  Vec2 vertex(int k) const;
  /// The distance from x to the boundary when no side is within reach (from the sides' global
  /// coordinates: only its comparison with the support radius matters there).
  double far_distance() const { return far_distance_; }

 private:
  bool inside_at(Vec2 p, const FrameNearest& n) const;
  std::vector<FrameSide> sides_;
  std::size_t vertex_count_ = 0;
  double reach_ = 0.0, far_distance_ = 0.0;
  FrameNearest origin_nearest_;
  bool origin_inside_ = false;
};

/// Whether a polygon winds around x (its vertices counter-clockwise), with the orientation of
/// x against each side from the exact inputs.
bool winds_around(const std::vector<Vec2>& vertices, Vec2 x);

}  // namespace fsq
