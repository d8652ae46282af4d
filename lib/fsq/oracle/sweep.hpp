// Parallel sweeps: a list of points evaluated with one Oracle into a vector, in input order.
//
// OpenMP parallel for over the points (dynamic schedule: the cost of a point depends on its
// depth). Every point is evaluated by the same deterministic code whatever the thread, and
// written to its own slot, so the results are bit-for-bit those of a serial loop for any number
// of threads (tests/unit/oracle/sweep.test.cpp checks 1 against 2 threads). Oracle::evaluate is
// const and shares only read-only state (the Gamma(x*) table, the kernel's cached moments).
#pragma once

#include <array>
#include <span>
#include <vector>

#include "fsq/oracle/oracle.hpp"

namespace fsq {

/// results[i] = oracle.evaluate(points[i]). threads <= 0: OpenMP's default (OMP_NUM_THREADS or
/// the number of cores). An exception thrown by one point is rethrown after the loop.
std::vector<PointResult> evaluate_points(const Oracle& oracle,
                                         std::span<const std::array<double, 2>> points,
                                         int threads = 0);

}  // namespace fsq
