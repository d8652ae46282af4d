#include "fsq/geometry/polygon_frame.hpp"

#include <cmath>
#include <limits>

#include "fsq/numerics/exact_offsets.hpp"

namespace fsq {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// Side i of the polygon seen from x, from the exact offsets b - a, x - a and b - x.
FrameSide frame_side(const std::vector<Vec2>& v, std::size_t i, Vec2 x) {
  const std::size_t n = v.size();
  const Vec2 a = v[i], b = v[(i + 1) % n], prev = v[(i + n - 1) % n];
  const OffsetDD d = exact_offset(b, a), w = exact_offset(x, a), u = exact_offset(b, x);
  const double dx = d[0].value(), dy = d[1].value(), length = std::hypot(dx, dy);
  FrameSide s;
  s.index = int(i);
  s.line.e = {dx / length, dy / length};
  s.line.c = cross(d, w).value() / length;
  s.s0 = -dot(d, w).value() / length;
  s.s1 = dot(d, u).value() / length;
  s.convex_start = cross(exact_offset(a, prev), d).hi >= 0;
  return s;
}

}  // namespace

bool winds_around(const std::vector<Vec2>& vertices, Vec2 x) {
  int w = 0;
  const std::size_t n = vertices.size();
  auto left_of = [&](Vec2 a, Vec2 b) { return cross(exact_offset(b, a), exact_offset(x, a)).hi; };
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = vertices[i], b = vertices[(i + 1) % n];
    if (a[1] <= x[1]) {
      if (b[1] > x[1] && left_of(a, b) > 0) ++w;
    } else if (b[1] <= x[1] && left_of(a, b) < 0) {
      --w;
    }
  }
  return w != 0;
}

PolygonFrame::PolygonFrame(const std::vector<Vec2>& vertices, Vec2 x, double reach)
    : vertex_count_(vertices.size()), reach_(reach) {
  far_distance_ = std::numeric_limits<double>::infinity();
  const std::size_t n = vertices.size();
  sides_.reserve(4);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = vertices[i], b = vertices[(i + 1) % n];
    // a first look in global coordinates, wrong by at most a few eps of them
    const double rough = edge_foot(a, b, x).distance;
    far_distance_ = std::min(far_distance_, rough);
    const double slack = 8 * kEps *
                         (std::abs(a[0]) + std::abs(a[1]) + std::abs(b[0]) + std::abs(b[1]) +
                          std::abs(x[0]) + std::abs(x[1]));
    if (rough <= reach + slack) sides_.push_back(frame_side(vertices, i, x));
  }
  origin_nearest_ = nearest({0.0, 0.0});
  const FrameNearest& near = origin_nearest_;
  origin_inside_ = near.side != nullptr && near.distance < reach ? inside_at({0.0, 0.0}, near)
                                                                 : winds_around(vertices, x);
}

const FrameSide* PolygonFrame::side(int index) const {
  for (const FrameSide& s : sides_)
    if (s.index == index) return &s;
  return nullptr;
}

FrameNearest PolygonFrame::nearest(Vec2 p) const {
  FrameNearest best{std::numeric_limits<double>::infinity(), nullptr, -1};
  for (const FrameSide& s : sides_) {
    const double c = s.c_at(p), t = s.s_at(p);
    FrameNearest here{std::abs(c), &s, -1};
    if (t < s.s0) here = {std::hypot(s.s0 - t, c), &s, 0};
    if (t > s.s1) here = {std::hypot(t - s.s1, c), &s, 1};
    if (here.distance < best.distance) best = here;
  }
  return best;
}

bool PolygonFrame::inside_at(Vec2 p, const FrameNearest& n) const {
  const FrameSide& s = *n.side;
  if (n.end < 0) return s.c_at(p) > 0;
  const int count = int(vertex_count_);
  // the vertex: s's start (with the side before it) or its end (with the side after it)
  const FrameSide* in = n.end == 0 ? side((s.index + count - 1) % count) : &s;
  const FrameSide* out = n.end == 0 ? &s : side((s.index + 1) % count);
  if (in == nullptr || out == nullptr) return s.c_at(p) > 0;
  const bool left_in = in->c_at(p) > 0, left_out = out->c_at(p) > 0;
  return out->convex_start ? left_in && left_out : left_in || left_out;
}

bool PolygonFrame::inside(Vec2 p) const {
  const FrameNearest n = nearest(p);
  if (n.side == nullptr || !(n.distance < reach_ - norm(p))) return origin_inside_;
  return inside_at(p, n);
}

Vec2 PolygonFrame::vertex(int k) const {
  if (const FrameSide* s = side(k)) return s->point(s->s0);
  const int count = int(vertex_count_);
  if (const FrameSide* s = side((k + count - 1) % count)) return s->point(s->s1);
  return {0.0, 0.0};
}

}  // namespace fsq
