// The geometry interface (fsq/geometry/local_surface.hpp): a surface the library does not know,
// defined here as a view of its own, gets the cone decomposition's moments and the polar band of
// the C and D forms through it; and each built-in view locates an offset x + p as the view from
// x + p itself does.
#include "fsq/geometry/local_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "fsq/moments/flat_inverse_gamma_moments.hpp"
#include "fsq/moments/support_moments.hpp"

namespace {

using fsq::CurvePiece;
using fsq::Location;
using fsq::Vec2;

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// The half-plane n.x <= level (n a unit outward normal), written as a user would write a new
/// surface: a view locating x + p by its depth, its one piece the line within the support, its
/// loci the lines at depth rho (rho = delta and the kernel's breakpoints).
class HalfPlaneView final : public fsq::LocalSurface {
 public:
  HalfPlaneView(const fsq::Surface& any, Vec2 x, double delta, double angle, double level)
      : LocalSurface(any, x, delta),
        n_{std::cos(angle), std::sin(angle)},
        depth_(level - fsq::dot(n_, x)) {}

  double depth(Vec2 p) const { return depth_ - fsq::dot(n_, p); }

  Location locate(Vec2 p) const override {
    Location loc;
    loc.distance = std::abs(depth(p));
    loc.kind = depth(p) > 0 ? Location::Kind::inside : Location::Kind::outside;
    return loc;
  }
  std::vector<CurvePiece> pieces(Vec2 p, const Location&) const override {
    if (!(depth(p) < support())) return {};
    CurvePiece piece;  // x + p + s e + c n, fluid on the left of e
    piece.shape = fsq::SegmentPiece{{-n_[1], n_[0]}, depth(p)};
    piece.t0 = -support();
    piece.t1 = support();
    piece.anchor_distance = depth(p);
    piece.nearest = {0.0};
    return {piece};
  }
  fsq::BandLoci band_loci(std::span<const double> radii) const override {
    std::vector<double> depths{depth_};  // the lines' distances from x along n
    for (double rho : radii) depths.push_back(depth_ - rho);
    fsq::BandLoci loci;
    const Vec2 e{-n_[1], n_[0]};
    for (double s : depths)
      for (double r : radii)
        if (std::abs(s) <= r)
          for (double sign : {-1.0, 1.0}) {
            const double along = sign * std::sqrt((r - s) * (r + s));
            loci.events.push_back(std::atan2(s * n_[1] + along * e[1], s * n_[0] + along * e[0]));
          }
    const double theta0 = loci.events.empty() ? 0.0 : loci.events.front();
    for (double& t : loci.events)
      t = theta0 + std::fmod(t - theta0 + 4 * std::numbers::pi, 2 * std::numbers::pi);
    loci.events.push_back(theta0 + 2 * std::numbers::pi);
    std::sort(loci.events.begin(), loci.events.end());
    const double delta = support();
    loci.crossings = [depths, n = n_, delta](Vec2 dir, std::vector<double>& cuts) {
      const double towards = fsq::dot(n, dir);
      for (double s : depths)
        if (towards != 0.0 && s / towards > 0 && s / towards < delta) cuts.push_back(s / towards);
    };
    return loci;
  }

 private:
  Vec2 n_;
  double depth_;
};

// Gamma and the rotation invariants of mu^dW (mu_00, mu_20 + mu_02) under a tilted half-plane,
// by the cone decomposition through the test's view, against the flat surface's closed forms at
// the same depth: two methods sharing only the kernel. Tolerance: the two estimates plus 8 eps of
// the value (the view's depth and direction carry a few eps).
TEST(LocalSurface, AHalfPlaneDefinedOutsideTheLibraryGetsTheFlatMoments) {
  const fsq::AnyKernel kernel = fsq::WendlandC2Kernel(0.1);
  const double delta = 0.2;
  const fsq::Surface unused = fsq::FlatSurface{};
  for (double d : {0.01, 0.07, 0.15}) {
    const HalfPlaneView view(unused, {3.25, -1.5}, delta, 0.7,
                             fsq::dot({std::cos(0.7), std::sin(0.7)}, {3.25, -1.5}) + d);
    const fsq::SupportMoments m =
        fsq::support_moments(kernel, view, {0.0, 0.0}, fsq::MomentOrders{0, 2, -1}, 1e-14);
    const fsq::FlatMoments f = fsq::flat_moments(kernel, view.depth({0.0, 0.0}), {0, 2, -1}, 1e-14);
    auto near = [](double a, double ea, double b, double eb) {
      return std::abs(a - b) <= ea + eb + 8 * kEps * std::abs(b);
    };
    EXPECT_TRUE(near(m.W.value(0, 0), m.W.error(0, 0), f.W.value(0, 0), f.W.error(0, 0)))
        << "d = " << d << ": " << m.W.value(0, 0) << " vs " << f.W.value(0, 0);
    EXPECT_TRUE(near(m.dW.value(0, 0), m.dW.error(0, 0), f.dW.value(0, 0), f.dW.error(0, 0)));
    const double trace = m.dW.value(2, 0) + m.dW.value(0, 2);
    const double flat_trace = f.dW.value(2, 0) + f.dW.value(0, 2);
    EXPECT_TRUE(near(trace, m.dW.error(2, 0) + m.dW.error(0, 2), flat_trace,
                     f.dW.error(2, 0) + f.dW.error(0, 2)))
        << "d = " << d << ": " << trace << " vs " << flat_trace;
  }
}

// The C and D forms' nu_00 (rotation invariant) by the polar band over the test view's loci,
// against the flat surface's band by its depth table (a 1-D integral over the chord moments):
// different methods for J. Tolerance: the two estimates plus 8 eps.
TEST(LocalSurface, ThePolarBandOverAViewsLociMatchesTheFlatBand) {
  const fsq::AnyKernel kernel = fsq::WendlandC2Kernel(0.1);
  const double delta = 0.2;
  const fsq::Surface unused = fsq::FlatSurface{};
  const fsq::GammaTable table(kernel);
  for (double d : {0.05, 0.25}) {
    const Vec2 x{-0.75, 2.5};
    const HalfPlaneView view(unused, x, delta, -1.1,
                             fsq::dot({std::cos(-1.1), std::sin(-1.1)}, x) + d);
    const fsq::SupportMoments m =
        fsq::support_moments(kernel, view, {0.0, 0.0}, fsq::MomentOrders{0, 1, -1}, 1e-14);
    const auto polar = fsq::polar_inverse_gamma_moments(kernel, view, m.dW, 1, 1e-13);
    const double depth = view.depth({0.0, 0.0});
    const fsq::FlatMoments f = fsq::flat_moments(kernel, depth, {0, 1, -1}, 1e-14);
    const auto flat = fsq::inverse_gamma_moments(kernel, table, depth, f.dW, 1, 1e-13);
    EXPECT_TRUE(polar.converged && flat.converged);
    EXPECT_NEAR(
        polar.nu.value(0, 0), flat.nu.value(0, 0),
        polar.nu.error(0, 0) + flat.nu.error(0, 0) + 8 * kEps * std::abs(flat.nu.value(0, 0)))
        << "d = " << d;
  }
}

// A point x + p seen from x's view lies where the view from x + p puts it: the same kind, the
// same distance to a few eps of the support (x + p exact in binary; the frames differ in their
// rounding only).
TEST(LocalSurface, AnOffsetLocatesAsTheViewFromThatPoint) {
  const double delta = 0.25;
  const std::vector<fsq::Surface> surfaces{
      fsq::PolygonSurface{{{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.0}, {1.5, 1.0}, {0.0, 3.0}}},
      fsq::WaveSurface{0.125, 1.5, 0.25, 0.5}, fsq::DiscSurface{{1.0, -2.0}, 1.25, false}};
  const Vec2 x{1.5, 0.875};
  for (const fsq::Surface& s : surfaces) {
    const auto view = fsq::seen_from(s, x, delta);
    for (Vec2 p : {Vec2{0.125, 0.0625}, Vec2{-0.1875, 0.125}, Vec2{0.0, -0.21875}}) {
      const Location here = view->locate(p);
      const Location there = fsq::locate(s, {x[0] + p[0], x[1] + p[1]}, delta);
      EXPECT_EQ(int(here.kind), int(there.kind)) << fsq::surface_name(s);
      EXPECT_NEAR(here.distance, there.distance, 16 * kEps * delta) << fsq::surface_name(s);
    }
  }
}

// The flat surface and a disc integrate their band by the depth: asking them for loci is a
// programming error, said so.
TEST(LocalSurface, ASurfaceWithADepthBandHasNoLoci) {
  const std::vector<double> radii{0.3};
  for (const fsq::Surface& s :
       {fsq::Surface{fsq::FlatSurface{}}, fsq::Surface{fsq::DiscSurface{{0.0, 0.0}, 1.0, true}}}) {
    const auto view = fsq::seen_from(s, {0.0, -0.5}, 0.3);
    EXPECT_THROW(view->band_loci(radii), std::logic_error) << fsq::surface_name(s);
  }
}

}  // namespace
