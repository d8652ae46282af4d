// Offsets from a kernel centre formed from the exact input doubles.
//
// The geometry a kernel centre x sees is a set of small offsets: a vertex minus x, the distance
// of x from a side's line, the wave's phase at x. Formed in double from global coordinates they
// carry eps times the size of the coordinates (a side 10^6 delta long, a tank far from the
// origin), not eps times the offset, and a result would depend on where the scene lies. Here
// they come from error-free transformations: the difference and the product of two doubles are
// exactly a double-double hi + lo (Knuth's TwoSum; the fused multiply-add's residual), and the
// sums and products of double-doubles carry a relative error of a few 2^-104 of their operands.
// A side's signed distance from x is then right to a few eps of itself, however long the side
// and wherever it lies, and the wave's phase at x is reduced modulo 2 pi to a few eps of pi.
#pragma once

#include <array>
#include <cmath>
#include <numbers>

namespace fsq {

/// hi + lo with |lo| <= ulp(hi) / 2: a number carried to about 106 bits.
struct DoubleDouble {
  double hi = 0.0, lo = 0.0;
  double value() const { return hi + lo; }
};

/// a + b exactly (Knuth's TwoSum: no condition on the operands' sizes).
inline DoubleDouble two_sum(double a, double b) {
  const double s = a + b, bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

/// a - b exactly.
inline DoubleDouble two_difference(double a, double b) { return two_sum(a, -b); }

/// a b exactly (the fused multiply-add gives the product's rounding error).
inline DoubleDouble two_product(double a, double b) {
  const double p = a * b;
  return {p, std::fma(a, b, -p)};
}

/// Renormalises hi + lo when |hi| >= |lo| (Dekker's FastTwoSum).
inline DoubleDouble fast_two_sum(double hi, double lo) {
  const double s = hi + lo;
  return {s, lo - (s - hi)};
}

/// a + b, to a few 2^-104 of max(|a|, |b|).
inline DoubleDouble operator+(DoubleDouble a, DoubleDouble b) {
  const DoubleDouble s = two_sum(a.hi, b.hi);
  return fast_two_sum(s.hi, s.lo + (a.lo + b.lo));
}
inline DoubleDouble operator-(DoubleDouble a) { return {-a.hi, -a.lo}; }
inline DoubleDouble operator-(DoubleDouble a, DoubleDouble b) { return a + (-b); }

/// a b, to a few 2^-104 of |a b|.
inline DoubleDouble operator*(DoubleDouble a, DoubleDouble b) {
  const DoubleDouble p = two_product(a.hi, b.hi);
  return fast_two_sum(p.hi, p.lo + (a.hi * b.lo + a.lo * b.hi));
}

/// The exact difference of two points, as two double-doubles.
using OffsetDD = std::array<DoubleDouble, 2>;
inline OffsetDD exact_offset(std::array<double, 2> to, std::array<double, 2> from) {
  return {two_difference(to[0], from[0]), two_difference(to[1], from[1])};
}

/// u x v and u . v of two exact offsets, to a few 2^-104 of |u| |v|: the sign of the cross
/// product is exact unless the three points are collinear to within that.
inline DoubleDouble cross(const OffsetDD& u, const OffsetDD& v) {
  return u[0] * v[1] - u[1] * v[0];
}
inline DoubleDouble dot(const OffsetDD& u, const OffsetDD& v) { return u[0] * v[0] + u[1] * v[1]; }

/// k X + phi reduced to [-pi, pi], as a double-double accurate to a few 2^-104 of |k X + phi|
/// (Cody and Waite's reduction: 2 pi = c1 + c2 to 106 bits, so that n c1 and n c2, exact as
/// products, leave a remainder whose error is |n| 6e-33).
inline DoubleDouble reduced_phase(double k, double X, double phi) {
  const DoubleDouble a = two_product(k, X) + DoubleDouble{phi, 0.0};
  constexpr double c1 = 6.283185307179586232;    // 2 pi rounded to double
  constexpr double c2 = 2.4492935982947064e-16;  // 2 pi - c1, rounded
  const double n = std::nearbyint(a.hi / c1);
  const DoubleDouble r = (a - two_product(n, c1)) - two_product(n, c2);
  return fast_two_sum(r.hi, r.lo);
}

/// sin and cos of a double-double angle r (|r.lo| tiny): sin(hi) + lo cos(hi), cos(hi) - lo
/// sin(hi).
struct SinCos {
  double sin, cos;
};
inline SinCos sin_cos(DoubleDouble r) {
  const double s = std::sin(r.hi), c = std::cos(r.hi);
  return {s + r.lo * c, c - r.lo * s};
}

}  // namespace fsq
