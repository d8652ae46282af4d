// The C and D forms integrated over a bounded domain with the order of integration exchanged
// (Table II on the rectangle, where the nested C/D integrand is far too slow).
//
// The parts of <grad p>^C, <grad p>^D (eqs. 39, 44) and <div u>^C (eq. 43) that need Gamma(x*)
// are J_f(x) = int_Omega f(x*) grad_x W(x - x*) / Gamma(x*) dV*, with f = 1, p or u. Against a
// polynomial weight g over the domain (Fubini: the integrand is bounded on Omega x Omega),
//
//   int_Omega g(x) . J_f(x) dV = int_Omega f(x*) / Gamma(x*) [int_Omega g(x) . grad_x W(x - x*) dV]
//   dV*
//                              = - int_Omega f(x*) / Gamma(x*) <div g>^std(x*) dV*,
//
// because grad_x W(x - x*) = - grad_y W(y - x) at y = x*, and <div g>^std(y) = int g(y') .
// grad_y W(y - y') dV' is the standard volume integral at y (eq. 21 without its surface part), a
// combination of the moments mu^dW at y (operators.hpp). So, per node y of the outer rule, with
// <grad f>^std(y) = int f(y') grad_y W(y - y') dV' and everything else evaluated at y:
//
//   int g . <grad p>^C dV:  [g . <grad p>^std - <div (p g)>^std] / Gamma
//   int g . <grad p>^D dV:  [p g . gradGamma - p <div g>^std] / Gamma         (gradGamma = <grad
//   1>^std) int q <div u>^C dV:     [<div (q u)>^std - u . <grad q>^std] / Gamma
//
// The exchanged integrand needs Gamma and the moments at one point: it is smooth between the
// loci of Gamma itself (distance delta from the surface, circles of radius delta about the
// corners), where domain_integral.hpp's rules split, and costs what the B form costs. The nested
// integrand J_f(x) also bends at distance 2 delta, and needs a Gamma(x*) at every radial node of
// a point near a corner (polygon_inverse_gamma_moments.hpp).
//
// What it measures and what it does not. The exchanged integrals are the nested ones (the
// Table II test computes both on the disc, where the nested path is fast, and compares them
// within their estimates). But for the identities the paper proves, the exchange is the proof:
// with one rule for both terms, the PVW residuals of (C, C) and (D, D) and the momenta of C and D
// cancel node by node, so they come out at round-off by construction. Measured there: the
// violated identities ((B, C) and (B, D) PVW) and every integral's size.
//
// Error estimate per node: the moments' estimates propagated linearly (operators.hpp), Gamma's
// to first order through the quotient, and 4 eps of the terms' magnitudes.
#pragma once

#include <vector>

#include "fsq/fields/polynomial.hpp"
#include "fsq/geometry/surface.hpp"
#include "fsq/kernels/kernel.hpp"
#include "fsq/operators/operators.hpp"

namespace fsq {

/// A vector weight g = (gx, gy), polynomial in the global coordinates.
struct VectorWeight {
  Polynomial2 x, y;
};

/// The exchanged integrands at one node y, one per weight (and the divergence's one weight).
struct ExchangedValues {
  std::vector<ScalarEstimate> grad_C, grad_D;  ///< of g_k . <grad p>^C, g_k . <grad p>^D
  ScalarEstimate div_C;                        ///< of q <div u>^C
};

/// The integrands of int g_k . <grad p>^C,D dV and int q <div u>^C dV over the fluid, with the
/// order of integration exchanged (above): integrate them with any rule that splits at Gamma's
/// loci (domain_integral.hpp).
class ExchangedForms {
 public:
  ExchangedForms(const AnyKernel& kernel, const Surface& surface, const Polynomial2& p,
                 const Polynomial2& u, const Polynomial2& v, std::vector<VectorWeight> weights,
                 const Polynomial2& q, double rel_tol = 1e-14);
  ExchangedValues operator()(Vec2 y) const;

 private:
  AnyKernel kernel_;
  Surface surface_;
  Polynomial2 p_, u_, v_, q_, qu_, qv_;
  std::vector<VectorWeight> weights_, p_weights_;  // g_k and p g_k
  int order_ = 1;                                  // of mu^dW: the highest degree + 1
  double rel_tol_;
};

}  // namespace fsq
