// float128_common.hpp: what the three float128 reference generators share (flat_reference.cpp,
// curved_reference.cpp, bench_reference.cpp): the kernels and test fields in float128, the
// single entry point to Boost's tanh-sinh, break-point sorting, Chebyshev series, and the number
// formats of their CSV files.
//
// Like the generators it includes no fsq header and shares no code with lib/: the reference
// values are evidence for fsq only because they come from their own kernel formulas, fields,
// algorithms and precision (boost::multiprecision::float128, 113 bits; tools/reference/SPEC.md).
#pragma once

#include <algorithm>
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <boost/multiprecision/float128.hpp>
#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

extern "C" {
#include <quadmath.h>
}

namespace fsq_reference {

using R = boost::multiprecision::float128;
using boost::math::quadrature::tanh_sinh;

inline const R kPi = boost::math::constants::pi<R>();

// ------------------------------------------------------------------------------------------
// Kernels (h = smoothing length, q = r/h, delta = support radius; SPEC.md "Kernels")
// ------------------------------------------------------------------------------------------
enum class KType { Gaussian, Wendland, Cubic, Quintic, WendlandC4, WendlandC6, Lucy };

/// The kernel's name in the CSV files and in fsq's scene JSON.
inline const char* kernel_name(KType t) {
  switch (t) {
    case KType::Gaussian:
      return "gaussian";
    case KType::Wendland:
      return "wendland_c2";
    case KType::Cubic:
      return "cubic_spline";
    case KType::Quintic:
      return "quintic_spline";
    case KType::WendlandC4:
      return "wendland_c4";
    case KType::WendlandC6:
      return "wendland_c6";
    case KType::Lucy:
      return "lucy";
  }
  return "?";
}

struct Kernel {
  KType type{};
  R h, delta, C;  // C: normalisation constant in front of the shape function
  R h2, eb2;      // h^2, exp(-delta^2/h^2) (Gaussian)

  // The support radius as fsq (and any double-precision code) holds it: delta = b h rounded to
  // double. Near d = delta the values are sensitive to its last bit (h = 0.05: 3 h is not exact).
  static Kernel make(KType t, double h, double b) {
    Kernel k;
    k.type = t;
    k.h = h;
    k.h2 = k.h * k.h;
    switch (t) {
      case KType::Gaussian: {
        k.delta = R(b * h);                     // the double product, as fsq forms it
        const R bb = k.delta * k.delta / k.h2;  // b^2 := delta^2/h^2 with that delta (eq. B1)
        k.eb2 = exp(-bb);
        // 1 - (1 + b^2) e^{-b^2} = P(2, b^2), regularised lower incomplete gamma (no cancellation)
        k.C = 1 / (kPi * k.h2 * boost::math::gamma_p(R(2), bb));
        break;
      }
      case KType::Wendland:
        k.delta = R(2 * h);
        k.C = R(7) / (4 * kPi * k.h2);
        break;
      case KType::Cubic:
        k.delta = R(2 * h);
        k.C = R(10) / (7 * kPi * k.h2);
        break;
      case KType::Quintic:  // Morris, Fox & Zhu (1997), 2-D
        k.delta = R(3 * h);
        k.C = R(7) / (478 * kPi * k.h2);
        break;
      case KType::WendlandC4:  // Dehnen & Aly (2012), Table 1, support 2h
        k.delta = R(2 * h);
        k.C = R(9) / (4 * kPi * k.h2);
        break;
      case KType::WendlandC6:
        k.delta = R(2 * h);
        k.C = R(39) / (14 * kPi * k.h2);
        break;
      case KType::Lucy:  // Lucy (1977), support h
        k.delta = R(h);
        k.C = R(5) / (kPi * k.h2);
        break;
    }
    return k;
  }
  static Kernel gaussian(double h, double b) { return make(KType::Gaussian, h, b); }
  static Kernel wendland(double h) { return make(KType::Wendland, h, 2); }
  static Kernel cubic(double h) { return make(KType::Cubic, h, 2); }

  // W as a function of r^2 and s = delta^2 - r^2 >= 0, s supplied accurately by the caller (from
  // the tanh-sinh endpoint complements): near the support circle the Gaussian's
  // exp(-r^2/h^2) - exp(-b^2) would cancel. No cut-off at r = delta: every caller integrates
  // inside the support by construction, and a cut-off would turn round-off at the support circle
  // (xi^2 + eta^2 rounding to >= delta^2) into a spurious jump of the integrand.
  R W(const R& r2, const R& s) const {
    switch (type) {
      case KType::Gaussian:
        return C * eb2 * expm1(s / h2);  // exp(-r^2/h^2) - exp(-b^2) = e^{-b^2} expm1(s/h^2)
      case KType::Wendland: {
        const R r = sqrt(r2);
        const R q = r / h;
        const R t = s / (delta * (delta + r));  // 1 - q/2 = (delta - r)/delta
        const R t2 = t * t;
        return C * t2 * t2 * (2 * q + 1);
      }
      case KType::Cubic: {
        const R r = sqrt(r2);
        const R q = r / h;
        if (q < 1) return C * (1 - R(1.5) * q * q + R(0.75) * q * q * q);
        const R t = s / (h * (delta + r));  // 2 - q = (delta - r)/h
        return C * R(0.25) * t * t * t;
      }
      case KType::Quintic: {
        const R r = sqrt(r2);
        const R q = r / h;
        // (3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5, the first piece expanded (cancels least at q = 0)
        if (q < 1) return C * (66 - 60 * q * q + 30 * pow(q, 4) - 10 * pow(q, 5));
        const R t = s / (h * (delta + r));  // 3 - q = (delta - r)/h
        if (q < 2) return C * (pow(t, 5) - 6 * pow(2 - q, 5));
        return C * pow(t, 5);
      }
      case KType::WendlandC4: {
        const R q = sqrt(r2) / h;
        const R t = s / (delta * (delta + sqrt(r2)));  // 1 - q/2
        return C * pow(t, 6) * (R(35) / 12 * q * q + 3 * q + 1);
      }
      case KType::WendlandC6: {
        const R q = sqrt(r2) / h;
        const R t = s / (delta * (delta + sqrt(r2)));  // 1 - q/2
        return C * pow(t, 8) * (4 * q * q * q + R(25) / 4 * q * q + 4 * q + 1);
      }
      case KType::Lucy: {
        const R q = sqrt(r2) / h;
        const R t = s / (delta * (delta + sqrt(r2)));  // 1 - q
        return C * t * t * t * (1 + 3 * q);
      }
    }
    return 0;
  }
  // G = W'(r)/r, so that grad W = G (x - x*) = G (-xi, -eta)
  R G(const R& r2, const R& s) const {
    switch (type) {
      case KType::Gaussian:
        return -2 * C / h2 * exp(-r2 / h2);
      case KType::Wendland: {
        const R r = sqrt(r2);
        const R t = s / (delta * (delta + r));
        return -5 * C / h2 * t * t * t;
      }
      case KType::Cubic: {
        const R r = sqrt(r2);
        const R q = r / h;
        if (q < 1) return C / h2 * (-3 + R(2.25) * q);
        const R t = s / (h * (delta + r));
        return -R(0.75) * C * t * t / (h2 * q);
      }
      // The derivatives below are w'(q)/q in closed form (the Wendland functions' and Lucy's
      // carry the factor q; the quintic's first piece is divided out exactly).
      case KType::Quintic: {
        const R r = sqrt(r2);
        const R q = r / h;
        if (q < 1) return C / h2 * (-120 + 120 * q * q - 50 * q * q * q);
        const R t = s / (h * (delta + r));
        if (q < 2) return -5 * C / h2 * (pow(t, 4) - 6 * pow(2 - q, 4)) / q;
        return -5 * C / h2 * pow(t, 4) / q;
      }
      case KType::WendlandC4: {  // w' = -(14/3) q (1 - q/2)^5 (5q/2 + 1)
        const R q = sqrt(r2) / h;
        const R t = s / (delta * (delta + sqrt(r2)));
        return -R(14) / 3 * C / h2 * pow(t, 5) * (R(5) / 2 * q + 1);
      }
      case KType::WendlandC6: {  // w' = -(11/2) q (1 - q/2)^7 (4 q^2 + 7q/2 + 1)
        const R q = sqrt(r2) / h;
        const R t = s / (delta * (delta + sqrt(r2)));
        return -R(11) / 2 * C / h2 * pow(t, 7) * (4 * q * q + R(7) / 2 * q + 1);
      }
      case KType::Lucy: {  // w' = -12 q (1 - q)^2
        const R t = s / (delta * (delta + sqrt(r2)));
        return -12 * C / h2 * t * t;
      }
    }
    return 0;
  }
  /// The radii inside the support where W is not analytic: q = 1 (cubic spline), q = 1, 2
  /// (quintic spline).
  std::vector<R> inner_radii() const {
    if (type == KType::Cubic) return {h};
    if (type == KType::Quintic) return {h, 2 * h};
    return {};
  }
  bool inner_circle() const { return type == KType::Cubic; }   // the q = 1 circle
  bool odd_powers() const { return type != KType::Gaussian; }  // not analytic at r = 0
};

// ------------------------------------------------------------------------------------------
// Fields (SPEC.md "Fields", global coordinates)
// ------------------------------------------------------------------------------------------
enum class FType { Linear, Quadratic, Cubic, CubicP };

inline const char* field_name(FType f) {
  switch (f) {
    case FType::Linear:
      return "linear";
    case FType::Quadratic:
      return "quadratic";
    case FType::Cubic:
      return "cubic";
    case FType::CubicP:
      return "cubic_p";
  }
  return "?";
}
inline R field_p(FType f, const R& x, const R& y) {
  switch (f) {
    case FType::Linear:
      return -y;
    case FType::Quadratic:
      return -y * (1 + x + y);
    case FType::Cubic:
      return -y * (1 + x * x - 2 * x * y + y * y);
    case FType::CubicP:
      return x * x * x - y * y * y + x * y * y;
  }
  return 0;
}
inline void field_u(FType f, const R& x, const R& y, R& ux, R& uy) {
  switch (f) {
    case FType::Linear:
      ux = x;
      uy = -y;
      return;
    case FType::Quadratic:
    case FType::CubicP:  // the quadratic set's u with a cubic p
      ux = x * x + x * y + y * y;
      uy = x * x - 2 * x * y + y * y;
      return;
    case FType::Cubic:
      ux = x * x * x - y * y * x;
      uy = y * y * y - 3 * x * x * y + x * y;
      return;
  }
}
// Exact derivatives of the fields (the figures' analytic curves, the integration-by-parts checks).
inline void field_grad_p(FType f, const R& x, const R& y, R& px, R& py) {
  switch (f) {
    case FType::Linear:  // p = -y
      px = 0;
      py = -1;
      return;
    case FType::Quadratic:  // p = -y - x y - y^2
      px = -y;
      py = -1 - x - 2 * y;
      return;
    case FType::Cubic:  // p = -y - x^2 y + 2 x y^2 - y^3
      px = -2 * x * y + 2 * y * y;
      py = -1 - x * x + 4 * x * y - 3 * y * y;
      return;
    case FType::CubicP:  // p = x^3 - y^3 + x y^2
      px = 3 * x * x + y * y;
      py = -3 * y * y + 2 * x * y;
      return;
  }
}
inline R field_div_u(FType f, const R& x, const R& y) {
  switch (f) {
    case FType::Linear:
      return R(0);  // 1 - 1
    case FType::Quadratic:
      return 2 * x + y + (-2 * x + 2 * y);  // = 3 y
    case FType::Cubic:
      return 3 * x * x - y * y + 3 * y * y - 3 * x * x + x;  // = 2 y^2 + x
    case FType::CubicP:
      return 3 * y;  // the quadratic set's u
  }
  return 0;
}

// ------------------------------------------------------------------------------------------
// Quadrature results and the tanh-sinh entry point
// ------------------------------------------------------------------------------------------
/// An integral: value, absolute error estimate, L1 norm of the integrand.
struct Res {
  R val = 0, err = 0, l1 = 0;
};
inline Res operator+(const Res& a, const Res& b) {
  return {a.val + b.val, a.err + b.err, a.l1 + b.l1};
}
inline Res operator-(const Res& a) { return {-a.val, a.err, a.l1}; }

/// a / Gamma(x) (the S and D forms, eqs. 37, 38, 44), Gamma(x)'s error propagated to first order.
inline Res over_gamma(const Res& a, const Res& gamma) {
  Res r;
  r.val = a.val / gamma.val;
  r.err = a.err / gamma.val + abs(a.val) * gamma.err / (gamma.val * gamma.val);
  return r;
}

/// The single entry point to Boost's tanh_sinh, with a two-argument functor f(x, c): c = a - x
/// (< 0) on the left half of [a, b], c = b - x (> 0) on the right half. Boost 1.74 scales the
/// value and the L1 norm by (b - a)/2 but returns the error estimate of the integral mapped to
/// [-1, 1]: it is rescaled here, so that *err is an absolute error estimate. Non-const
/// reference: with GCC 12 and Boost 1.74, integrate() through a const tanh_sinh& fails overload
/// resolution.
template <class F>
R ts_integrate(tanh_sinh<R>& q, F&& f, const R& a, const R& b, const R& tol, R* err, R* l1) {
  const R v = q.integrate(f, a, b, tol, err, l1);
  if (err) *err *= (b - a) / 2;
  return v;
}
/// The same as a Res; an empty or reversed interval integrates to zero.
template <class F>
Res ts_integrate(tanh_sinh<R>& q, F&& f, const R& a, const R& b, const R& tol) {
  Res r;
  if (!(b > a)) return r;
  r.val = ts_integrate(q, f, a, b, tol, &r.err, &r.l1);
  return r;
}

/// X^2 - x^2 for x in a piece [a, b] of [-X, X], without cancellation at the ends: where the
/// piece ends at X (or -X), the complement c of ts_integrate's functor is X - x (or -(x + X))
/// exactly, so the factor that vanishes there is taken from it.
inline R gap2(const R& x, const R& c, const R& a, const R& b, const R& X) {
  if (c > 0 && b == X) return c * (X + x);
  if (c < 0 && a == -X) return (-c) * (X - x);
  return (X - x) * (X + x);
}

/// lo, the points strictly inside (lo, hi) (sorted, duplicates dropped), hi: the break points of
/// a piecewise integral over [lo, hi].
inline std::vector<R> sorted_inside(std::vector<R> pts, const R& lo, const R& hi) {
  std::vector<R> out{lo};
  std::sort(pts.begin(), pts.end());
  for (const R& p : pts)
    if (p > lo && p < hi && p != out.back()) out.push_back(p);
  out.push_back(hi);
  return out;
}

// ------------------------------------------------------------------------------------------
// Chebyshev series (the tables of Gamma(x*) of the C and D forms)
// ------------------------------------------------------------------------------------------
/// cos(pi (j + 1/2) / n): the j-th of the n first-kind Chebyshev nodes in [-1, 1], descending.
inline R chebyshev_node(int j, int n) { return cos(kPi * (j + R(0.5)) / n); }

/// The coefficients c_k = (2/n) sum_j f_j cos(pi k (j + 1/2) / n) of the series
/// c_0/2 + sum_{k>=1} c_k T_k(x) through the values f_j at the n nodes chebyshev_node(j, n).
inline std::vector<R> chebyshev_coefficients(const std::vector<R>& values) {
  const int n = static_cast<int>(values.size());
  std::vector<R> c(values.size(), R(0));
  for (int k = 0; k < n; ++k) {
    R s = 0;
    for (int j = 0; j < n; ++j) s += values[std::size_t(j)] * cos(kPi * k * (j + R(0.5)) / n);
    c[std::size_t(k)] = 2 * s / n;
  }
  return c;
}

/// c_0/2 + sum_{k>=1} c_k T_k(x) for x in [-1, 1] (Clenshaw's recurrence), c not empty.
inline R chebyshev_sum(const std::vector<R>& c, const R& x) {
  R b1 = 0, b2 = 0;
  for (std::size_t j = c.size() - 1; j >= 1; --j) {
    const R b0 = 2 * x * b1 - b2 + c[j];
    b2 = b1;
    b1 = b0;
  }
  return x * b1 - b2 + c[0] / 2;
}

// ------------------------------------------------------------------------------------------
// Numbers in the CSV files and their headers
// ------------------------------------------------------------------------------------------
/// v in a libquadmath printf format (e.g. "%.0Qe" for a tolerance in a header line).
inline std::string fmt(const R& v, const char* f) {
  char buf[128];
  quadmath_snprintf(buf, sizeof buf, f, v.backend().value());
  return buf;
}
/// A value column: 20 significant digits.
inline std::string csv_value(const R& v) { return fmt(v, "%.19Qe"); }
/// An error column: 2 significant digits.
inline std::string csv_error(const R& e) { return fmt(e, "%.1Qe"); }

/// Wall-clock seconds (the run times in the headers and the progress lines).
inline double now_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace fsq_reference
