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
// local_surface.hpp gives each surface's view from a centre: its pieces near a point (curve.hpp),
// its band and its loci; each geometry's file (flat_surface.cpp, disc_surface.cpp,
// polygon_surface.cpp, wave_surface.cpp) defines it.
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

/// A wave's geometry seen from x over the window |X - x0| <= reach (wave_surface.cpp, locate).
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
  /// On a wave: the geometry locate() found, for the pieces at the same point.
  std::shared_ptr<const WaveGeometry> wave{};
  /// In a polygon: its sides near the centre, in the centre's frame (reach kPolygonFrameReach
  /// delta), for the Gamma fast path and the C and D forms at the same centre.
  std::shared_ptr<const PolygonFrame> polygon{};
};

/// Where x lies relative to the fluid; delta sets the boundary snapping distance (1e-14 delta,
/// or the rounding of x's coordinates where the distance is not known more accurately). The same
/// as seen_from(s, x, delta)->locate({0, 0}) (local_surface.hpp).
Location locate(const Surface& s, Vec2 x, double delta);

/// Whether x is in the fluid or on its boundary, exactly as locate() decides, but at the cost of a
/// comparison where that decides it (a wave's height, a disc's distance): for sweeps of 10^7
/// points.
bool in_fluid(const Surface& s, Vec2 x, double delta);

/// Whether the fluid is convex (flat, a drop, a convex polygon): then a segment between two points
/// in the fluid stays in it.
bool convex_fluid(const Surface& s);

/// A length scale of the geometry's inputs (radius and centre, vertices, amplitude and level, or
/// 0 for the flat surface): the size of the coordinates whose rounding a distance carries.
double length_scale(const Surface& s);

}  // namespace fsq
