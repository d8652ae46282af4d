// A free surface seen from a kernel centre x: the one interface between a geometry and the
// moments (docs/architecture.md, "Geometry").
//
// x enters once, when the view is made (seen_from); every point after it is an offset p = x* - x
// in the view's frame: the x* of the C and D forms' band, or p = 0 for the centre itself, which
// is located from its own coordinates (exact inputs). So that every distance and every piece
// depends on the surface inside the support, not on the size or the position of the scene, each
// geometry forms its offsets from the exact inputs (a polygon's frame, polygon_frame.hpp; a
// wave's phase reduced at x, exact_offsets.hpp; a disc's R - D in 113 bits).
//
// A view answers what the cone decomposition and the band integrals ask:
//   locate(p)         where x + p lies: in the fluid, on its boundary, or outside (surface.hpp);
//   pieces(p, where)  the boundary pieces within delta of x + p, as seen from it (curve.hpp);
//   rounding(p)       a bound on the rounding of those pieces' offsets (the estimates' geometry
//                     term);
//   in_band(p)        whether x + p is in the fluid and within delta of the surface, where
//                     phi = 1/Gamma(x*) - 1 can be nonzero;
//   band_loci(radii)  where Gamma(x*) is not smooth about x: the directions that split the polar
//                     band integral and the cuts along each ray (the polygon's and the wave's).
//
// A new surface is a description in surface.hpp's variant and one file deriving from this class
// (geometry/detail/surfaces.hpp lists what that file defines).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "fsq/geometry/surface.hpp"

namespace fsq {

/// The loci of Gamma(x*) about x, for the polar band integral: the sorted directions (spanning
/// 2 pi) between which a ray's crossings do not change, and those crossings along a ray.
struct BandLoci {
  std::vector<double> events;
  /// the ray x + t e's crossings with the loci and the surface, t in (0, delta), appended
  std::function<void(Vec2 e, std::vector<double>& cuts)> crossings;
};

class LocalSurface {
 public:
  LocalSurface(const Surface& surface, Vec2 x, double delta)
      : surface_(surface), x_(x), delta_(delta) {}
  virtual ~LocalSurface() = default;
  LocalSurface(const LocalSurface&) = delete;
  LocalSurface& operator=(const LocalSurface&) = delete;

  /// The scene's description of the surface (the view does not outlive it).
  const Surface& surface() const { return surface_; }
  /// The centre x in the scene's coordinates, for the methods that work there (a disc's radial
  /// band integral, a Gamma table by depth).
  Vec2 centre() const { return x_; }
  /// The support radius delta the view was made for.
  double support() const { return delta_; }

  virtual Location locate(Vec2 p) const = 0;
  virtual std::vector<CurvePiece> pieces(Vec2 p, const Location& where) const = 0;
  /// 4 eps (delta + |p|) unless the geometry says otherwise.
  virtual double rounding(Vec2 p) const;
  /// From locate(p) unless the geometry has a cheaper test.
  virtual bool in_band(Vec2 p) const;
  /// radii: delta and the kernel's breakpoints. Throws std::logic_error for a surface whose band
  /// is integrated another way (flat, disc: Gamma(x*) is a function of the depth).
  virtual BandLoci band_loci(std::span<const double> radii) const;

 private:
  const Surface& surface_;
  Vec2 x_;
  double delta_;
};

/// The surface seen from x, for a kernel of support delta.
std::unique_ptr<const LocalSurface> seen_from(const Surface& surface, Vec2 x, double delta);

/// What pass_view calls with the view (type-erased, so that each geometry's file makes its view
/// on its own stack; with_view below wraps any callable in one).
class ViewCallback {
 public:
  virtual void operator()(const LocalSurface& view) const = 0;

 protected:
  ~ViewCallback() = default;
};
void pass_view(const Surface& surface, Vec2 x, double delta, const ViewCallback& f);

/// f(view) for the surface seen from x, the view made without a heap allocation (the per-point
/// path, where an allocation would weigh on Gamma's fast paths); returns f's result.
template <class F>
auto with_view(const Surface& surface, Vec2 x, double delta, F&& f) {
  using Result = decltype(f(std::declval<const LocalSurface&>()));
  struct Call final : ViewCallback {
    F& f;
    std::optional<Result>& out;
    Call(F& f_, std::optional<Result>& out_) : f(f_), out(out_) {}
    void operator()(const LocalSurface& view) const override { out.emplace(f(view)); }
  };
  std::optional<Result> out;
  pass_view(surface, x, delta, Call(f, out));
  return std::move(*out);
}

}  // namespace fsq
