#include "fsq/fields/polynomial.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace fsq {
namespace {

const Polynomial2 X = Polynomial2::x();
const Polynomial2 Y = Polynomial2::y();
Polynomial2 C(double c) { return Polynomial2::constant(c); }

// The four fields of the paper, built with the operators (the parser tests build them from
// text): -y(1 + x + y), x^2 + xy + y^2, x^2 - 2xy + y^2 and -y(1 + x^2 - 2xy + y^2).
Polynomial2 field1() { return -Y * (C(1) + X + Y); }
Polynomial2 field2() { return X * X + X * Y + Y * Y; }
Polynomial2 field3() { return X * X - 2.0 * X * Y + Y * Y; }
Polynomial2 field4() { return -Y * (C(1) + X * X - 2.0 * X * Y + Y * Y); }

// Same polynomial with |c_ij|: evaluated at (|x|, |y|) it is the size of the terms of p(x, y).
Polynomial2 majorant(const Polynomial2& p) {
  Polynomial2 m;
  for (int i = 0; i <= p.degree(); ++i) {
    for (int j = 0; i + j <= p.degree(); ++j) m.set_coeff(i, j, std::abs(p.coeff(i, j)));
  }
  return m;
}

Polynomial2 random_polynomial(std::mt19937_64& rng, int degree) {
  std::uniform_real_distribution<double> coefficient(-2.0, 2.0);
  Polynomial2 p;
  for (int i = 0; i <= degree; ++i) {
    for (int j = 0; i + j <= degree; ++j) p.set_coeff(i, j, coefficient(rng));
  }
  return p;
}

TEST(Polynomial2, ZeroHasDegreeMinusOne) {
  // The documented convention: degree -1 for zero, 0 for nonzero constants.
  EXPECT_EQ(Polynomial2().degree(), -1);
  EXPECT_EQ(C(0.0).degree(), -1);
  EXPECT_EQ(C(-3.5).degree(), 0);
  EXPECT_EQ(X.degree(), 1);
  EXPECT_EQ(Y.degree(), 1);
  EXPECT_EQ(Polynomial2(), C(0.0));
}

TEST(Polynomial2, GeneratorsHaveUnitCoefficients) {
  // By definition x = 1 x^1 y^0, y = 1 x^0 y^1, constant(c) = c x^0 y^0.
  EXPECT_EQ(X.coeff(1, 0), 1.0);
  EXPECT_EQ(X.coeff(0, 1), 0.0);
  EXPECT_EQ(Y.coeff(0, 1), 1.0);
  EXPECT_EQ(Y.coeff(1, 0), 0.0);
  EXPECT_EQ(C(2.5).coeff(0, 0), 2.5);
}

TEST(Polynomial2, CoeffOutsideStoredRangeIsZero) {
  // coeff() is documented to return 0 for anything not stored, including negative powers.
  const Polynomial2 p = field2();
  EXPECT_EQ(p.coeff(-1, 0), 0.0);
  EXPECT_EQ(p.coeff(0, -1), 0.0);
  EXPECT_EQ(p.coeff(3, 0), 0.0);
  EXPECT_EQ(p.coeff(1000000, 1000000), 0.0);
  EXPECT_EQ(p.coeff(std::numeric_limits<int>::max(), std::numeric_limits<int>::max()), 0.0);
}

TEST(Polynomial2, SetCoeffGrowsAndTrims) {
  Polynomial2 p;
  p.set_coeff(3, 2, 7.0);  // 7 x^3 y^2: total degree 3 + 2
  EXPECT_EQ(p.degree(), 5);
  EXPECT_EQ(p.coeff(3, 2), 7.0);
  p.set_coeff(1, 0, -1.0);
  EXPECT_EQ(p.degree(), 5);
  p.set_coeff(3, 2, 0.0);  // only -x is left
  EXPECT_EQ(p.degree(), 1);
  EXPECT_EQ(p, -X);
  p.set_coeff(9, 9, 0.0);  // setting a zero outside the stored range changes nothing
  EXPECT_EQ(p.degree(), 1);
}

TEST(Polynomial2, SetCoeffRejectsNegativePowers) {
  // Documented: std::out_of_range for a negative i or j.
  Polynomial2 p;
  EXPECT_THROW(p.set_coeff(-1, 0, 1.0), std::out_of_range);
  EXPECT_THROW(p.set_coeff(0, -1, 1.0), std::out_of_range);
}

TEST(Polynomial2, EqualityIgnoresTrimmedZeros) {
  // p + x^5 - x^5 has the same coefficients as p once the zero row is trimmed.
  const Polynomial2 p = field1();
  EXPECT_EQ(p + X.pow(5) - X.pow(5), p);
  EXPECT_NE(p, p + C(1e-300));
  Polynomial2 q = p;
  q.set_coeff(0, 0, -0.0);  // -0.0 == 0.0 as doubles
  EXPECT_EQ(q, p);
}

TEST(Polynomial2, EvaluatesHandComputedValues) {
  // Values computed by hand from the factored forms; all are exact in binary.
  EXPECT_EQ(field1()(0.5, 2.0), -7.0);     // -2 (1 + 0.5 + 2)
  EXPECT_EQ(field2()(1.0, -3.0), 7.0);     // 1 - 3 + 9
  EXPECT_EQ(field3()(1.5, -0.5), 4.0);     // (1.5 + 0.5)^2
  EXPECT_EQ(field4()(1.0, 1.0), -1.0);     // -(1 + 1 - 2 + 1)
  EXPECT_EQ(field4()(-2.0, 0.5), -3.625);  // -0.5 (1 + 4 + 2 + 0.25)
  EXPECT_EQ(Polynomial2()(3.0, 4.0), 0.0);
}

TEST(Polynomial2, AdditiveIdentities) {
  // Ring axioms; with small integer coefficients every operation is exact, so == is fair.
  const Polynomial2 a = field2() + 3.0 * X;
  const Polynomial2 b = field4() - C(2);
  EXPECT_EQ(a + Polynomial2(), a);
  EXPECT_EQ(a + b, b + a);
  EXPECT_EQ((a + b) + field3(), a + (b + field3()));
  EXPECT_EQ(a - a, Polynomial2());
  EXPECT_EQ(-(-a), a);
  EXPECT_EQ(a - b, a + (-b));
  EXPECT_EQ(2.0 * a, a + a);
  EXPECT_EQ(a * 2.0, 2.0 * a);
  EXPECT_EQ(0.0 * a, Polynomial2());
}

TEST(Polynomial2, MultiplicativeIdentities) {
  // Ring axioms with exactly representable intermediate results, as above.
  const Polynomial2 a = field1();
  const Polynomial2 b = field3() + C(5);
  const Polynomial2 c = X - 2.0 * Y;
  EXPECT_EQ(a * C(1), a);
  EXPECT_EQ(a * Polynomial2(), Polynomial2());
  EXPECT_EQ(a * b, b * a);
  EXPECT_EQ((a * b) * c, a * (b * c));
  EXPECT_EQ(a * (b + c), a * b + a * c);
  EXPECT_EQ((X + Y) * (X - Y), X * X - Y * Y);  // difference of squares
  EXPECT_EQ((a * b).degree(), a.degree() + b.degree());
}

TEST(Polynomial2, PaperFieldsExpand) {
  // Expanded by hand: -y(1 + x + y) = -y - xy - y^2.
  const Polynomial2 f1 = field1();
  EXPECT_EQ(f1.degree(), 2);
  EXPECT_EQ(f1.coeff(0, 1), -1.0);
  EXPECT_EQ(f1.coeff(1, 1), -1.0);
  EXPECT_EQ(f1.coeff(0, 2), -1.0);
  EXPECT_EQ(f1.coeff(0, 0), 0.0);
  // -y(1 + x^2 - 2xy + y^2) = -y - x^2 y + 2 x y^2 - y^3.
  const Polynomial2 f4 = field4();
  EXPECT_EQ(f4.degree(), 3);
  EXPECT_EQ(f4.coeff(0, 1), -1.0);
  EXPECT_EQ(f4.coeff(2, 1), -1.0);
  EXPECT_EQ(f4.coeff(1, 2), 2.0);
  EXPECT_EQ(f4.coeff(0, 3), -1.0);
  EXPECT_EQ(f4.coeff(3, 0), 0.0);
  // x^2 - 2xy + y^2 = (x - y)^2.
  EXPECT_EQ(field3(), (X - Y).pow(2));
}

TEST(Polynomial2, PowMatchesBinomialCoefficients) {
  // Binomial theorem: (x + y)^5 has coefficients 1 5 10 10 5 1.
  const Polynomial2 p = (X + Y).pow(5);
  const double binomial[] = {1, 5, 10, 10, 5, 1};
  EXPECT_EQ(p.degree(), 5);
  for (int j = 0; j <= 5; ++j) EXPECT_EQ(p.coeff(5 - j, j), binomial[j]) << "j = " << j;
  EXPECT_EQ(p.coeff(0, 0), 0.0);
  // (2x)^10 = 1024 x^10; repeated squaring uses exponents 1, 2, 8 here.
  EXPECT_EQ((2.0 * X).pow(10), 1024.0 * X.pow(5) * X.pow(5));
}

TEST(Polynomial2, PowEdgeCases) {
  // Documented: p^0 = 1 also for p = 0; std::invalid_argument for n < 0.
  EXPECT_EQ(field4().pow(0), C(1));
  EXPECT_EQ(Polynomial2().pow(0), C(1));
  EXPECT_EQ(Polynomial2().pow(3), Polynomial2());
  EXPECT_EQ(field4().pow(1), field4());
  EXPECT_THROW(X.pow(-1), std::invalid_argument);
}

TEST(Polynomial2, DerivativesOfPaperFields) {
  // d/dx and d/dy of -y - x^2 y + 2 x y^2 - y^3, by hand.
  const Polynomial2 f4 = field4();
  EXPECT_EQ(f4.dx(), -2.0 * X * Y + 2.0 * Y * Y);
  EXPECT_EQ(f4.dy(), C(-1) - X * X + 4.0 * X * Y - 3.0 * Y * Y);
  // d/dx and d/dy of -y - xy - y^2.
  EXPECT_EQ(field1().dx(), -Y);
  EXPECT_EQ(field1().dy(), C(-1) - X - 2.0 * Y);
  // Mixed partials commute (Schwarz).
  EXPECT_EQ(f4.dx().dy(), f4.dy().dx());
}

TEST(Polynomial2, DerivativesOfLowDegree) {
  // The derivative of a constant (or of zero) is zero; of x^7 y^0 it is 7 x^6.
  EXPECT_EQ(C(4).dx(), Polynomial2());
  EXPECT_EQ(C(4).dy(), Polynomial2());
  EXPECT_EQ(Polynomial2().dx(), Polynomial2());
  EXPECT_EQ(X.pow(7).dx(), 7.0 * X.pow(6));
  EXPECT_EQ(X.pow(7).dy(), Polynomial2());
  EXPECT_EQ(Y.pow(7).dx(), Polynomial2());
}

TEST(Polynomial2, ShiftedSmallIntegersExactly) {
  // (x + y)^2 at (1 + xi, 2 + eta) is (xi + eta + 3)^2, expanded by hand; all exact.
  const Polynomial2 q = (X + Y).pow(2).shifted(1.0, 2.0);
  EXPECT_EQ(q, X * X + 2.0 * X * Y + Y * Y + 6.0 * X + 6.0 * Y + C(9));
  // Shifting by (0, 0) is the identity; shifting a constant changes nothing.
  EXPECT_EQ(field4().shifted(0.0, 0.0), field4());
  EXPECT_EQ(C(3).shifted(5.0, -7.0), C(3));
  EXPECT_EQ(Polynomial2().shifted(5.0, -7.0), Polynomial2());
}

TEST(Polynomial2, ShiftedPaperFieldDyadicPoint) {
  // -(0.25 + eta)(1.75 + xi + eta) = -0.4375 - 0.25 xi - 2 eta - xi eta - eta^2, by hand;
  // dyadic values keep every step exact.
  const Polynomial2 q = field1().shifted(0.5, 0.25);
  EXPECT_EQ(q, C(-0.4375) - 0.25 * X - 2.0 * Y - X * Y - Y * Y);
}

TEST(Polynomial2, ShiftedMatchesDirectEvaluationAtRandomPoints) {
  // q(xi, eta) and p(x0 + xi, y0 + eta) are both computed with O(degree) roundings, each of
  // relative size eps with respect to the terms being summed (Horner and the Taylor shift are
  // sums of products; see Higham, Accuracy and Stability of Numerical Algorithms, 5.1). With
  // cancellation the value itself can be tiny, so the tolerance is relative to the size of the
  // terms, sum |c_ij| (|x0| + |xi|)^i (|y0| + |eta|)^j, times 8 (degree + 1) ulps.
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  const double eps = std::numeric_limits<double>::epsilon();
  for (int trial = 0; trial < 200; ++trial) {
    const std::array paper_fields{field1(), field2(), field3(), field4()};
    const Polynomial2 p = trial < 4 ? paper_fields[static_cast<std::size_t>(trial)]
                                    : random_polynomial(rng, trial % 9);
    const double x0 = coordinate(rng), y0 = coordinate(rng);
    const Polynomial2 q = p.shifted(x0, y0);
    EXPECT_EQ(q.degree(), p.degree());
    const Polynomial2 size = majorant(p);
    for (int point = 0; point < 5; ++point) {
      const double xi = coordinate(rng), eta = coordinate(rng);
      const double terms = size(std::abs(x0) + std::abs(xi), std::abs(y0) + std::abs(eta));
      const double tolerance = 8.0 * (p.degree() + 1) * eps * terms;
      EXPECT_NEAR(q(xi, eta), p(x0 + xi, y0 + eta), tolerance)
          << "trial " << trial << ", p = " << p.to_string() << ", shift (" << x0 << ", " << y0
          << "), point (" << xi << ", " << eta << ")";
    }
  }
}

TEST(Polynomial2, RestrictedY) {
  // -y(1 + t + y) at y = 2 is -6 - 2t, by hand.
  const Polynomial2 r = field1().restricted_y(2.0);
  EXPECT_EQ(r, C(-6) - 2.0 * X);
  // -y(1 + t^2 - 2ty + y^2) at y = -1 is 2 + t^2 + 2t, by hand.
  EXPECT_EQ(field4().restricted_y(-1.0), C(2) + 2.0 * X + X * X);
  // At y0 = 0 only the coefficients c_i0 remain; field 4 has none.
  EXPECT_EQ(field4().restricted_y(0.0), Polynomial2());
  EXPECT_EQ(field2().restricted_y(0.0), X * X);
}

TEST(Polynomial2, AbsBound) {
  // sum |c_ij| r^(i+j) for -y - x^2 y + 2 x y^2 - y^3 at r = 2: 2 + 8 + 16 + 8, by hand.
  EXPECT_EQ(field4().abs_bound(2.0), 34.0);
  EXPECT_EQ(field4().abs_bound(0.0), 0.0);  // no constant term
  EXPECT_EQ(C(-3).abs_bound(0.0), 3.0);
  EXPECT_EQ(Polynomial2().abs_bound(1.0), 0.0);
  EXPECT_THROW(field4().abs_bound(-1.0), std::invalid_argument);
  EXPECT_THROW(field4().abs_bound(std::nan("")), std::invalid_argument);
}

TEST(Polynomial2, AbsBoundHoldsOnTheDisc) {
  // |x|, |y| <= radius on the disc, so |p| <= sum |c_ij| radius^(i+j) by the triangle
  // inequality; the 1 + 1e-12 allows for rounding in both computations.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double radius = 1.5;
  for (int trial = 0; trial < 50; ++trial) {
    const Polynomial2 p = random_polynomial(rng, 1 + trial % 6);
    const double bound = p.abs_bound(radius);
    for (int point = 0; point < 20; ++point) {
      double x = unit(rng), y = unit(rng);
      const double norm = std::hypot(x, y);
      if (norm > 1.0) {
        x /= norm;
        y /= norm;
      }
      EXPECT_LE(std::abs(p(radius * x, radius * y)), bound * (1.0 + 1e-12));
    }
  }
}

TEST(Polynomial2, IsFinite) {
  // is_finite() is false as soon as one coefficient is inf or NaN.
  EXPECT_TRUE(field4().is_finite());
  EXPECT_TRUE(Polynomial2().is_finite());
  EXPECT_FALSE((X + C(std::numeric_limits<double>::infinity())).is_finite());
  EXPECT_FALSE((1e300 * X * (1e300 * Y)).is_finite());  // 1e600 overflows
  EXPECT_FALSE(C(std::nan("")).is_finite());
}

TEST(Polynomial2, ToStringFormat) {
  // The format documented in polynomial.hpp; the first string is its example.
  EXPECT_EQ(field1().to_string(), "-y - x*y - y^2");
  EXPECT_EQ(field2().to_string(), "x^2 + x*y + y^2");
  EXPECT_EQ(field3().to_string(), "x^2 - 2*x*y + y^2");
  EXPECT_EQ(field4().to_string(), "-y - x^2*y + 2*x*y^2 - y^3");
  EXPECT_EQ(Polynomial2().to_string(), "0");
  EXPECT_EQ(C(-1).to_string(), "-1");
  EXPECT_EQ((C(0.1) + 1e-5 * X - 2.5e22 * Y.pow(3)).to_string(), "0.1 + 1e-05*x - 2.5e+22*y^3");
  EXPECT_EQ((X.pow(12) * Y.pow(10)).to_string(), "x^12*y^10");
}

}  // namespace
}  // namespace fsq
