// Integrals over a bounded fluid domain Omega (every side a free surface) of a function of x that
// is known pointwise with an error estimate, such as the oracle's smoothed operators (Table II,
// docs/paper.md#table-ii: int_Omega p <div dw> dV, int_Omega <grad p> dV, ...).
//
// The forms are not smooth where the support B_delta(x) starts to meet the surface: at distance
// delta from each side, where they behave like (delta - d)^(k + 3/2), and, for a polygon, on the
// circle of radius delta about each vertex (the support starts to hold the corner). The rules split
// there, and map each piece by the cos map t = a + (b - a)(1 - cos(pi u))/2, u in [0, 1], so that
// (t - a)^(k + 1/2) and (b - t)^(k + 1/2) become analytic in u (t - a ~ u^2); Gauss-Kronrod then
// converges exponentially in u.
//
//   disc of radius R (fluid inside), R > delta: polar coordinates about the centre, radial pieces
//     [0, R - 2 delta], [R - 2 delta, R - delta], [R - delta, R] (the first two merge when
//     R <= 2 delta; R - 2 delta is where the C and D forms, through Gamma(x*), stop being smooth),
//     the trapezoid rule in the angle (periodic: exponential convergence; at fixed r the forms of a
//     polynomial field are trigonometric polynomials in the angle).
//   rectangle [0, L] x [0, H], L, H >= 2 delta: cells split at delta from each side; in each corner
//     square [0, delta]^2 the quarter disc about the vertex (polar about the vertex) and the rest
//     of the square (polar about the vertex too, r from delta to the square's side, the angle split
//     at the diagonal).
//
// Every rule carries an embedded coarse rule (Gauss G10 in the Kronrod K21, G20 in K41 or G30 in
// K61, per direction; half the angles): the error estimate is |fine - coarse| (the coarse rule's
// error, a pessimistic bound for the fine value that is returned) + sum |w| e(x) (the propagated
// pointwise estimates) + 4 eps sum |w f| (round-off).
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace fsq {

/// A cubature rule on a domain with an embedded coarser rule: nodes, the fine weights and the
/// coarse weights (0 at the nodes the coarse rule does not use).
struct DomainRule {
  std::vector<std::array<double, 2>> nodes;
  std::vector<double> fine, coarse;
  std::size_t size() const { return nodes.size(); }
  /// Appends another rule's nodes (a piece of the same domain).
  void append(const DomainRule& other);
};

/// kronrod: the points of the Kronrod rule per direction (21, 41 or 61).
DomainRule disc_rule(std::array<double, 2> centre, double radius, double delta, int kronrod = 61,
                     int angles = 64);
DomainRule rectangle_rule(double length, double height, double delta, int kronrod = 61);

/// The result of a vector integral over a domain: per component.
struct DomainIntegral {
  std::vector<double> value, error, l1;
  std::size_t evaluations = 0;
};

/// f(x, value, error) writes the m components of the integrand at x and a bound on their errors.
using DomainIntegrand =
    std::function<void(std::array<double, 2> x, std::span<double> value, std::span<double> error)>;

/// Told (from one thread, at most once a second, and at the end) how many nodes are done.
using DomainProgress = std::function<void(std::size_t done, std::size_t total)>;

/// The m-component integral of f by the rule. The nodes are evaluated in parallel (OpenMP,
/// threads <= 0: its default) and summed in node order, so the result does not depend on the
/// number of threads. An exception thrown by f is rethrown after the loop.
DomainIntegral integrate_domain(const DomainRule& rule, std::size_t m, const DomainIntegrand& f,
                                int threads = 0, const DomainProgress& progress = {});

}  // namespace fsq
