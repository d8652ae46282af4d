// The generic baselines of the work-precision study, one per file in bench/baselines/:
//   hcubature_box      libcubature hcubature on the bounding box, integrand x indicator of Omega*
//   hcubature_split    hcubature on the polar sectors of Omega* (Geometry::patches), the best
//   smooth
//                      split we could hand it; hcubature_split_nested also computes every Gamma(x*)
//                      of the C forms by its own nested hcubature (no table)
//   gsl_cquad          GSL CQUAD nested over Cartesian strips
//   boost_gauss_kronrod  Boost.Math adaptive Gauss-Kronrod (G15-K31) nested over strips
//   boost_tanh_sinh    Boost.Math tanh-sinh nested over strips
//   gsl_vegas          GSL VEGAS Monte Carlo on the bounding box with the indicator
//   particle_lattice   particle summation on a square lattice (what an SPH code does); its C forms
//                      use the discrete Gamma_j at each particle
// Apart from the lattice, the C forms take Gamma(x*) from the Problem's provider (fsq's table in
// `fsq bench`): their times are then a lower bound of what the baseline would cost on its own.
#pragma once

#include <vector>

#include "problem.hpp"

namespace fsq::bench {

MethodInfo hcubature_box_method();
MethodInfo hcubature_split_method();
MethodInfo hcubature_split_nested_method();
MethodInfo gsl_cquad_method();
MethodInfo boost_gauss_kronrod_method();
MethodInfo boost_tanh_sinh_method();
MethodInfo gsl_vegas_method();
MethodInfo particle_lattice_method();

/// Every baseline above, in that order.
std::vector<MethodInfo> all_baselines();

}  // namespace fsq::bench
