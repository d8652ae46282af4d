// Free-surface geometries: the fluid domain Omega and its boundary, every side free.
//
//   flat     y = 0, fluid y <= 0                       {"type": "flat"}
//   disc     a drop (fluid inside) or a cavity/bubble  {"type": "disc", "center": [cx, cy],
//            (fluid outside) of radius R                "radius": R, "fluid": "inside"|"outside"}
//   polygon  counter-clockwise vertices, fluid inside  {"type": "polygon", "vertices": [[x, y],
//   ...]}
//            (convex or not; corners of any angle, blocks, thin slabs)
//   wave     y = level + A sin(k x + phase),           {"type": "wave", "amplitude": A,
//            fluid below                                "wavenumber": k, "phase": phase,
//                                                        "level": level}
//
// locate() says where a kernel centre lies: inside the fluid, on its boundary (within a
// distance that double precision cannot resolve, or 1e-14 of the support: it is then treated as
// on the boundary, and the distance is reported so that estimates can include it), or outside.
// pieces_near() cuts the boundary into the smooth pieces that can meet the support disc, as seen
// from the centre (curve.hpp).
#pragma once

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "fsq/geometry/curve.hpp"
#include "fsq/geometry/polygon_frame.hpp"

namespace fsq {

struct FlatSurface {};
struct DiscSurface {
  Vec2 centre{0.0, 0.0};
  double radius = 1.0;
  bool fluid_inside = true;
};
struct PolygonSurface {
  std::vector<Vec2> vertices;  ///< counter-clockwise
};
struct WaveSurface {
  double amplitude = 0.0, wavenumber = 1.0, phase = 0.0, level = 0.0;
};

/// The wave's height level + A sin(k X + phase), its phase reduced from the exact k X + phase.
double wave_height(const WaveSurface& w, double X);

/// How far from a kernel centre a polygon's frame reaches, in supports: the sides within
/// delta of any x* in the support of x, and room for the pieces' ends beyond it.
inline constexpr double kPolygonFrameReach = 3.0;

using Surface = std::variant<FlatSurface, DiscSurface, PolygonSurface, WaveSurface>;

std::string surface_name(const Surface& s);

/// Empty when the polygon is valid; otherwise what is wrong (fewer than 3 vertices, repeated
/// vertices, zero-length or collinear-degenerate sides, self-intersection, clockwise order).
std::string polygon_problem(const PolygonSurface& p);

/// A wave's geometry seen from x over the window |X - x0| <= reach (surface.cpp, locate).
struct WaveGeometry {
  CurvePiece piece;
  Vec2 x;
  double reach;
};

struct Location {
  enum class Kind { inside, boundary, outside } kind = Kind::inside;
  double distance = 0.0;  ///< to the free surface
  /// On the boundary: the directions that point into the fluid, counter-clockwise from the unit
  /// vector sector_from to sector_to through the angle sector_angle (pi on a smooth piece, the
  /// interior angle at a polygon corner). The ends are given as vectors (the sides' directions),
  /// not as angles, whose sum theta0 + alpha would round them by eps |theta0 + alpha|.
  Vec2 sector_from{1.0, 0.0}, sector_to{1.0, 0.0};
  double sector_angle = 0.0;
  int vertex = -1;  ///< polygon corner the point sits on, or -1
  int edge = -1;    ///< polygon side the point sits on (not at a corner), or -1
  /// A boundary point whose exact position is known (a disc, a polygon: its distance from the
  /// exact inputs) and lies OUTSIDE the fluid by more than 1e-14 delta but less than its
  /// coordinates' rounding eps |x|: accepted as on the surface, its moments are those of that
  /// position (winding number 0 around it), not of a point snapped onto the surface.
  bool resolved_outside = false;
  /// On a wave: the geometry locate() found, for pieces_near() at the same point.
  std::shared_ptr<const WaveGeometry> wave{};
  /// In a polygon: its sides near the point, in the point's frame (reach kPolygonFrameReach
  /// delta), for pieces_near() and the C and D forms at the same point.
  std::shared_ptr<const PolygonFrame> polygon{};
};

/// Where x lies relative to the fluid; delta sets the boundary snapping distance (1e-14 delta,
/// or the rounding of x's coordinates where the distance is not known more accurately).
Location locate(const Surface& s, Vec2 x, double delta);

/// Whether x is in the fluid or on its boundary, exactly as locate() decides, but at the cost of a
/// comparison where that decides it (a wave's height, a disc's distance): for sweeps of 10^7
/// points.
bool in_fluid(const Surface& s, Vec2 x, double delta);

/// Whether the fluid is convex (flat, a drop, a convex polygon): then a segment between two points
/// in the fluid stays in it.
bool convex_fluid(const Surface& s);

/// The boundary pieces within distance delta of x, in the local form of curve.hpp.
std::vector<CurvePiece> pieces_near(const Surface& s, Vec2 x, double delta, const Location& where);

/// locate() and pieces_near() at p, an offset from the centre of a polygon's frame (the C and D
/// forms' x* near x): a point outside by its coordinates' rounding counts as on the surface.
Location locate_in_frame(std::shared_ptr<const PolygonFrame> frame, Vec2 p, double delta);
std::vector<CurvePiece> pieces_in_frame(const PolygonFrame& frame, Vec2 p, double delta,
                                        const Location& where);

/// A length scale of the geometry (radius, polygon size, 1/k, or 0 for the flat surface).
double length_scale(const Surface& s);

}  // namespace fsq
