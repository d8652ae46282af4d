// Radial SPH kernels in two dimensions, with closed-form radial moments.
//
// Every kernel is W(r) = C w(r/h) on r < support(), zero beyond, where the normalisation C is
// derived from the zeroth moment (2 pi int_0^delta r w(r/h) dr = 1/C), never typed in.
//
//   scene name      class                 support   origin
//   gaussian        GaussianKernel        b h       Colagrossi et al. (2009), eq. (B1); b = 3
//   wendland_c2     WendlandC2Kernel      2 h       Wendland (1995)
//   wendland_c4     WendlandC4Kernel      2 h       Wendland (1995); DualSPHysics, SPHinXsys
//   wendland_c6     WendlandC6Kernel      2 h       Wendland (1995)
//   cubic_spline    CubicSplineKernel     2 h       Monaghan & Lattanzio (1985)
//   quintic_spline  QuinticSplineKernel   3 h       Morris, Fox & Zhu (1997); PySPH, SPHysics
//   lucy            LucyKernel            h         Lucy (1977); LAMMPS
//
// Radial moments (the only place a kernel enters a polynomial-field integral):
//   radial_moments(weight, rho1, rho2, n_max, out)   out[n] = int_{rho1}^{rho2} r^{n+1} K(r) dr,
// with K = W (RadialWeight::value) or K = W'(r)/r (RadialWeight::gradient), n = 0..n_max.
// Gaussian: lower incomplete gamma functions; polynomial kernels: Gauss-Legendre of degree
// 2*20-1, exact for their polynomial pieces (it evaluates the closed form without the
// cancellation of differencing antiderivatives).
#pragma once

#include <concepts>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "fsq/kernels/gaussian_kernel.hpp"
#include "fsq/kernels/polynomial_kernel.hpp"
#include "fsq/kernels/radial.hpp"

namespace fsq {

/// A kernel chosen at run time (from a scene); numerics are templated on the two concrete
/// types, the polynomial kernels sharing one.
using AnyKernel = std::variant<GaussianKernel, PiecewisePolynomialKernel>;

/// The scene names of the kernels, in the order of the table above.
const std::vector<std::string>& kernel_names();

/// Builds a kernel from its scene name (kernel_names()); b is the Gaussian's support in h and
/// is not read by the others. Throws std::invalid_argument naming the problem.
AnyKernel make_kernel(const std::string& type, double h, double b = 3.0);

/// What every kernel offers; the quadrature code is written against this.
template <class K>
concept RadialKernel = requires(const K& k, double r, double* out) {
  { k.h() } -> std::convertible_to<double>;
  { k.support() } -> std::convertible_to<double>;
  { k.W(r) } -> std::convertible_to<double>;
  { k.dW(r) } -> std::convertible_to<double>;
  { k.dW_over_r(r) } -> std::convertible_to<double>;
  { k.breakpoints() } -> std::convertible_to<std::span<const double>>;
  k.radial_moments(RadialWeight::value, r, r, 0, out);
  k.radial_moments_to_edge(RadialWeight::value, r, 0, out);
  { k.W_gap(r, r) } -> std::convertible_to<double>;
  { k.tail_rounding() } -> std::convertible_to<double>;
  { k.inner_rounding() } -> std::convertible_to<double>;
};

}  // namespace fsq
