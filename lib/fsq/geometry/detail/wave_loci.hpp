// The loci of Gamma(x*) under a wave, about a centre at the origin of the wave's frame: the
// directions where a ray's crossings change, and the crossings themselves.
//
// Gamma(x*) is analytic except where the circle of radius rho about x* (rho = delta or a kernel
// breakpoint) is tangent to the surface: x* on the offset curve c_rho(X) = y(X) - rho n(X) (n the
// upward unit normal), c_rho' = (1, y') q, q = 1 + rho y''/w^3, w = sqrt(1 + y'^2). Where
// rho kappa > 1 (below a crest with rho > 1/(A k^2)) q changes sign: the offset has two cusps and a
// swallowtail that crosses itself on the crest's vertical (the sine is symmetric about it). For
// steepness A k < 1 the lower offsets stay in the fluid and the upper ones (y + rho n) in the air,
// so only the lower ones matter.
//   A ray is cut at its crossings of the surface and of the offsets. The angle is split at the
// directions of the points where a ray from x is tangent to the surface or an offset, of the
// cusps, of the swallowtails' crossing points, and of the surface's and the offsets'
// intersections with the circles r = delta, r = r_k about x. Each is a root of a scalar function
// of X isolated by a Lipschitz bound on its derivative (bounds on y', y'' and y''' of the sine):
// an interval whose end values exceed the bound times its length holds no root, so none is missed
// down to 1e-13 of the window (the bisection's floor).
//   Not split: where two offsets of different radii cross each other (only inside a swallowtail
// of the larger one: rho_1 < rho_2 with rho_2 A k^2 > 1; a kernel with a breakpoint, the cubic
// spline's r = h). There the band integrand has a kink of the (.)^{m + 3/2} kind that the
// adaptive rule bisects towards.
#pragma once

#include <span>

#include "fsq/geometry/local_surface.hpp"

namespace fsq::detail {

/// The loci for a wave given in the centre's frame (the centre at the origin). Throws
/// std::invalid_argument unless the steepness |A| k is below 1.
BandLoci wave_band_loci(const WaveSurface& wave, double delta, std::span<const double> radii);

}  // namespace fsq::detail
