// fsq_flat_reference: independent high-precision reference values for the flat free surface.
//
// Contract: tests/reference/SPEC.md.  Free surface y = 0, fluid y <= 0, point x = (x0, -d).
// Every quantity is computed directly from its integrand with nested Boost tanh_sinh quadrature
// in boost::multiprecision::float128 over Cartesian strips (outer eta = y* - y0, inner
// xi = x* - x0), split at every locus where the integrand is not smooth.
//
// Deliberately no fsq header and no fsq code: own kernels, own fields, own algorithm, own precision.

#include <boost/math/quadrature/tanh_sinh.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <boost/multiprecision/float128.hpp>

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

extern "C" {
#include <quadmath.h>
}

namespace {

using R = boost::multiprecision::float128;
using boost::math::quadrature::tanh_sinh;

const R kPi = boost::math::constants::pi<R>();

// ------------------------------------------------------------------------------------------
// Kernels
// ------------------------------------------------------------------------------------------
enum class KType { Gaussian, Wendland, Cubic };

struct Kernel {
  KType type{};
  R h, b, delta, C;  // C: normalisation constant in front of the shape function
  R h2, eb2;         // h^2, exp(-b^2) (Gaussian)

  static Kernel gaussian(const R& h, const R& b) {
    Kernel k;
    k.type = KType::Gaussian;
    k.h = h;
    k.b = b;
    // The support radius as fsq (and any double-precision code) holds it: delta = b h rounded to
    // double. Near d = delta the values are sensitive to its last bit (h = 0.05: 3 h is not exact).
    k.delta = R(static_cast<double>(b * h));
    k.h2 = h * h;
    // eq. (B1) with that delta: b^2 := delta^2 / h^2 (exact in float128 from the doubles)
    const R bb = k.delta * k.delta / k.h2;
    k.eb2 = exp(-bb);
    // 1 - (1 + b^2) e^{-b^2} = P(2, b^2), regularised lower incomplete gamma (no cancellation)
    const R P = boost::math::gamma_p(R(2), bb);
    k.C = 1 / (kPi * k.h2 * P);
    return k;
  }
  static Kernel wendland(const R& h) {
    Kernel k;
    k.type = KType::Wendland;
    k.h = h;
    k.b = 2;
    k.delta = 2 * h;
    k.h2 = h * h;
    k.C = R(7) / (4 * kPi * k.h2);
    return k;
  }
  static Kernel cubic(const R& h) {
    Kernel k;
    k.type = KType::Cubic;
    k.h = h;
    k.b = 2;
    k.delta = 2 * h;
    k.h2 = h * h;
    k.C = R(10) / (7 * kPi * k.h2);
    return k;
  }

  // W as a function of r^2.  No cut-off at r = delta: every caller integrates inside the support
  // by construction, and a cut-off would turn round-off at the support circle (xi^2 + eta^2
  // rounding to >= delta^2) into a spurious jump of the integrand (G(delta) != 0 for the Gaussian).
  R W(const R& r2, const R& s) const {
    // s = delta^2 - r^2 >= 0, supplied accurately by the caller (no cancellation at the support circle)
    switch (type) {
      case KType::Gaussian:
        // exp(-r^2/h^2) - exp(-b^2) = exp(-b^2) expm1(s/h^2)
        return C * eb2 * expm1(s / h2);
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
    }
    return 0;
  }
  // G = W'(r) / r; grad W = G * (x - x*) = G * (-xi, -eta)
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
    }
    return 0;
  }
  bool has_inner_circle() const { return type == KType::Cubic; }  // the q = 1 circle
  bool odd_powers() const { return type != KType::Gaussian; }
};

// ------------------------------------------------------------------------------------------
// Fields
// ------------------------------------------------------------------------------------------
enum class FType { Linear, Quadratic, Cubic };
const char* field_name(FType f) {
  switch (f) {
    case FType::Linear: return "linear";
    case FType::Quadratic: return "quadratic";
    case FType::Cubic: return "cubic";
  }
  return "?";
}
R field_p(FType f, const R& x, const R& y) {
  switch (f) {
    case FType::Linear: return -y;
    case FType::Quadratic: return -y * (1 + x + y);
    case FType::Cubic: return -y * (1 + x * x - 2 * x * y + y * y);
  }
  return 0;
}
void field_u(FType f, const R& x, const R& y, R& ux, R& uy) {
  switch (f) {
    case FType::Linear:
      ux = x;
      uy = -y;
      return;
    case FType::Quadratic:
      ux = x * x + x * y + y * y;
      uy = x * x - 2 * x * y + y * y;
      return;
    case FType::Cubic:
      ux = x * x * x - y * y * x;
      uy = y * y * y - 3 * x * x * y + x * y;
      return;
  }
}

// ------------------------------------------------------------------------------------------
// Quadrature
// ------------------------------------------------------------------------------------------
struct Tol {
  // relative tolerances (Boost: stop when |I_k - I_{k-1}| <= tol * L1).  The estimate is the
  // difference of the last two levels, so the true error is far below it (digits double per level).
  R outer = R("1e-22");
  R inner = R("1e-24");
  // Gamma(x*) inside the C and D integrands (hundreds of nested 2-D integrals per depth): a loose
  // tolerance stops tanh-sinh at an early level whose true error is far below the estimate; the
  // error actually used for Gamma(x*) is measured against a tight recomputation (calibrate()).
  // 0 = kernel default (Gaussian 1e-12 / 1e-14: level 4; polynomial kernels 1e-18 / 1e-20: level 5).
  R g_outer = 0;
  R g_inner = 0;
  std::size_t max_levels = 12;
  // Smallest abscissa complement kept in the tanh-sinh tables (relative distance to an endpoint).
  // Boost's default (4 x FLT128_MIN ~ 1e-4931) makes intervals that start at 0 use t up to ~9.6;
  // every integrand here is bounded, so the neglected end pieces are < 1e-40 x |f| x length.
  R min_complement = R("1e-40");
};
Tol g_tol;
std::string g_extra_args;  // non-default options, echoed in the "# command:" header line
std::string g_only_depth;  // development aid: restrict to one depth ratio
bool g_skip_cd = false;    // --skip-cd: leave out the C and D forms (the nested Gamma(x*) ones)
R g_tol_cd_outer = 0;      // outer tolerance of the integrals that contain Gamma(x*) (0: same as outer)

// One set of quadrature objects per thread and per nesting level.
struct Quads {
  tanh_sinh<R> outer, inner, g_outer, g_inner;
  Quads()
      : outer(g_tol.max_levels, g_tol.min_complement), inner(g_tol.max_levels, g_tol.min_complement),
        g_outer(g_tol.max_levels, g_tol.min_complement), g_inner(g_tol.max_levels, g_tol.min_complement) {}
};
Quads& quads() {
  static thread_local Quads q;
  return q;
}

struct Res {
  R val = 0, err = 0, l1 = 0;
};

std::string fmt(const R& v, const char* f);

// Single entry point to Boost's tanh_sinh.  Note: with GCC 12 and Boost 1.74, calling integrate()
// through a *const* tanh_sinh reference fails overload resolution (hard error), hence non-const refs.
R ts_integrate(tanh_sinh<R>& q, const std::function<R(R, R)>& f, const R& a, const R& b, const R& tol, R* err,
               R* l1) {
  // two-argument functor: f(x, c), c = a - x (< 0) on the left half, b - x (> 0) on the right half
  const R v = q.integrate(f, a, b, tol, err, l1);
  // Boost 1.74 scales the result and the L1 norm by (b - a)/2 but returns the error estimate of
  // the integral mapped to [-1, 1]: rescale it so that it is an absolute error estimate.
  if (err) *err *= (b - a) / 2;
  return v;
}

std::vector<R> sorted_inside(std::vector<R> pts, const R& lo, const R& hi) {
  std::vector<R> out{lo};
  std::sort(pts.begin(), pts.end());
  for (const R& p : pts)
    if (p > lo && p < hi && p != out.back()) out.push_back(p);
  out.push_back(hi);
  return out;
}

// 1-D tanh-sinh over [lo, hi] (a sub-range of [-X, X]) split at the given points; f(x, s) receives
// s = X^2 - x^2, computed from the tanh-sinh endpoint complement near x = +-X (full relative accuracy).
template <class F>
Res integrate_1d(tanh_sinh<R>& q, F&& f, const R& lo, const R& hi, const std::vector<R>& splits, const R& tol,
                 const R& X, const R& X2) {
  Res r;
  if (!(hi > lo)) return r;
  const auto pts = sorted_inside(splits, lo, hi);
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const R a = pts[i], b = pts[i + 1];
    auto fx = [&](R x, R c) -> R {
      R s;
      if (c > 0 && b == X) s = c * (X + x);          // c = X - x
      else if (c < 0 && a == -X) s = (-c) * (X - x);  // -c = x + X
      else s = (X - abs(x)) * (X + abs(x));
      (void)X2;
      return f(x, s);
    };
    R err = 0, l1 = 0;
    const R v = ts_integrate(q, fx, a, b, tol, &err, &l1);
    if (std::getenv("FSQ_REF_DEBUG") && err > R("1e-20"))
      std::fprintf(stderr, "    1d [%s, %s]: val %s err %s l1 %s\n", fmt(a, "%.6Qg").c_str(), fmt(b, "%.6Qg").c_str(),
                   fmt(v, "%.6Qe").c_str(), fmt(err, "%.2Qe").c_str(), fmt(l1, "%.2Qe").c_str());
    r.val += v;
    r.err += err;
    r.l1 += l1;
  }
  return r;
}

// Splits of the inner (xi) interval at a given eta.
std::vector<R> inner_splits(const Kernel& K, const R& eta) {
  std::vector<R> s;
  // kernel centre: odd powers of r for the polynomial kernels (the Gaussian is analytic in r^2,
  // its integrands are entire in xi, no split needed)
  if (K.odd_powers()) s.push_back(R(0));
  if (K.has_inner_circle() && abs(eta) < K.h) {
    const R c = sqrt((K.h - eta) * (K.h + eta));
    s.push_back(-c);
    s.push_back(c);
  }
  return s;
}

template <class F>
Res integrate_strips(const Kernel& K, const R& lo, const R& hi, F&& f, const std::vector<R>& extra_eta,
                     tanh_sinh<R>& qo, tanh_sinh<R>& qi, const R& tol_o, const R& tol_i, bool xi_even);

// 2-D strip integral over Omega_* = B_delta(x) ∩ {y* <= 0}, point at depth d:
// eta in [-delta, min(d, delta)], xi in [-sqrt(delta^2 - eta^2), +sqrt(...)].
// f(xi, eta) -> R.  extra_eta: additional outer split points (Gamma(x*) regime changes).
template <class F>
Res integrate_region(const Kernel& K, const R& d, F&& f, const std::vector<R>& extra_eta,
                     tanh_sinh<R>& qo, tanh_sinh<R>& qi, const R& tol_o, const R& tol_i,
                     bool xi_even = false) {
  // xi_even: the integrand is even in xi (Gamma at depth D): integrate xi in [0, X] and double.
  return integrate_strips(K, -K.delta, std::min(d, K.delta), f, extra_eta, qo, qi, tol_o, tol_i, xi_even);
}

// Strips eta in [lo, hi] (a sub-range of [-delta, delta]) of the full support disc.
template <class F>
Res integrate_strips(const Kernel& K, const R& lo, const R& hi, F&& f, const std::vector<R>& extra_eta,
                     tanh_sinh<R>& qo, tanh_sinh<R>& qi, const R& tol_o, const R& tol_i, bool xi_even) {
  std::vector<R> es = extra_eta;
  if (K.odd_powers()) es.push_back(R(0));  // kernel-centre row (log terms in the strip integral)
  if (K.has_inner_circle()) {
    es.push_back(-K.h);
    es.push_back(K.h);
  }
  const auto pts = sorted_inside(es, lo, hi);
  Res total;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    R max_inner_err = 0;
    const R a_o = pts[i], b_o = pts[i + 1];
    auto F_eta = [&](R eta, R c) -> R {
      // X^2 = delta^2 - eta^2, from the complement when the outer end is at -delta or +delta
      R X2;
      if (c < 0 && a_o == -K.delta) X2 = (-c) * (K.delta - eta);
      else if (c > 0 && b_o == K.delta) X2 = c * (K.delta + eta);
      else X2 = (K.delta - eta) * (K.delta + eta);
      if (!(X2 > 0)) return R(0);
      const R X = sqrt(X2);
      auto g = [&](const R& xi, const R& s) -> R { return f(xi, eta, s); };
      if (xi_even) {
        const Res in = integrate_1d(qi, g, R(0), X, inner_splits(K, eta), tol_i, X, X2);
        if (2 * in.err > max_inner_err) max_inner_err = 2 * in.err;
        return 2 * in.val;
      }
      const Res in = integrate_1d(qi, g, -X, X, inner_splits(K, eta), tol_i, X, X2);
      if (in.err > max_inner_err) max_inner_err = in.err;
      return in.val;
    };
    R err = 0, l1 = 0;
    total.val += ts_integrate(qo, F_eta, pts[i], pts[i + 1], tol_o, &err, &l1);
    if (std::getenv("FSQ_REF_DEBUG"))
      std::fprintf(stderr, "  outer [%s, %s]: err %s l1 %s max inner err %s\n", fmt(pts[i], "%.6Qg").c_str(),
                   fmt(pts[i + 1], "%.6Qg").c_str(), fmt(err, "%.2Qe").c_str(), fmt(l1, "%.2Qe").c_str(),
                   fmt(max_inner_err, "%.2Qe").c_str());
    total.err += err + (pts[i + 1] - pts[i]) * max_inner_err;
    total.l1 += l1;
  }
  return total;
}

// Surface (chord) integral at eta = d: xi in [-a, a], a = sqrt(delta^2 - d^2), only if d < delta.
template <class F>
Res integrate_chord(const Kernel& K, const R& d, F&& f) {
  if (!(d < K.delta)) return Res{};
  const R a2 = (K.delta - d) * (K.delta + d);
  const R a = sqrt(a2);
  return integrate_1d(quads().inner, f, -a, a, inner_splits(K, d), g_tol.inner, a, a2);
}

// ------------------------------------------------------------------------------------------
// Gamma at depth D (for Gamma(x*) in the C and D forms), with a memo keyed on the exact D.
// ------------------------------------------------------------------------------------------
struct GammaStar {
  const Kernel& K;
  std::mutex mu;
  std::map<R, Res> memo;
  R max_err = 0;
  long computed = 0, hits = 0;

  R tol_o, tol_i;     // working tolerances
  R calib_err = 0;    // measured |Gamma*_working - Gamma*_tight| (max over calibration depths)
  R calib_est = 0;    // tanh-sinh estimate of the tight values

  explicit GammaStar(const Kernel& k) : K(k) {
    const bool gauss = K.type == KType::Gaussian;
    tol_o = g_tol.g_outer > 0 ? g_tol.g_outer : R(gauss ? "1e-12" : "1e-18");
    tol_i = g_tol.g_inner > 0 ? g_tol.g_inner : R(gauss ? "1e-14" : "1e-20");
  }

  Res eval(const R& D, const R& to, const R& ti) {
    Quads& q = quads();
    auto w = [&](const R& xi, const R& eta, const R& s) { return K.W(xi * xi + eta * eta, s); };
    // complement form: Gamma(D) = 1 - ∫_{eta in [D, delta]} W (the part of the support disc above
    // the surface; the full-disc integral is 1, checked to 1e-33 by --selfcheck).  Fewer split
    // strips than the direct form, and no cancellation problem since Gamma is O(1).
    Res r = integrate_strips(K, D, K.delta, w, {}, q.g_outer, q.g_inner, to, ti, true);
    r.val = 1 - r.val;
    return r;
  }
  Res eval_direct(const R& D, const R& to, const R& ti) {
    Quads& q = quads();
    auto w = [&](const R& xi, const R& eta, const R& s) { return K.W(xi * xi + eta * eta, s); };
    return integrate_region(K, D, w, {}, q.g_outer, q.g_inner, to, ti, true);
  }

  // Compare the working-tolerance Gamma(D) with a tight recomputation and with the direct
  // (eta in [-delta, D]) strip integral at depths spread over
  // [0, delta) (including next to the regime change at delta); the error bound used for the
  // C and D forms is 10x the largest difference (never below 1e-32).
  void calibrate() {
    const char* fr[] = {"0", "1e-9", "0.01", "0.1", "0.3", "0.5", "0.7", "0.9", "0.99", "0.999999"};
    R md = 0, me = 0;
    for (const char* f : fr) {
      const R D = R(f) * K.delta;
      const Res a = eval(D, tol_o, tol_i);
      const Res b = eval(D, R("1e-27"), R("1e-29"));
      const Res c = eval_direct(D, R("1e-24"), R("1e-26"));  // the other form, as a cross-check
      md = std::max(md, R(abs(a.val - b.val)));
      md = std::max(md, R(abs(a.val - c.val)));
      me = std::max(me, b.err);
    }
    calib_err = std::max(R(10) * std::max(md, me), R("1e-32"));
    calib_est = me;
  }

  R operator()(const R& D) {
    if (D >= K.delta) return R(1);
    {
      std::lock_guard<std::mutex> lock(mu);
      auto it = memo.find(D);
      if (it != memo.end()) {
        ++hits;
        return it->second.val;
      }
    }
    const Res r = eval(D, tol_o, tol_i);
    std::lock_guard<std::mutex> lock(mu);
    memo.emplace(D, r);
    ++computed;
    if (r.err > max_err) max_err = r.err;
    return r.val;
  }
};

// ------------------------------------------------------------------------------------------
// Quantities
// ------------------------------------------------------------------------------------------
struct Row {
  std::string fields, quantity, component;
  R value, error;
};

struct DepthCase {
  std::string ratio_str;
  R ratio, d, x0, y0;
};

struct Config {
  std::string name, kernel_name, label;
  Kernel K;
  std::string h_str, b_str;
};

std::vector<Config> all_configs() {
  std::vector<Config> c;
  c.push_back({"gaussian_h1_b2", "gaussian", "gaussian h=1 b=2", Kernel::gaussian(R(1), R(2)), "1", "2"});
  c.push_back({"gaussian_h1_b3", "gaussian", "gaussian h=1 b=3", Kernel::gaussian(R(1), R(3)), "1", "3"});
  c.push_back({"gaussian_h1_b4", "gaussian", "gaussian h=1 b=4", Kernel::gaussian(R(1), R(4)), "1", "4"});
  c.push_back({"gaussian_h0.05_b3", "gaussian", "gaussian h=0.05 b=3", Kernel::gaussian(R(0.05), R(3)),
               "0.05", "3"});
  c.push_back({"wendland_c2_h1", "wendland_c2", "wendland_c2 h=1 (delta=2h)", Kernel::wendland(R(1)), "1", "2"});
  c.push_back({"cubic_spline_h1", "cubic_spline", "cubic_spline h=1 (delta=2h)", Kernel::cubic(R(1)), "1", "2"});
  return c;
}

const std::vector<std::string> kRatios = {"0",    "1e-12", "1e-6", "0.01", "0.1",      "0.25", "0.5",
                                          "0.75", "0.9",   "0.99", "1-1e-9", "1",      "1.25"};

R parse_ratio(const std::string& s) {
  if (s == "1-1e-9") return 1 - R("1e-9");
  return R(s);
}
std::string ratio_print(const std::string& s) {
  if (s == "1-1e-9") return "0.999999999";
  return s;
}

std::string fmt(const R& v, const char* f) {
  char buf[128];
  quadmath_snprintf(buf, sizeof buf, f, v.backend().value());
  return buf;
}

// Field-independent quantities at one depth.
struct Geo {
  Res gamma, ggx, ggy, ggs_y;
};

Geo compute_geo(const Kernel& K, const DepthCase& c) {
  Quads& q = quads();
  Geo g;
  auto w = [&](const R& xi, const R& eta, const R& s) { return K.W(xi * xi + eta * eta, s); };
  auto gx = [&](const R& xi, const R& eta, const R& s) { return -K.G(xi * xi + eta * eta, s) * xi; };
  auto gy = [&](const R& xi, const R& eta, const R& s) { return -K.G(xi * xi + eta * eta, s) * eta; };
  g.gamma = integrate_region(K, c.d, w, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
  g.ggx = integrate_region(K, c.d, gx, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
  g.ggy = integrate_region(K, c.d, gy, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
  // gradGamma_surface = - ∫_fs W n* dS*, n* = (0, 1)
  auto ws = [&](const R& xi, const R& s) { return K.W(xi * xi + c.d * c.d, s); };
  g.ggs_y = integrate_chord(K, c.d, ws);
  g.ggs_y.val = -g.ggs_y.val;
  return g;
}

std::vector<Row> compute_fields(const Kernel& K, const DepthCase& c, FType f, const Geo& geo, GammaStar& gs) {
  Quads& q = quads();
  const std::string fn = field_name(f);
  const R x0 = c.x0, y0 = c.y0, d = c.d;
  const R p0 = field_p(f, x0, y0);
  R u0x, u0y;
  field_u(f, x0, y0, u0x, u0y);
  const R Gam0 = geo.gamma.val;

  // Outer split points where Gamma(x*) changes regime: depth -y* = delta (and h, cubic spline).
  std::vector<R> gsplits{d - K.delta};
  if (K.has_inner_circle()) gsplits.push_back(d - K.h);

  auto vol = [&](auto&& integrand, bool uses_gstar) {

    Res r = uses_gstar ? integrate_region(K, d, integrand, gsplits, q.outer, q.inner,
                                          g_tol_cd_outer > 0 ? g_tol_cd_outer : g_tol.outer, g_tol.inner)
                       : integrate_region(K, d, integrand, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
    if (uses_gstar) {
      // propagate the (measured) Gamma(x*) error: |delta(1/G)| <= 4 |delta G| for G >= 1/2
      r.err += 4 * gs.calib_err * r.l1;
    }
    return r;
  };
  // depth of x* = -(y0 + eta) = d - eta; one-entry cache (the inner loop runs at fixed eta)
  R last_eta = R(-1e300), last_g = 0;
  auto Gstar = [&](const R& eta) {
    if (eta != last_eta) {
      last_g = gs(d - eta);
      last_eta = eta;
    }
    return last_g;
  };

  // helpers for the integrands (gradW = G * (-xi, -eta))
  auto P = [&](const R& pxi, const R& peta) { return field_p(f, x0 + pxi, y0 + peta); };

  std::vector<Row> rows;
  auto add = [&](const std::string& qn, const std::string& comp, const Res& r) {
    rows.push_back({fn, qn, comp, r.val, r.err});
  };

  // p_mean
  const Res pmean = vol([&](const R& xi, const R& eta, const R& s) { return P(xi, eta) * K.W(xi * xi + eta * eta, s); }, false);
  // gradp_std
  const Res stdx =
      vol([&](const R& xi, const R& eta, const R& s) { return -P(xi, eta) * K.G(xi * xi + eta * eta, s) * xi; }, false);
  const Res stdy =
      vol([&](const R& xi, const R& eta, const R& s) { return -P(xi, eta) * K.G(xi * xi + eta * eta, s) * eta; }, false);
  // gradp_surface = ∫_fs p* W n* dS*
  const Res surfy = integrate_chord(K, d, [&](const R& xi, const R& s) { return field_p(f, x0 + xi, R(0)) * K.W(xi * xi + d * d, s); });
  const Res surfx{};  // n*_x = 0
  // gradp_B
  const Res Bx = vol(
      [&](const R& xi, const R& eta, const R& s) { return -(P(xi, eta) + p0) * K.G(xi * xi + eta * eta, s) * xi; }, false);
  const Res By = vol(
      [&](const R& xi, const R& eta, const R& s) { return -(P(xi, eta) + p0) * K.G(xi * xi + eta * eta, s) * eta; }, false);
  // gradp_C, gradp_D, divu_C need Gamma(x*) at every outer node (skipped with --skip-cd)
  const auto vol_cd = [&](auto&& integrand) { return g_skip_cd ? Res{} : vol(integrand, true); };
  // gradp_C
  const Res Cx = vol_cd(
      [&](const R& xi, const R& eta, const R& s) {
        return -(P(xi, eta) / Gam0 + p0 / Gstar(eta)) * K.G(xi * xi + eta * eta, s) * xi;
      });
  const Res Cy = vol_cd(
      [&](const R& xi, const R& eta, const R& s) {
        return -(P(xi, eta) / Gam0 + p0 / Gstar(eta)) * K.G(xi * xi + eta * eta, s) * eta;
      });
  // gradp_D
  const Res Dx = vol_cd(
      [&](const R& xi, const R& eta, const R& s) {
        return -(P(xi, eta) / Gstar(eta) + p0 / Gam0) * K.G(xi * xi + eta * eta, s) * xi;
      });
  const Res Dy = vol_cd(
      [&](const R& xi, const R& eta, const R& s) {
        return -(P(xi, eta) / Gstar(eta) + p0 / Gam0) * K.G(xi * xi + eta * eta, s) * eta;
      });

  // divergence integrands
  auto udotgradW = [&](const R& xi, const R& eta, const R& s, bool subtract) {
    R ux, uy;
    field_u(f, x0 + xi, y0 + eta, ux, uy);
    if (subtract) {
      ux -= u0x;
      uy -= u0y;
    }
    return -K.G(xi * xi + eta * eta, s) * (ux * xi + uy * eta);
  };
  const Res raw_vol = vol([&](const R& xi, const R& eta, const R& s) { return udotgradW(xi, eta, s, false); }, false);
  const Res raw_surf = integrate_chord(K, d, [&](const R& xi, const R& s) {
    R ux, uy;
    field_u(f, x0 + xi, R(0), ux, uy);
    return uy * K.W(xi * xi + d * d, s);
  });
  const Res dsurf = integrate_chord(K, d, [&](const R& xi, const R& s) {
    R ux, uy;
    field_u(f, x0 + xi, R(0), ux, uy);
    return (uy - u0y) * K.W(xi * xi + d * d, s);
  });
  const Res divB = vol([&](const R& xi, const R& eta, const R& s) { return udotgradW(xi, eta, s, true); }, false);
  const Res divC =
      vol_cd([&](const R& xi, const R& eta, const R& s) { return udotgradW(xi, eta, s, true) / Gstar(eta); });

  const R eG = geo.gamma.err;
  auto quot = [&](const Res& a) {  // a / Gamma(x)
    Res r;
    r.val = a.val / Gam0;
    r.err = a.err / Gam0 + abs(a.val) * eG / (Gam0 * Gam0);
    return r;
  };
  auto sum = [](const Res& a, const Res& b) {
    Res r;
    r.val = a.val + b.val;
    r.err = a.err + b.err;
    return r;
  };

  add("p_mean", "0", pmean);
  add("gradp_std", "x", stdx);
  add("gradp_std", "y", stdy);
  add("gradp_surface", "x", surfx);
  add("gradp_surface", "y", surfy);
  add("gradp_full", "x", sum(stdx, surfx));
  add("gradp_full", "y", sum(stdy, surfy));
  add("gradp_B", "x", Bx);
  add("gradp_B", "y", By);
  add("gradp_S", "x", quot(stdx));
  add("gradp_S", "y", quot(stdy));
  if (!g_skip_cd) {
    add("gradp_C", "x", Cx);
    add("gradp_C", "y", Cy);
    add("gradp_D", "x", Dx);
    add("gradp_D", "y", Dy);
  }
  add("divu_raw", "0", sum(raw_vol, raw_surf));
  add("divu_surface", "0", dsurf);
  add("divu_B", "0", divB);
  const Res full = sum(divB, dsurf);
  add("divu_full", "0", full);
  add("divu_S", "0", quot(full));
  if (!g_skip_cd) add("divu_C", "0", divC);
  add("divu_D", "0", quot(divB));
  return rows;
}

double now_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

int run_config(const Config& cfg, int threads) {
  const double t0 = now_s();
  const Kernel& K = cfg.K;
  std::vector<DepthCase> cases;
  for (const auto& s : kRatios) {
    if (!g_only_depth.empty() && s != g_only_depth) continue;
    DepthCase c;
    c.ratio_str = s;
    c.ratio = parse_ratio(s);
    // The point is rounded to double, as fsq and its tests receive it from the CSV: near d = delta
    // the values are sensitive to the last bit of d (a relative change of ~1e-7 at 1 - 1e-9).
    c.d = R(static_cast<double>(c.ratio * K.delta));
    c.x0 = R(static_cast<double>(R("0.3") * K.h));
    c.y0 = -c.d;
    cases.push_back(c);
  }
  const int nd = static_cast<int>(cases.size());
  std::vector<Geo> geo(nd);
  std::fprintf(stderr, "[%s] phase 1: Gamma, gradGamma at %d depths (%d threads)\n", cfg.name.c_str(), nd, threads);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int i = 0; i < nd; ++i) {
    geo[i] = compute_geo(K, cases[i]);
    std::fprintf(stderr, "[%s]   depth %s done (%.1f s)\n", cfg.name.c_str(), cases[i].ratio_str.c_str(),
                 now_s() - t0);
  }
  GammaStar gs(K);
  gs.calibrate();
  std::fprintf(stderr, "[%s] Gamma(x*) tolerances %s / %s, calibrated error bound %s\n", cfg.name.c_str(),
               fmt(gs.tol_o, "%.0Qe").c_str(), fmt(gs.tol_i, "%.0Qe").c_str(), fmt(gs.calib_err, "%.2Qe").c_str());
  const FType ftypes[3] = {FType::Linear, FType::Quadratic, FType::Cubic};
  std::vector<std::vector<Row>> frows(3 * nd);
  std::fprintf(stderr, "[%s] phase 2: field quantities, %d tasks\n", cfg.name.c_str(), 3 * nd);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int t = 0; t < 3 * nd; ++t) {
    const int fi = t / nd, di = t % nd;
    frows[t] = compute_fields(K, cases[di], ftypes[fi], geo[di], gs);
    std::fprintf(stderr, "[%s]   %s depth %s done (%.1f s)\n", cfg.name.c_str(), field_name(ftypes[fi]),
                 cases[di].ratio_str.c_str(), now_s() - t0);
  }

  // assemble
  struct Out {
    int di;
    Row r;
  };
  std::vector<Out> out;
  for (int i = 0; i < nd; ++i) {
    out.push_back({i, {"none", "Gamma", "0", geo[i].gamma.val, geo[i].gamma.err}});
    out.push_back({i, {"none", "gradGamma", "x", geo[i].ggx.val, geo[i].ggx.err}});
    out.push_back({i, {"none", "gradGamma", "y", geo[i].ggy.val, geo[i].ggy.err}});
    out.push_back({i, {"none", "gradGamma_surface", "x", R(0), R(0)}});
    out.push_back({i, {"none", "gradGamma_surface", "y", geo[i].ggs_y.val, geo[i].ggs_y.err}});
    for (int fi = 0; fi < 3; ++fi)
      for (const Row& r : frows[fi * nd + i]) out.push_back({i, r});
  }
  R maxerr = 0;
  for (const auto& o : out) maxerr = std::max(maxerr, o.r.error);
  const double elapsed = now_s() - t0;

  std::printf("# what: flat free-surface reference values for fsq (issue 2), kernel %s\n", cfg.label.c_str());
  std::printf(
      "# how: Cartesian strips (outer eta = y*-y0, inner xi = x*-x0), nested Boost tanh_sinh in "
      "boost::multiprecision::float128, split at %s, eta=d (surface)%s, and at the Gamma(x*) "
      "regime changes -y*=delta%s; tolerances outer %s inner %s, Gamma(x*) outer %s inner %s; "
      "independent of lib/ (tests/reference/SPEC.md); point x=0.3h, y=-d; b column = delta/h; run time %.0f s "
      "on %d threads\n",
      K.odd_powers() ? "the kernel centre xi=0 and eta=0 (odd powers of r)"
                     : "the support ends only (W analytic in r^2: no kernel-centre split)",
      K.has_inner_circle() ? ", eta=+-h and xi=+-sqrt(h^2-eta^2) (q=1 circle)" : "",
      K.has_inner_circle() ? " and -y*=h" : "", fmt(g_tol.outer, "%.0Qe").c_str(), fmt(g_tol.inner, "%.0Qe").c_str(),
      fmt(gs.tol_o, "%.0Qe").c_str(), fmt(gs.tol_i, "%.0Qe").c_str(), elapsed, threads);
  std::printf(
      "# command: build/release/tests/reference/fsq_flat_reference --config %s%s > reference_data/flat_%s.csv\n",
      cfg.name.c_str(), g_extra_args.c_str(), cfg.name.c_str());
  std::printf(
      "# precision: largest error estimate over the file %s (absolute; per value: outer tanh-sinh estimate + "
      "interval length x largest inner estimate, + 4 x L1 x Gamma(x*) error for C/D; the Gamma(x*) error %s is "
      "10x the largest difference to a tight 1e-27/1e-29 recomputation and to the direct-form strip integral at 10 depths; "
      "Gamma(x*) = 1 - strips over eta in [D, delta]; %ld Gamma(x*) "
      "evaluations, largest own tanh-sinh estimate %s; estimates are pessimistic: |I_k - I_{k-1}|)\n",
      fmt(maxerr, "%.2Qe").c_str(), fmt(gs.calib_err, "%.1Qe").c_str(), gs.computed,
      fmt(gs.max_err, "%.1Qe").c_str());
  std::printf("kernel,h,b,fields,x,y,d_over_delta,quantity,component,value,error\n");
  for (const auto& o : out) {
    const DepthCase& c = cases[o.di];
    std::printf("%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n", cfg.kernel_name.c_str(), cfg.h_str.c_str(), cfg.b_str.c_str(),
                o.r.fields.c_str(), fmt(c.x0, "%.20Qg").c_str(), fmt(c.y0 == 0 ? R(0) : c.y0, "%.20Qg").c_str(),
                ratio_print(c.ratio_str).c_str(), o.r.quantity.c_str(), o.r.component.c_str(),
                fmt(o.r.value, "%.19Qe").c_str(), fmt(o.r.error, "%.1Qe").c_str());
  }
  std::fflush(stdout);
  std::fprintf(stderr, "[%s] done in %.1f s; max error estimate %s; Gamma(x*) evaluations %ld (memo hits %ld)\n",
               cfg.name.c_str(), elapsed, fmt(maxerr, "%.2Qe").c_str(), gs.computed, gs.hits);
  return 0;
}

// ------------------------------------------------------------------------------------------
// Self-checks
// ------------------------------------------------------------------------------------------
int selfcheck(int threads) {
  (void)threads;
  Quads& q = quads();
  auto pr = [](const char* what, const R& v, const R& e) {
    std::printf("%-58s %s  (err est %s)\n", what, fmt(v, "%.25Qe").c_str(), fmt(e, "%.1Qe").c_str());
  };
  // kernel normalisation over the full disc
  for (const auto& cfg : all_configs()) {
    const Kernel& K = cfg.K;
    auto w = [&](const R& xi, const R& eta, const R& s) { return K.W(xi * xi + eta * eta, s); };
    const Res r = integrate_region(K, 2 * K.delta, w, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
    std::string s = "full-disc integral of W, " + cfg.name + " (minus 1)";
    pr(s.c_str(), r.val - 1, r.err);
  }
  // normalisation constant: gamma_p vs expm1 form
  {
    const R b2 = 9;
    const R P1 = boost::math::gamma_p(R(2), b2);
    const R P2 = -expm1(-b2) - b2 * exp(-b2);
    pr("gaussian b=3: gamma_p(2,9) - (-expm1(-9) - 9 e^-9)", P1 - P2, R(0));
  }
  const Kernel K = Kernel::gaussian(R(1), R(3));
  auto w = [&](const R& xi, const R& eta, const R& s) { return K.W(xi * xi + eta * eta, s); };
  auto gx = [&](const R& xi, const R& eta, const R& s) { return -K.G(xi * xi + eta * eta, s) * xi; };
  auto gy = [&](const R& xi, const R& eta, const R& s) { return -K.G(xi * xi + eta * eta, s) * eta; };
  const char* ref[] = {"0.5", "0.76044779901991386", "0.92162678659835138", "0.99781479366078458"};
  const R Ds[] = {R(0), R("0.5"), R(1), R(2)};
  for (int i = 0; i < 4; ++i) {
    const Res r = integrate_region(K, Ds[i], w, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
    char buf[128];
    std::snprintf(buf, sizeof buf, "gaussian h1 b3 Gamma(d=%s) - %s", fmt(Ds[i], "%.2Qg").c_str(), ref[i]);
    pr(buf, r.val - R(ref[i]), r.err);
    std::snprintf(buf, sizeof buf, "gaussian h1 b3 Gamma(d=%s)", fmt(Ds[i], "%.2Qg").c_str());
    pr(buf, r.val, r.err);
  }
  {
    const R d = 1;
    const Res vy = integrate_region(K, d, gy, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
    const Res vx = integrate_region(K, d, gx, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
    auto ws = [&](const R& xi, const R& s) { return K.W(xi * xi + d * d, s); };
    Res s = integrate_chord(K, d, ws);
    pr("gaussian d=1: gradGamma_y (volume)", vy.val, vy.err);
    pr("gaussian d=1: gradGamma_x (volume)", vx.val, vx.err);
    pr("gaussian d=1: gradGamma_surface_y = -int W dxi", -s.val, s.err);
    pr("gaussian d=1: volume - surface (y)", vy.val + s.val, vy.err + s.err);
    pr("gaussian d=1: -gradGamma_y - 0.20757455336962107", -vy.val - R("0.20757455336962107"), vy.err);
    // central difference of Gamma(d) as an independent check of the sign / value of dGamma/dd
    const R hh = R("1e-6");
    const Res gp = integrate_region(K, d + hh, w, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
    const Res gm = integrate_region(K, d - hh, w, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
    pr("gaussian d=1: (Gamma(d+1e-6)-Gamma(d-1e-6))/2e-6 (O(1e-12))", (gp.val - gm.val) / (2 * hh), R(0));
  }
  {
    const R d = R("1.25") * K.delta;
    const Res g = integrate_region(K, d, w, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
    const Res vy = integrate_region(K, d, gy, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
    const Res vx = integrate_region(K, d, gx, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
    pr("gaussian d=1.25 delta: Gamma - 1", g.val - 1, g.err);
    pr("gaussian d=1.25 delta: gradGamma_x", vx.val, vx.err);
    pr("gaussian d=1.25 delta: gradGamma_y", vy.val, vy.err);
  }
  return 0;
}

// timing / convergence probe (development aid)
int probe_main() {
  Quads& q = quads();
  for (const auto& cfg : all_configs()) {
    const Kernel& K = cfg.K;
    long n = 0;
    auto w = [&](const R& xi, const R& eta, const R& s) { ++n; return K.W(xi * xi + eta * eta, s); };
    auto gy = [&](const R& xi, const R& eta, const R& s) { ++n; return -K.G(xi * xi + eta * eta, s) * eta; };
    for (const char* ds : {"0.5", "1"}) {
      const R d = R(ds) * K.h;
      double t0 = now_s();
      n = 0;
      Res r = integrate_region(K, d, w, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
      std::fprintf(stderr, "%s Gamma(d=%s h): %s err %s  n=%ld  %.3f s\n", cfg.name.c_str(), ds,
                   fmt(r.val, "%.30Qe").c_str(), fmt(r.err, "%.2Qe").c_str(), n, now_s() - t0);
      t0 = now_s();
      n = 0;
      r = integrate_region(K, d, w, {}, q.g_outer, q.g_inner, R("1e-18"), R("1e-20"), true);
      std::fprintf(stderr, "%s Gamma*(d=%s h): %s err %s  n=%ld  %.3f s\n", cfg.name.c_str(), ds,
                   fmt(r.val, "%.30Qe").c_str(), fmt(r.err, "%.2Qe").c_str(), n, now_s() - t0);
      t0 = now_s();
      n = 0;
      r = integrate_region(K, d, gy, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
      std::fprintf(stderr, "%s gradGamma_y(d=%s h): %s err %s  n=%ld  %.3f s\n", cfg.name.c_str(), ds,
                   fmt(r.val, "%.30Qe").c_str(), fmt(r.err, "%.2Qe").c_str(), n, now_s() - t0);
    }
  }
  return 0;
}

void usage() {
  std::fprintf(stderr,
               "usage: fsq_flat_reference --config NAME [--threads N] > flat_NAME.csv\n"
               "       fsq_flat_reference --list\n"
               "       fsq_flat_reference --selfcheck\n"
               "options: --tol-outer X --tol-inner X --tol-gouter X --tol-ginner X --max-levels N\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::string config;
  int threads = 2;
  bool list = false, check = false, probe = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        usage();
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--skip-cd") g_extra_args += " --skip-cd";
    if (a.rfind("--tol-", 0) == 0 || a == "--max-levels" || a == "--min-complement")
      g_extra_args += " " + a + " " + std::string(i + 1 < argc ? argv[i + 1] : "");
    if (a == "--config") config = next();
    else if (a == "--threads") threads = std::atoi(next().c_str());
    else if (a == "--list") list = true;
    else if (a == "--selfcheck") check = true;
    else if (a == "--probe") probe = true;
    else if (a == "--tol-outer") g_tol.outer = R(next());
    else if (a == "--tol-inner") g_tol.inner = R(next());
    else if (a == "--tol-gouter") g_tol.g_outer = R(next());
    else if (a == "--tol-ginner") g_tol.g_inner = R(next());
    else if (a == "--max-levels") g_tol.max_levels = std::strtoul(next().c_str(), nullptr, 10);
    else if (a == "--only-depth") g_only_depth = next();
    else if (a == "--skip-cd") g_skip_cd = true;
    else if (a == "--tol-cd-outer") g_tol_cd_outer = R(next());
    else if (a == "--min-complement") g_tol.min_complement = R(next());
    else if (a == "-h" || a == "--help") {
      usage();
      return 0;
    } else {
      usage();
      return 2;
    }
  }
  if (threads < 1) threads = 1;
  const auto cfgs = all_configs();
  if (list) {
    for (const auto& c : cfgs) std::printf("%s\n", c.name.c_str());
    return 0;
  }
  if (check) return selfcheck(threads);
  if (probe) return probe_main();
  for (const auto& c : cfgs)
    if (c.name == config) return run_config(c, threads);
  std::fprintf(stderr, "unknown config '%s' (use --list)\n", config.c_str());
  usage();
  return 2;
}
