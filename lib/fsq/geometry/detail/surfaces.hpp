// What each geometry's file defines (flat_surface.cpp, disc_surface.cpp, polygon_surface.cpp,
// wave_surface.cpp), and the helpers they share. surface.cpp visits the variant once per public
// function and calls these overloads.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include "fsq/geometry/local_surface.hpp"

namespace fsq::detail {

inline constexpr double kEps = std::numeric_limits<double>::epsilon();
inline constexpr double kPi = std::numbers::pi;

/// Distance below which a centre counts as on the surface: what double precision cannot
/// resolve for coordinates of size |x| + L, and at least 1e-14 of the support.
inline double snap_distance(Vec2 x, double scale, double delta) {
  return std::max(8 * kEps * (std::abs(x[0]) + std::abs(x[1]) + scale), 1e-14 * delta);
}

inline Vec2 unit(Vec2 a) {
  const double n = norm(a);
  return {a[0] / n, a[1] / n};
}

/// The location of a point at `distance` from a smooth boundary whose oriented tangent (fluid on
/// its left) is `tangent`: on it within `snap` (the directions into the fluid a half-turn),
/// else inside or outside.
inline Location smooth_location(bool inside, double distance, Vec2 tangent, double snap) {
  Location loc;
  loc.distance = distance;
  if (distance <= snap) {
    loc.kind = Location::Kind::boundary;
    loc.sector_from = tangent;
    loc.sector_to = {-tangent[0], -tangent[1]};
    loc.sector_angle = kPi;
  } else {
    loc.kind = inside ? Location::Kind::inside : Location::Kind::outside;
  }
  return loc;
}

/// Whether p is the centre itself (p = 0), located from the scene's own coordinates.
inline bool is_centre(Vec2 p) { return p[0] == 0.0 && p[1] == 0.0; }

/// x + p, exactly x at the centre (so that a -0 coordinate keeps its sign).
inline Vec2 offset_point(Vec2 x, Vec2 p) {
  return is_centre(p) ? x : Vec2{x[0] + p[0], x[1] + p[1]};
}

// One set per geometry: its view from x (on the heap for seen_from, on the stack for pass_view),
// the cheap in-fluid test of sweeps, convexity, and the length scale of its inputs.
std::unique_ptr<const LocalSurface> seen_from(const FlatSurface& s, const Surface& any, Vec2 x,
                                              double delta);
std::unique_ptr<const LocalSurface> seen_from(const DiscSurface& s, const Surface& any, Vec2 x,
                                              double delta);
std::unique_ptr<const LocalSurface> seen_from(const PolygonSurface& s, const Surface& any, Vec2 x,
                                              double delta);
std::unique_ptr<const LocalSurface> seen_from(const WaveSurface& s, const Surface& any, Vec2 x,
                                              double delta);

void pass_view(const FlatSurface& s, const Surface& any, Vec2 x, double delta,
               const ViewCallback& f);
void pass_view(const DiscSurface& s, const Surface& any, Vec2 x, double delta,
               const ViewCallback& f);
void pass_view(const PolygonSurface& s, const Surface& any, Vec2 x, double delta,
               const ViewCallback& f);
void pass_view(const WaveSurface& s, const Surface& any, Vec2 x, double delta,
               const ViewCallback& f);

bool in_fluid(const FlatSurface& s, Vec2 x, double delta);
bool in_fluid(const DiscSurface& s, Vec2 x, double delta);
bool in_fluid(const PolygonSurface& s, Vec2 x, double delta);
bool in_fluid(const WaveSurface& s, Vec2 x, double delta);

bool convex_fluid(const FlatSurface& s);
bool convex_fluid(const DiscSurface& s);
bool convex_fluid(const PolygonSurface& s);
bool convex_fluid(const WaveSurface& s);

double length_scale(const FlatSurface& s);
double length_scale(const DiscSurface& s);
double length_scale(const PolygonSurface& s);
double length_scale(const WaveSurface& s);

}  // namespace fsq::detail
