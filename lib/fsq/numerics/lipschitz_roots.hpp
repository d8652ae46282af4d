// Every root of a scalar function on an interval, none missed: isolation by a bound on the
// second derivative (the crossings of a wave with circles and offset curves, and of a
// ray with them, where sampling could step over two close roots or a touching one).
#pragma once

#include <functional>
#include <vector>

namespace fsq {

/// Every root of F on [a, b], given its derivative dF and M >= |F''| on [a, b]: an interval where
/// |dF(a)| + |dF(b)| > M (b - a) has F monotone (a sign change there is solved by TOMS 748); one
/// where |F(a)| + |F(b)| exceeds the local Lipschitz bound (|dF(a)| + |dF(b)| + M (b - a))/2 times
/// its length holds no root; the others are bisected down to 1e-13 (b - a), where a possible
/// touching root (F reaching 0 without changing sign) is listed at the interval's middle. No
/// root is missed, however close two of them are. In increasing order.
std::vector<double> lipschitz_roots(const std::function<double(double)>& F,
                                    const std::function<double(double)>& dF, double M, double a,
                                    double b);

}  // namespace fsq
