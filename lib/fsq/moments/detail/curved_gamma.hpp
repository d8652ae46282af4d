// Gamma alone on a curved or composite surface without the cone decomposition's quadrature
// (the goal: Gamma at full accuracy in about a microsecond), for the Gaussian kernel (B1):
//
//   disc     Gamma depends on the distance d from the surface alone: 1 - Gamma(d) as a Chebyshev
//            series in s = sqrt((delta - d)/delta) (chebyshev_series.hpp) built once per
//            (h, b, R, inside/outside) from disc_gamma_complement (R >= delta), as the flat
//            surface's cap series (flat_moments.hpp);
//   polygon  1 - Gamma in closed form, one Owen's T difference per side within delta
//            (polygon_gamma_complement, polygon_inverse_gamma_moments.hpp).
//
// Only for a centre strictly inside the fluid (a centre on the surface keeps the general path,
// whose angular part is the sector into the fluid). Error estimate: the series' bound (or the
// closed form's rounding bound), plus 4 eps of the full-disc value and of the complement, plus
// the geometry's rounding: a disc's distance from the exact inputs (~eps d) times
// |dGamma/dd| <= 2 delta W(0) (moving x by dd moves the cut-off region's edge, a chord shorter
// than 2 delta, under W <= W(0)); a polygon's sides from its frame at x (polygon_frame.hpp),
// a few eps of delta, as the cone decomposition's geometry term (support_moments.cpp).
#pragma once

#include <optional>
#include <utility>

#include "fsq/geometry/surface.hpp"
#include "fsq/kernels/kernel.hpp"

namespace fsq {

/// {Gamma, error estimate} at a centre located as `where` when a fast path applies and is at
/// least as accurate as rel_tol asks; nothing otherwise (the caller integrates).
std::optional<std::pair<double, double>> curved_gamma(const GaussianKernel& kernel,
                                                      const Surface& surface, const Location& where,
                                                      double rel_tol);

}  // namespace fsq
