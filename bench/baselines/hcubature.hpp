// libcubature's hcubature (Genz-Malik, h-adaptive) as used by the two hcubature baselines: a
// vector integrand on a box, tolerance rel (per component) and abs = rel x the problem's scale,
// capped at a number of evaluations. hcubature_1d integrates the free-surface piece.
#pragma once

#include <cstddef>
#include <functional>

#include "problem.hpp"

namespace fsq::bench {

/// f(x, out): x the point (dim coordinates), out the fdim values.
using BoxIntegrand = std::function<void(const double* x, double* out)>;

/// Adds the integral of f over [lo, hi] (dim = 1 or 2) to e (value, estimate, evaluations,
/// converged).
void hcubature_add(unsigned fdim, unsigned dim, const BoxIntegrand& f, const double* lo,
                   const double* hi, double rel, double abs, std::size_t max_eval, Estimate& e);

/// The free-surface piece of div u full by 1-D hcubature (nothing for other quantities).
void hcubature_surface(const Problem& p, double rel, double abs, std::size_t max_eval, Estimate& e);

/// Evaluation cap of the hcubature baselines (per call).
inline constexpr std::size_t kHcubatureMaxEval = 20'000'000;

}  // namespace fsq::bench
