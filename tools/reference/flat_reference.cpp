// fsq_flat_reference: independent high-precision reference values for the flat free surface.
//
// Contract: tools/reference/SPEC.md.  Free surface y = 0, fluid y <= 0, point x = (x0, -d).
// Every quantity is computed directly from its integrand with nested Boost tanh_sinh quadrature
// in boost::multiprecision::float128 over Cartesian strips (outer eta = y* - y0, inner
// xi = x* - x0), split at every locus where the integrand is not smooth.
//
// Deliberately no fsq header and no fsq code: own kernels, own fields, own algorithm, own precision
// (the kernels, fields and quadrature helpers it shares with the other generators are in
// float128_common.hpp).

#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "float128_common.hpp"

namespace {

using namespace fsq_reference;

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
  // 0 = kernel default (Gaussian 1e-12 / 1e-14: level 4; polynomial kernels 1e-18 / 1e-20: level
  // 5).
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
R g_tol_cd_outer = 0;  // outer tolerance of the integrals that contain Gamma(x*) (0: same as outer)

// One set of quadrature objects per thread and per nesting level.
struct Quads {
  tanh_sinh<R> outer, inner, g_outer, g_inner;
  Quads()
      : outer(g_tol.max_levels, g_tol.min_complement),
        inner(g_tol.max_levels, g_tol.min_complement),
        g_outer(g_tol.max_levels, g_tol.min_complement),
        g_inner(g_tol.max_levels, g_tol.min_complement) {}
};
Quads& quads() {
  static thread_local Quads q;
  return q;
}

// 1-D tanh-sinh over [lo, hi] (a sub-range of [-X, X]) split at the given points; f(x, s) receives
// s = X^2 - x^2, computed from the tanh-sinh endpoint complement near x = +-X (full relative
// accuracy).
template <class F>
Res integrate_1d(tanh_sinh<R>& q, F&& f, const R& lo, const R& hi, const std::vector<R>& splits,
                 const R& tol, const R& X) {
  Res r;
  if (!(hi > lo)) return r;
  const auto pts = sorted_inside(splits, lo, hi);
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const R a = pts[i], b = pts[i + 1];
    auto fx = [&](R x, R c) -> R { return f(x, gap2(x, c, a, b, X)); };
    R err = 0, l1 = 0;
    const R v = ts_integrate(q, fx, a, b, tol, &err, &l1);
    if (std::getenv("FSQ_REF_DEBUG") && err > R("1e-20"))
      std::fprintf(stderr, "    1d [%s, %s]: val %s err %s l1 %s\n", fmt(a, "%.6Qg").c_str(),
                   fmt(b, "%.6Qg").c_str(), fmt(v, "%.6Qe").c_str(), fmt(err, "%.2Qe").c_str(),
                   fmt(l1, "%.2Qe").c_str());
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
  for (const R& rho : K.inner_radii()) {  // the circles where the kernel's pieces meet
    if (!(abs(eta) < rho)) continue;
    const R c = sqrt((rho - eta) * (rho + eta));
    s.push_back(-c);
    s.push_back(c);
  }
  return s;
}

template <class F>
Res integrate_strips(const Kernel& K, const R& lo, const R& hi, F&& f,
                     const std::vector<R>& extra_eta, tanh_sinh<R>& qo, tanh_sinh<R>& qi,
                     const R& tol_o, const R& tol_i, bool xi_even);

// 2-D strip integral over Omega_* = B_delta(x) ∩ {y* <= 0}, point at depth d:
// eta in [-delta, min(d, delta)], xi in [-sqrt(delta^2 - eta^2), +sqrt(...)].
// f(xi, eta) -> R.  extra_eta: additional outer split points (Gamma(x*) regime changes).
template <class F>
Res integrate_region(const Kernel& K, const R& d, F&& f, const std::vector<R>& extra_eta,
                     tanh_sinh<R>& qo, tanh_sinh<R>& qi, const R& tol_o, const R& tol_i,
                     bool xi_even = false) {
  // xi_even: the integrand is even in xi (Gamma at depth D): integrate xi in [0, X] and double.
  return integrate_strips(K, -K.delta, std::min(d, K.delta), f, extra_eta, qo, qi, tol_o, tol_i,
                          xi_even);
}

// Strips eta in [lo, hi] (a sub-range of [-delta, delta]) of the full support disc.
template <class F>
Res integrate_strips(const Kernel& K, const R& lo, const R& hi, F&& f,
                     const std::vector<R>& extra_eta, tanh_sinh<R>& qo, tanh_sinh<R>& qi,
                     const R& tol_o, const R& tol_i, bool xi_even) {
  std::vector<R> es = extra_eta;
  if (K.odd_powers()) es.push_back(R(0));  // kernel-centre row (log terms in the strip integral)
  for (const R& rho : K.inner_radii()) {
    es.push_back(-rho);
    es.push_back(rho);
  }
  const auto pts = sorted_inside(es, lo, hi);
  Res total;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    R max_inner_err = 0;
    const R a_o = pts[i], b_o = pts[i + 1];
    auto F_eta = [&](R eta, R c) -> R {
      // X^2 = delta^2 - eta^2, from the complement when the outer end is at -delta or +delta
      const R X2 = gap2(eta, c, a_o, b_o, K.delta);
      if (!(X2 > 0)) return R(0);
      const R X = sqrt(X2);
      auto g = [&](const R& xi, const R& s) -> R { return f(xi, eta, s); };
      if (xi_even) {
        const Res in = integrate_1d(qi, g, R(0), X, inner_splits(K, eta), tol_i, X);
        if (2 * in.err > max_inner_err) max_inner_err = 2 * in.err;
        return 2 * in.val;
      }
      const Res in = integrate_1d(qi, g, -X, X, inner_splits(K, eta), tol_i, X);
      if (in.err > max_inner_err) max_inner_err = in.err;
      return in.val;
    };
    R err = 0, l1 = 0;
    total.val += ts_integrate(qo, F_eta, pts[i], pts[i + 1], tol_o, &err, &l1);
    if (std::getenv("FSQ_REF_DEBUG"))
      std::fprintf(stderr, "  outer [%s, %s]: err %s l1 %s max inner err %s\n",
                   fmt(pts[i], "%.6Qg").c_str(), fmt(pts[i + 1], "%.6Qg").c_str(),
                   fmt(err, "%.2Qe").c_str(), fmt(l1, "%.2Qe").c_str(),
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
  const R a = sqrt((K.delta - d) * (K.delta + d));
  return integrate_1d(quads().inner, f, -a, a, inner_splits(K, d), g_tol.inner, a);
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

  R tol_o, tol_i;   // working tolerances
  R calib_err = 0;  // measured |Gamma*_working - Gamma*_tight| (max over calibration depths)
  R calib_est = 0;  // tanh-sinh estimate of the tight values

  explicit GammaStar(const Kernel& k) : K(k) {
    const bool gauss = K.type == KType::Gaussian;
    tol_o = g_tol.g_outer > 0 ? g_tol.g_outer : R(gauss ? "1e-12" : "1e-18");
    tol_i = g_tol.g_inner > 0 ? g_tol.g_inner : R(gauss ? "1e-14" : "1e-20");
  }

  // 1 - Gamma(D) = ∫_{eta in [D, delta]} W: the part of the support disc above the surface.
  Res cap(const R& D, const R& to, const R& ti) {
    Quads& q = quads();
    auto w = [&](const R& xi, const R& eta, const R& s) { return K.W(xi * xi + eta * eta, s); };
    return integrate_strips(K, D, K.delta, w, {}, q.g_outer, q.g_inner, to, ti, true);
  }
  Res eval(const R& D, const R& to, const R& ti) {
    // complement form: Gamma(D) = 1 - cap(D) (the full-disc integral is 1, checked to 1e-33 by
    // --selfcheck).  Fewer split strips than the direct form, and no cancellation problem since
    // Gamma is O(1).
    Res r = cap(D, to, ti);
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
  c.push_back({"gaussian_h1_b2", "gaussian", "gaussian h=1 b=2", Kernel::gaussian(1, 2), "1", "2"});
  c.push_back({"gaussian_h1_b3", "gaussian", "gaussian h=1 b=3", Kernel::gaussian(1, 3), "1", "3"});
  c.push_back({"gaussian_h1_b4", "gaussian", "gaussian h=1 b=4", Kernel::gaussian(1, 4), "1", "4"});
  c.push_back({"gaussian_h0.05_b3", "gaussian", "gaussian h=0.05 b=3", Kernel::gaussian(0.05, 3),
               "0.05", "3"});
  c.push_back({"wendland_c2_h1", "wendland_c2", "wendland_c2 h=1 (delta=2h)", Kernel::wendland(1),
               "1", "2"});
  c.push_back({"cubic_spline_h1", "cubic_spline", "cubic_spline h=1 (delta=2h)", Kernel::cubic(1),
               "1", "2"});
  c.push_back({"quintic_spline_h1", "quintic_spline", "quintic_spline h=1 (delta=3h)",
               Kernel::make(KType::Quintic, 1, 3), "1", "3"});
  c.push_back({"wendland_c4_h1", "wendland_c4", "wendland_c4 h=1 (delta=2h)",
               Kernel::make(KType::WendlandC4, 1, 2), "1", "2"});
  c.push_back({"wendland_c6_h1", "wendland_c6", "wendland_c6 h=1 (delta=2h)",
               Kernel::make(KType::WendlandC6, 1, 2), "1", "2"});
  c.push_back({"lucy_h1", "lucy", "lucy h=1 (delta=h)", Kernel::make(KType::Lucy, 1, 1), "1", "1"});
  return c;
}

const std::vector<std::string> kRatios = {"0",    "1e-12", "1e-6", "0.01",   "0.1", "0.25", "0.5",
                                          "0.75", "0.9",   "0.99", "1-1e-9", "1",   "1.25"};

R parse_ratio(const std::string& s) {
  if (s == "1-1e-9") return 1 - R("1e-9");
  return R(s);
}
std::string ratio_print(const std::string& s) {
  if (s == "1-1e-9") return "0.999999999";
  return s;
}

// Field-independent quantities at one depth.
struct Geo {
  Res gamma, ggx, ggy, ggs_y;
};

// Gamma(x), eq. (10), at depth d.
Res gamma_at(const Kernel& K, const R& d) {
  Quads& q = quads();
  auto w = [&](const R& xi, const R& eta, const R& s) { return K.W(xi * xi + eta * eta, s); };
  return integrate_region(K, d, w, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
}

// gradGamma (volume form, eq. 16) at depth d, component 0 = x, 1 = y.
Res grad_gamma_at(const Kernel& K, const R& d, int comp) {
  Quads& q = quads();
  auto g = [&](const R& xi, const R& eta, const R& s) {
    return -K.G(xi * xi + eta * eta, s) * (comp == 0 ? xi : eta);
  };
  return integrate_region(K, d, g, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
}

Geo compute_geo(const Kernel& K, const DepthCase& c) {
  Geo g;
  g.gamma = gamma_at(K, c.d);
  g.ggx = grad_gamma_at(K, c.d, 0);
  g.ggy = grad_gamma_at(K, c.d, 1);
  // gradGamma_surface = - ∫_fs W n* dS*, n* = (0, 1)
  auto ws = [&](const R& xi, const R& s) { return K.W(xi * xi + c.d * c.d, s); };
  g.ggs_y = integrate_chord(K, c.d, ws);
  g.ggs_y.val = -g.ggs_y.val;
  return g;
}

// The field integrals at one point x = (x0, -d) for one field set (SPEC.md), each its own nested
// integral of its own integrand. Gamma(x*) in the C and D forms comes from gamma_star(D) (Gamma
// at depth D; 1 for D >= delta) with the absolute error bound gamma_star_err; gamma_x is Gamma(x).
class PointIntegrals {
 public:
  using GammaAtDepth = std::function<R(const R&)>;
  PointIntegrals(const Kernel& K, FType f, const R& x0, const R& d, const Res& gamma_x,
                 GammaAtDepth gamma_star, const R& gamma_star_err)
      : K_(K),
        f_(f),
        x0_(x0),
        y0_(-d),
        d_(d),
        gam0_(gamma_x),
        gstar_(std::move(gamma_star)),
        gstar_err_(gamma_star_err) {
    p0_ = field_p(f, x0_, y0_);
    field_u(f, x0_, y0_, u0x_, u0y_);
    // Outer split points where Gamma(x*) changes regime: depth -y* = delta and every inner
    // radius of the kernel's pieces.
    gsplits_.push_back(d - K.delta);
    for (const R& rho : K.inner_radii()) gsplits_.push_back(d - rho);
  }

  // comp: 0 = x, 1 = y; grad W = G * (-xi, -eta)
  Res p_mean() {
    return vol([&](const R& xi, const R& eta, const R& s) {
      return P(xi, eta) * K_.W(xi * xi + eta * eta, s);
    });
  }
  Res gradp_std(int comp) {
    return vol([&](const R& xi, const R& eta, const R& s) {
      return -P(xi, eta) * K_.G(xi * xi + eta * eta, s) * along(comp, xi, eta);
    });
  }
  // ∫_fs p* W n* dS*, n* = (0, 1) (the x component is 0)
  Res gradp_surface_y() {
    return integrate_chord(K_, d_, [&](const R& xi, const R& s) {
      return field_p(f_, x0_ + xi, R(0)) * K_.W(xi * xi + d_ * d_, s);
    });
  }
  Res gradp_B(int comp) {
    return vol([&](const R& xi, const R& eta, const R& s) {
      return -(P(xi, eta) + p0_) * K_.G(xi * xi + eta * eta, s) * along(comp, xi, eta);
    });
  }
  Res gradp_C(int comp) {  // eq. (39)
    return vol_gstar([&](const R& xi, const R& eta, const R& s) {
      return -(P(xi, eta) / gam0_.val + p0_ / Gstar(eta)) * K_.G(xi * xi + eta * eta, s) *
             along(comp, xi, eta);
    });
  }
  Res gradp_D(int comp) {  // eq. (44)
    return vol_gstar([&](const R& xi, const R& eta, const R& s) {
      return -(P(xi, eta) / Gstar(eta) + p0_ / gam0_.val) * K_.G(xi * xi + eta * eta, s) *
             along(comp, xi, eta);
    });
  }
  Res divu_raw_volume() {
    return vol([&](const R& xi, const R& eta, const R& s) { return udotgradW(xi, eta, s, false); });
  }
  Res divu_raw_surface() {
    return integrate_chord(K_, d_, [&](const R& xi, const R& s) {
      R ux, uy;
      field_u(f_, x0_ + xi, R(0), ux, uy);
      return uy * K_.W(xi * xi + d_ * d_, s);
    });
  }
  Res divu_surface() {
    return integrate_chord(K_, d_, [&](const R& xi, const R& s) {
      R ux, uy;
      field_u(f_, x0_ + xi, R(0), ux, uy);
      return (uy - u0y_) * K_.W(xi * xi + d_ * d_, s);
    });
  }
  Res divu_B() {
    return vol([&](const R& xi, const R& eta, const R& s) { return udotgradW(xi, eta, s, true); });
  }
  Res divu_C() {  // eq. (43)
    return vol_gstar([&](const R& xi, const R& eta, const R& s) {
      return udotgradW(xi, eta, s, true) / Gstar(eta);
    });
  }
  // a / Gamma(x), with Gamma(x)'s error propagated
  Res over_gamma(const Res& a) const { return fsq_reference::over_gamma(a, gam0_); }

 private:
  static const R& along(int comp, const R& xi, const R& eta) { return comp == 0 ? xi : eta; }
  R P(const R& pxi, const R& peta) const { return field_p(f_, x0_ + pxi, y0_ + peta); }
  R udotgradW(const R& xi, const R& eta, const R& s, bool subtract) const {
    R ux, uy;
    field_u(f_, x0_ + xi, y0_ + eta, ux, uy);
    if (subtract) {
      ux -= u0x_;
      uy -= u0y_;
    }
    return -K_.G(xi * xi + eta * eta, s) * (ux * xi + uy * eta);
  }
  // depth of x* = -(y0 + eta) = d - eta; one-entry cache (the inner loop runs at fixed eta)
  R Gstar(const R& eta) {
    if (eta != last_eta_) {
      last_g_ = gstar_(d_ - eta);
      last_eta_ = eta;
    }
    return last_g_;
  }
  template <class F>
  Res vol(F&& integrand) {
    Quads& q = quads();
    return integrate_region(K_, d_, integrand, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
  }
  template <class F>
  Res vol_gstar(F&& integrand) {
    Quads& q = quads();
    Res r = integrate_region(K_, d_, integrand, gsplits_, q.outer, q.inner,
                             g_tol_cd_outer > 0 ? g_tol_cd_outer : g_tol.outer, g_tol.inner);
    // propagate the Gamma(x*) error: |delta(1/G)| <= 4 |delta G| for G >= 1/2
    r.err += 4 * gstar_err_ * r.l1;
    return r;
  }

  const Kernel& K_;
  FType f_;
  R x0_, y0_, d_;
  Res gam0_;
  GammaAtDepth gstar_;
  R gstar_err_;
  R p0_, u0x_ = 0, u0y_ = 0;
  std::vector<R> gsplits_;
  R last_eta_ = R(-1e300), last_g_ = 0;
};

std::vector<Row> compute_fields(const Kernel& K, const DepthCase& c, FType f, const Geo& geo,
                                GammaStar& gs) {
  PointIntegrals I(
      K, f, c.x0, c.d, geo.gamma, [&gs](const R& D) { return gs(D); }, gs.calib_err);
  const std::string fn = field_name(f);
  std::vector<Row> rows;
  auto add = [&](const std::string& qn, const std::string& comp, const Res& r) {
    rows.push_back({fn, qn, comp, r.val, r.err});
  };
  const Res stdx = I.gradp_std(0), stdy = I.gradp_std(1);
  const Res surfx{}, surfy = I.gradp_surface_y();  // n*_x = 0
  add("p_mean", "0", I.p_mean());
  add("gradp_std", "x", stdx);
  add("gradp_std", "y", stdy);
  add("gradp_surface", "x", surfx);
  add("gradp_surface", "y", surfy);
  add("gradp_full", "x", stdx + surfx);
  add("gradp_full", "y", stdy + surfy);
  add("gradp_B", "x", I.gradp_B(0));
  add("gradp_B", "y", I.gradp_B(1));
  add("gradp_S", "x", I.over_gamma(stdx));
  add("gradp_S", "y", I.over_gamma(stdy));
  // C and D need Gamma(x*) at every outer node (skipped with --skip-cd)
  if (!g_skip_cd) {
    add("gradp_C", "x", I.gradp_C(0));
    add("gradp_C", "y", I.gradp_C(1));
    add("gradp_D", "x", I.gradp_D(0));
    add("gradp_D", "y", I.gradp_D(1));
  }
  add("divu_raw", "0", I.divu_raw_volume() + I.divu_raw_surface());
  const Res dsurf = I.divu_surface(), divB = I.divu_B();
  add("divu_surface", "0", dsurf);
  add("divu_B", "0", divB);
  const Res full = divB + dsurf;
  add("divu_full", "0", full);
  add("divu_S", "0", I.over_gamma(full));
  if (!g_skip_cd) add("divu_C", "0", I.divu_C());
  add("divu_D", "0", I.over_gamma(divB));
  return rows;
}

// The 13 depth ratios of a configuration (or the one of --only-depth), each point as a double.
std::vector<DepthCase> depth_cases(const Kernel& K) {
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
  return cases;
}

// The field-independent rows of a point, in the files' order.
std::vector<Row> geo_rows(const Geo& g) {
  return {{"none", "Gamma", "0", g.gamma.val, g.gamma.err},
          {"none", "gradGamma", "x", g.ggx.val, g.ggx.err},
          {"none", "gradGamma", "y", g.ggy.val, g.ggy.err},
          {"none", "gradGamma_surface", "x", R(0), R(0)},
          {"none", "gradGamma_surface", "y", g.ggs_y.val, g.ggs_y.err}};
}

// A row of a configuration's file: the depth it belongs to and its value.
struct ConfigRow {
  int di;
  Row r;
};

/// "" for a kernel of one piece; else prefix and its inner radii in h ("h", "2h"), comma-joined.
std::string inner_radii_text(const Kernel& K, const std::string& prefix) {
  std::string s;
  for (const R& rho : K.inner_radii()) {
    const int m = static_cast<int>(rho / K.h + R(0.5));
    s += (s.empty() ? prefix : std::string(",")) + (m == 1 ? "" : std::to_string(m)) + "h";
  }
  return s;
}

void write_config(const Config& cfg, const std::vector<DepthCase>& cases,
                  const std::vector<ConfigRow>& out, const GammaStar& gs, const R& maxerr,
                  double elapsed, int threads) {
  const Kernel& K = cfg.K;
  std::printf("# what: flat free-surface reference values for fsq, kernel %s\n", cfg.label.c_str());
  std::printf(
      "# how: Cartesian strips (outer eta = y*-y0, inner xi = x*-x0), nested Boost tanh_sinh in "
      "boost::multiprecision::float128, split at %s, eta=d (surface)%s, and at the Gamma(x*) "
      "regime changes -y*=delta%s; tolerances outer %s inner %s, Gamma(x*) outer %s inner %s; "
      "independent of lib/ (tools/reference/SPEC.md); point x=0.3h, y=-d; b column = delta/h; run "
      "time %.0f s "
      "on %d threads\n",
      K.odd_powers() ? "the kernel centre xi=0 and eta=0 (odd powers of r)"
                     : "the support ends only (W analytic in r^2: no kernel-centre split)",
      inner_radii_text(K, ", eta=+-rho and xi=+-sqrt(rho^2-eta^2) at the piece circles rho=")
          .c_str(),
      inner_radii_text(K, " and -y*=").c_str(), fmt(g_tol.outer, "%.0Qe").c_str(),
      fmt(g_tol.inner, "%.0Qe").c_str(), fmt(gs.tol_o, "%.0Qe").c_str(),
      fmt(gs.tol_i, "%.0Qe").c_str(), elapsed, threads);
  std::printf(
      "# command: build/release/tools/reference/fsq_flat_reference --config %s%s > "
      "reference_data/flat_%s.csv\n",
      cfg.name.c_str(), g_extra_args.c_str(), cfg.name.c_str());
  std::printf(
      "# precision: largest error estimate over the file %s (absolute; per value: outer tanh-sinh "
      "estimate + "
      "interval length x largest inner estimate, + 4 x L1 x Gamma(x*) error for C/D; the Gamma(x*) "
      "error %s is "
      "10x the largest difference to a tight 1e-27/1e-29 recomputation and to the direct-form "
      "strip integral at 10 depths; "
      "Gamma(x*) = 1 - strips over eta in [D, delta]; %ld Gamma(x*) "
      "evaluations, largest own tanh-sinh estimate %s; estimates are pessimistic: |I_k - "
      "I_{k-1}|)\n",
      fmt(maxerr, "%.2Qe").c_str(), fmt(gs.calib_err, "%.1Qe").c_str(), gs.computed,
      fmt(gs.max_err, "%.1Qe").c_str());
  std::printf("kernel,h,b,fields,x,y,d_over_delta,quantity,component,value,error\n");
  for (const ConfigRow& o : out) {
    const DepthCase& c = cases[o.di];
    std::printf("%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n", cfg.kernel_name.c_str(), cfg.h_str.c_str(),
                cfg.b_str.c_str(), o.r.fields.c_str(), fmt(c.x0, "%.20Qg").c_str(),
                fmt(c.y0 == 0 ? R(0) : c.y0, "%.20Qg").c_str(), ratio_print(c.ratio_str).c_str(),
                o.r.quantity.c_str(), o.r.component.c_str(), csv_value(o.r.value).c_str(),
                csv_error(o.r.error).c_str());
  }
  std::fflush(stdout);
}

int run_config(const Config& cfg, int threads) {
  const double t0 = now_s();
  const Kernel& K = cfg.K;
  const std::vector<DepthCase> cases = depth_cases(K);
  const int nd = static_cast<int>(cases.size());
  std::vector<Geo> geo(nd);
  std::fprintf(stderr, "[%s] phase 1: Gamma, gradGamma at %d depths (%d threads)\n",
               cfg.name.c_str(), nd, threads);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int i = 0; i < nd; ++i) {
    geo[i] = compute_geo(K, cases[i]);
    std::fprintf(stderr, "[%s]   depth %s done (%.1f s)\n", cfg.name.c_str(),
                 cases[i].ratio_str.c_str(), now_s() - t0);
  }
  GammaStar gs(K);
  gs.calibrate();
  std::fprintf(stderr, "[%s] Gamma(x*) tolerances %s / %s, calibrated error bound %s\n",
               cfg.name.c_str(), fmt(gs.tol_o, "%.0Qe").c_str(), fmt(gs.tol_i, "%.0Qe").c_str(),
               fmt(gs.calib_err, "%.2Qe").c_str());
  const FType ftypes[3] = {FType::Linear, FType::Quadratic, FType::Cubic};
  std::vector<std::vector<Row>> frows(3 * nd);
  std::fprintf(stderr, "[%s] phase 2: field quantities, %d tasks\n", cfg.name.c_str(), 3 * nd);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int t = 0; t < 3 * nd; ++t) {
    const int fi = t / nd, di = t % nd;
    frows[t] = compute_fields(K, cases[di], ftypes[fi], geo[di], gs);
    std::fprintf(stderr, "[%s]   %s depth %s done (%.1f s)\n", cfg.name.c_str(),
                 field_name(ftypes[fi]), cases[di].ratio_str.c_str(), now_s() - t0);
  }

  std::vector<ConfigRow> out;
  for (int i = 0; i < nd; ++i) {
    for (const Row& r : geo_rows(geo[i])) out.push_back({i, r});
    for (int fi = 0; fi < 3; ++fi)
      for (const Row& r : frows[fi * nd + i]) out.push_back({i, r});
  }
  R maxerr = 0;
  for (const auto& o : out) maxerr = std::max(maxerr, o.r.error);
  const double elapsed = now_s() - t0;
  write_config(cfg, cases, out, gs, maxerr, elapsed, threads);
  std::fprintf(
      stderr,
      "[%s] done in %.1f s; max error estimate %s; Gamma(x*) evaluations %ld (memo hits %ld)\n",
      cfg.name.c_str(), elapsed, fmt(maxerr, "%.2Qe").c_str(), gs.computed, gs.hits);
  return 0;
}

// ------------------------------------------------------------------------------------------
// Case lists: single points with their own kernel and field sets (SPEC.md, "Case lists")
// ------------------------------------------------------------------------------------------
struct PointCase {
  std::string kernel_name, h_str, b_str;
  Kernel K;
  double x0, y0;  // the point as fsq receives it (doubles)
  std::vector<FType> fields;
};

struct CaseList {
  std::string name, label;
  std::vector<PointCase> cases;
};

// sharp_cd: points where an error bound that holds over all depths overestimates the C and D
// errors most (tests/reference/flat_reference.test.cpp holds fsq's estimates there within 100x of
// the true errors): the Gaussian with b = 4 near the surface with a cubic p, and with b = 6 at
// depth 0.98 delta (where 1 - Gamma(x*) is ~1e-15 over much of the support), plus b = 6 at two
// other depths.
std::vector<CaseList> all_case_lists() {
  const Kernel b4 = Kernel::gaussian(0.1, 4), b6 = Kernel::gaussian(0.01, 6);
  const FType Q = FType::Quadratic, P = FType::CubicP;
  CaseList sharp{
      "sharp_cd", "sharpness of the C and D estimates: gaussian h=0.1 b=4 and h=0.01 b=6", {}};
  sharp.cases.push_back({"gaussian", "0.1", "4", b4, 0.2, -0.07, {P, Q}});
  sharp.cases.push_back({"gaussian", "0.01", "6", b6, 0.0, -0.059, {Q, P}});
  for (double d : {0.0, 0.03}) sharp.cases.push_back({"gaussian", "0.01", "6", b6, 0.003, -d, {Q}});
  return {sharp};
}

struct CaseRows {
  Geo geo;
  std::vector<std::vector<Row>> fields;
};

// Every case's rows; Gamma(x*) per kernel (keyed by its label), calibrated once.
std::vector<CaseRows> compute_case_list(const CaseList& list, int threads,
                                        std::map<std::string, std::unique_ptr<GammaStar>>& stars) {
  std::vector<CaseRows> out(list.cases.size());
  for (const auto& c : list.cases) {
    const std::string key = c.kernel_name + " h=" + c.h_str + " b=" + c.b_str;
    if (stars.count(key)) continue;
    stars[key] = std::make_unique<GammaStar>(c.K);
    stars[key]->calibrate();
  }
  struct Task {
    std::size_t c, f;
  };
  std::vector<Task> tasks;
  for (std::size_t c = 0; c < list.cases.size(); ++c) {
    out[c].fields.resize(list.cases[c].fields.size());
    for (std::size_t f = 0; f < list.cases[c].fields.size(); ++f) tasks.push_back({c, f});
  }
  for (std::size_t c = 0; c < list.cases.size(); ++c) {
    const PointCase& pc = list.cases[c];
    DepthCase dc{"", R(0), R(-pc.y0), R(pc.x0), R(pc.y0)};
    out[c].geo = compute_geo(pc.K, dc);
  }
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int t = 0; t < int(tasks.size()); ++t) {
    const PointCase& pc = list.cases[tasks[t].c];
    DepthCase dc{"", R(0), R(-pc.y0), R(pc.x0), R(pc.y0)};
    GammaStar& gs = *stars.at(pc.kernel_name + " h=" + pc.h_str + " b=" + pc.b_str);
    out[tasks[t].c].fields[tasks[t].f] =
        compute_fields(pc.K, dc, pc.fields[tasks[t].f], out[tasks[t].c].geo, gs);
    std::fprintf(stderr, "[%s]   case %zu %s done\n", list.name.c_str(), tasks[t].c,
                 field_name(pc.fields[tasks[t].f]));
  }
  return out;
}

int run_case_list(const CaseList& list, int threads) {
  const double t0 = now_s();
  std::map<std::string, std::unique_ptr<GammaStar>> stars;
  const auto rows = compute_case_list(list, threads, stars);
  R maxerr = 0, calib = 0;
  for (const auto& cr : rows)
    for (const auto& f : cr.fields)
      for (const Row& r : f) maxerr = std::max(maxerr, r.error);
  for (const auto& [key, gs] : stars) calib = std::max(calib, gs->calib_err);
  std::printf("# what: flat free-surface reference values for fsq, case list %s: %s\n",
              list.name.c_str(), list.label.c_str());
  std::printf(
      "# how: as the kernel configurations (Cartesian strips, nested Boost tanh_sinh in "
      "boost::multiprecision::float128, split at the support ends, eta=d and -y*=delta), each case "
      "its own "
      "kernel, point and field sets; tolerances outer %s inner %s; independent of lib/ "
      "(tools/reference/SPEC.md); "
      "b column = delta/h; run time %.0f s on %d threads\n",
      fmt(g_tol.outer, "%.0Qe").c_str(), fmt(g_tol.inner, "%.0Qe").c_str(), now_s() - t0, threads);
  std::printf(
      "# command: build/release/tools/reference/fsq_flat_reference --cases %s%s > "
      "reference_data/flat_%s.csv\n",
      list.name.c_str(), g_extra_args.c_str(), list.name.c_str());
  std::printf(
      "# precision: largest error estimate over the file %s (absolute; as the kernel "
      "configurations'); the "
      "largest Gamma(x*) error %s (10x the largest difference to a tight recomputation and the "
      "direct form)\n",
      fmt(maxerr, "%.2Qe").c_str(), fmt(calib, "%.1Qe").c_str());
  std::printf("kernel,h,b,fields,x,y,d_over_delta,quantity,component,value,error\n");
  for (std::size_t c = 0; c < rows.size(); ++c) {
    const PointCase& pc = list.cases[c];
    auto print = [&](const Row& r) {
      std::printf("%s,%s,%s,%s,%.17g,%.17g,%.17g,%s,%s,%s,%s\n", pc.kernel_name.c_str(),
                  pc.h_str.c_str(), pc.b_str.c_str(), r.fields.c_str(), pc.x0,
                  pc.y0 == 0 ? 0.0 : pc.y0, double(R(-pc.y0) / pc.K.delta), r.quantity.c_str(),
                  r.component.c_str(), csv_value(r.value).c_str(), csv_error(r.error).c_str());
    };
    for (const Row& r : geo_rows(rows[c].geo)) print(r);
    for (const auto& f : rows[c].fields)
      for (const Row& r : f) print(r);
  }
  std::fflush(stdout);
  std::fprintf(stderr, "[%s] done in %.1f s; max error estimate %s\n", list.name.c_str(),
               now_s() - t0, fmt(maxerr, "%.2Qe").c_str());
  return 0;
}

// ------------------------------------------------------------------------------------------
// Figure mode: the flat-surface curves of the paper's Fig. 3 and Figs. 6-11
// ------------------------------------------------------------------------------------------
// Gamma(D) at depth D as a Chebyshev series in t = sqrt(delta - D), for the Gaussian.
// The C curves need Gamma(x*) at every outer node of every C integral at 201 points: as a nested
// strip integral each, hours in float128. Gamma at depth D depends on D only, and for the
// Gaussian 1 - Gamma(D) = ∫_D^delta sqrt(delta^2 - eta^2) E(eta) deta with E entire, which is
// analytic in t on [0, sqrt(delta)] (the cap's (delta - D)^{5/2} at D = delta becomes t^5 times a
// series); its nearest singularity, D = -delta, is at t = sqrt(2 delta), so a Chebyshev series in
// t converges geometrically. The table is built from tight strip integrals at kNodes first-kind
// Chebyshev nodes and checked against the other (direct, eta in [-delta, D]) strip form at
// depths between the nodes; the error bound used is 10x the largest difference.
struct GammaDepthTable {
  static constexpr int kNodes = 96;
  R delta, sqrt_delta;
  std::vector<R> c;  // Chebyshev coefficients of 1 - Gamma in x = 2 t / sqrt(delta) - 1
  R check_diff = 0;  // largest |table - direct strip integral| at the check depths
  R node_est = 0;    // largest tanh-sinh estimate of the node values
  R bound = 0;       // error bound used for Gamma(x*): 10 x max(check_diff, node_est), >= 1e-32
  int checks = 0;

  R one_minus_gamma(const R& D) const {
    if (D >= delta) return R(0);
    const R t = sqrt(delta - D);
    return chebyshev_sum(c, 2 * t / sqrt_delta - 1);
  }
  R operator()(const R& D) const { return D >= delta ? R(1) : 1 - one_minus_gamma(D); }

  GammaDepthTable(const Kernel& K, int threads) : delta(K.delta), sqrt_delta(sqrt(K.delta)) {
    if (K.type != KType::Gaussian)
      throw std::runtime_error("GammaDepthTable: Gaussian kernel only");
    GammaStar gs(K);
    const int n = kNodes;
    std::vector<R> g(n), est(n);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (int j = 0; j < n; ++j) {
      const R t = sqrt_delta * (chebyshev_node(j, n) + 1) / 2;
      const Res r = gs.cap(delta - t * t, R("1e-27"), R("1e-29"));
      g[j] = r.val;
      est[j] = r.err;
    }
    c = chebyshev_coefficients(g);
    for (const R& e : est) node_est = std::max(node_est, e);
    // Check depths: between the nodes, near the surface, next to D = delta (the regime change).
    std::vector<R> fr;
    for (int m = 0; m < 20; ++m) fr.push_back((m + R("0.3183")) / 20);
    for (const char* f : {"0", "1e-9", "0.999", "0.999999", "0.999999999"}) fr.push_back(R(f));
    std::vector<R> diff(fr.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (int m = 0; m < int(fr.size()); ++m) {
      const R D = fr[m] * delta;
      diff[m] = abs((*this)(D)-gs.eval_direct(D, R("1e-24"), R("1e-26")).val);
    }
    for (const R& d : diff) check_diff = std::max(check_diff, d);
    checks = int(fr.size());
    bound = std::max(R(10) * std::max(check_diff, node_est), R("1e-32"));
  }
};

// One curve of a figure: quantity (SPEC name, or gradp_exact / divu_exact), component, field set,
// kernel, and the abscissae |y| = extent * i / 200 at x = (0, -|y|) (the doubles fsq computes).
struct FigCurve {
  int panel = 1;
  std::string quantity;
  std::string component;  // "x", "y" or "0"
  FType fields = FType::Linear;
  std::string kernel = "gaussian";  // gaussian, wendland_c2, cubic_spline
  double h = 0.05, b = 3;           // b: delta / h for the Gaussian
  double extent = 0;                // 0: the support delta
  int points = 201;  // abscissae; Fig. 3: 241 (its kernels' d = h, 2h, 3h on the grid)
};

int g_figure_points =
    0;  // --figure-points N: every curve at N points (development aid; 0: the figure's own)
int figure_points(const FigCurve& c) { return g_figure_points > 0 ? g_figure_points : c.points; }

Kernel figure_kernel(const FigCurve& c) {
  if (c.kernel == "wendland_c2") return Kernel::wendland(c.h);
  if (c.kernel == "cubic_spline") return Kernel::cubic(c.h);
  return Kernel::gaussian(c.h, c.b);
}
double figure_extent(const FigCurve& c) {
  if (c.extent > 0) return c.extent;
  return c.kernel == "gaussian" ? c.b * c.h : 2.0 * c.h;  // the support delta, as a double
}
// The field the curve's quantity reads, in fsq's scene syntax (the fields of field_p / field_u).
std::string figure_field_text(const FigCurve& c) {
  const bool gradp = c.quantity.rfind("gradp", 0) == 0, divu = c.quantity.rfind("divu", 0) == 0;
  if (gradp) return c.fields == FType::Linear ? "p = -y" : "p = -y*(1 + x + y)";
  if (divu)
    return c.fields == FType::Linear ? "u = (x, -y)" : "u = (x^2 + x*y + y^2, x^2 - 2*x*y + y^2)";
  return "-";
}

const std::vector<int> kFigureNumbers = {3, 6, 7, 8, 9, 10, 11};

// The paper's Appendix B (docs/paper.md#figures), b = 3. The arrow sketches of Figs. 10 and 11
// (right panels) are the field itself, not integrals: no reference.
std::vector<FigCurve> figure_curves(int n, double b) {
  auto gp = [b](int panel, const char* q, const char* comp, FType f, double h) {
    return FigCurve{panel, q, comp, f, "gaussian", h, b, 0.0, 201};
  };
  const FType L = FType::Linear, Q = FType::Quadratic;
  switch (n) {
    case 3: {
      std::vector<FigCurve> v;
      for (int panel : {1, 2})
        for (const char* k : {"gaussian", "wendland_c2", "cubic_spline"}) {
          FigCurve c =
              gp(panel, panel == 1 ? "Gamma" : "gradGamma", panel == 1 ? "0" : "y", L, 1.0);
          c.kernel = k;
          c.extent =
              std::max(b, 2.0);  // |y|/h over the Gaussian's support, at least the others' 2h
          c.points =
              241;  // |y|/h = 3 i / 240: d = h (cubic spline's q = 1), 2h, 3h are grid points
          v.push_back(c);
        }
      return v;
    }
    case 6:
      return {gp(1, "gradp_exact", "y", L, 0.05), gp(1, "gradp_std", "y", L, 0.05),
              gp(1, "gradp_std", "y", L, 0.02),   gp(2, "gradp_exact", "y", L, 0.05),
              gp(2, "gradp_B", "y", L, 0.05),     gp(2, "gradp_std", "y", L, 0.05)};
    case 7:
      return {gp(1, "gradp_exact", "y", Q, 0.05), gp(1, "gradp_std", "y", Q, 0.05),
              gp(1, "gradp_B", "y", Q, 0.05),     gp(1, "gradp_S", "y", Q, 0.05),
              gp(2, "gradp_exact", "x", Q, 0.05), gp(2, "gradp_std", "x", Q, 0.05),
              gp(2, "gradp_S", "x", Q, 0.05)};
    case 8:
      return {gp(1, "gradp_exact", "y", L, 0.05), gp(1, "gradp_B", "y", L, 0.05),
              gp(1, "gradp_C", "y", L, 0.05),     gp(2, "gradp_exact", "y", L, 0.02),
              gp(2, "gradp_B", "y", L, 0.02),     gp(2, "gradp_C", "y", L, 0.02)};
    case 9:
      return {gp(1, "gradp_exact", "y", Q, 0.05), gp(1, "gradp_B", "y", Q, 0.05),
              gp(1, "gradp_C", "y", Q, 0.05),     gp(2, "gradp_exact", "x", Q, 0.05),
              gp(2, "gradp_B", "x", Q, 0.05),     gp(2, "gradp_C", "x", Q, 0.05)};
    case 10:
      return {gp(1, "divu_exact", "0", L, 0.05), gp(1, "divu_full", "0", L, 0.05),
              gp(1, "divu_full", "0", L, 0.02), gp(1, "divu_B", "0", L, 0.05),
              gp(1, "divu_B", "0", L, 0.02)};
    case 11:
      return {gp(1, "divu_exact", "0", Q, 0.05), gp(1, "divu_full", "0", Q, 0.05),
              gp(1, "divu_B", "0", Q, 0.05)};
    default:
      throw std::runtime_error("no figure " + std::to_string(n) + " (3, 6, 7, 8, 9, 10, 11)");
  }
}

// The curves sharing a kernel, field set and abscissae are computed together, point by point.
struct FigGroup {
  FigCurve proto;                 // kernel, h, b, fields, extent
  std::vector<std::string> need;  // "quantity:component" keys, sorted, unique
  std::vector<double> abs_y;
  std::vector<std::map<std::string, Res>> values;  // per point
};
std::string group_key(const FigCurve& c) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s|%.17g|%.17g|%s|%.17g|%d", c.kernel.c_str(), c.h,
                c.kernel == "gaussian" ? c.b : 0.0, field_name(c.fields), figure_extent(c),
                figure_points(c));
  return buf;
}
std::string value_key(const FigCurve& c) { return c.quantity + ":" + c.component; }

bool needs(const FigGroup& g, const std::string& key) {
  return std::binary_search(g.need.begin(), g.need.end(), key);
}
bool needs_prefix(const FigGroup& g, const std::string& prefix) {
  for (const auto& k : g.need)
    if (k.rfind(prefix, 0) == 0) return true;
  return false;
}

// Every value a group asks for at depth d (x0 = 0), each its own integral (SPEC.md).
std::map<std::string, Res> figure_point(const FigGroup& g, const Kernel& K, const R& d,
                                        const GammaDepthTable* table) {
  std::map<std::string, Res> out;
  const FType f = g.proto.fields;
  const R x0 = 0, y0 = -d;
  const bool with_gamma =
      needs(g, "Gamma:0") || needs_prefix(g, "gradp_S") || needs_prefix(g, "gradp_C");
  const Res gam = with_gamma ? gamma_at(K, d) : Res{};
  if (needs(g, "Gamma:0")) out["Gamma:0"] = gam;
  if (needs(g, "gradGamma:y")) out["gradGamma:y"] = grad_gamma_at(K, d, 1);
  if (needs_prefix(g, "gradp_C") && table == nullptr)
    throw std::runtime_error("figure_point: C needs the Gamma table");
  PointIntegrals I(
      K, f, x0, d, gam, [table](const R& D) { return (*table)(D); }, table ? table->bound : R(0));
  R px, py;
  field_grad_p(f, x0, y0, px, py);
  const char* comps[2] = {"x", "y"};
  for (int c = 0; c < 2; ++c) {
    const std::string cs = comps[c];
    if (needs(g, "gradp_exact:" + cs)) out["gradp_exact:" + cs] = Res{c == 0 ? px : py, 0, 0};
    if (needs(g, "gradp_std:" + cs) || needs(g, "gradp_S:" + cs)) {
      const Res s = I.gradp_std(c);
      if (needs(g, "gradp_std:" + cs)) out["gradp_std:" + cs] = s;
      if (needs(g, "gradp_S:" + cs)) out["gradp_S:" + cs] = I.over_gamma(s);
    }
    if (needs(g, "gradp_B:" + cs)) out["gradp_B:" + cs] = I.gradp_B(c);
    if (needs(g, "gradp_C:" + cs)) out["gradp_C:" + cs] = I.gradp_C(c);
  }
  if (needs(g, "divu_exact:0")) out["divu_exact:0"] = Res{field_div_u(f, x0, y0), 0, 0};
  if (needs(g, "divu_full:0") || needs(g, "divu_B:0")) {
    const Res divB = I.divu_B();
    if (needs(g, "divu_B:0")) out["divu_B:0"] = divB;
    if (needs(g, "divu_full:0")) out["divu_full:0"] = divB + I.divu_surface();
  }
  return out;
}

std::string figure_kernel_text(const FigCurve& c) {
  char buf[160];
  const double delta = c.kernel == "gaussian" ? c.b * c.h : 2.0 * c.h;
  if (c.kernel == "gaussian")
    std::snprintf(buf, sizeof buf, "kernel=gaussian (B1) | h=%g | b=%g | delta=%.17g", c.h, c.b,
                  delta);
  else
    std::snprintf(buf, sizeof buf, "kernel=%s | h=%g | b=- | delta=%.17g (2h)", c.kernel.c_str(),
                  c.h, delta);
  return buf;
}

// Writes one figure's reference CSV from the computed groups.
void write_figure(std::FILE* out, int n, double b, const std::vector<FigCurve>& curves,
                  const std::map<std::string, FigGroup>& groups,
                  const std::map<std::string, GammaDepthTable>& tables, const std::string& command,
                  double seconds, int threads) {
  // Precision: each value's error estimate relative to its curve's scale (the largest |value| of
  // the curve; for a curve that is identically zero, the panel's largest |value|).
  std::map<int, R> panel_scale;
  std::vector<R> scale(curves.size());
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const FigGroup& g = groups.at(group_key(curves[k]));
    R s = 0;
    for (const auto& v : g.values) s = std::max(s, R(abs(v.at(value_key(curves[k])).val)));
    scale[k] = s;
    panel_scale[curves[k].panel] = std::max(panel_scale[curves[k].panel], s);
  }
  R worst_abs = 0, worst_rel = 0;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const R sc = scale[k] > R("1e-20") * panel_scale[curves[k].panel]
                     ? scale[k]
                     : panel_scale[curves[k].panel];
    for (const auto& v : groups.at(group_key(curves[k])).values) {
      const R e = v.at(value_key(curves[k])).err;
      worst_abs = std::max(worst_abs, e);
      worst_rel = std::max(worst_rel, R(e / sc));
    }
  }
  std::string cheb;
  for (const auto& [key, t] : tables) {
    bool used = false;
    for (const auto& c : curves) used = used || (c.quantity == "gradp_C" && group_key(c) == key);
    if (!used) continue;
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "; Gamma(x*) for C [%s]: Chebyshev series in t = sqrt(delta - D), %d terms, "
                  "|c_%d| + |c_%d| = %s, "
                  "max |table - direct strip integral| at %d check depths %s, bound used %s (x 4 "
                  "L1 in the C error)",
                  key.substr(0, key.find('|', key.find('|') + 1)).c_str(), int(t.c.size()),
                  int(t.c.size()) - 2, int(t.c.size()) - 1,
                  fmt(abs(t.c[t.c.size() - 2]) + abs(t.c.back()), "%.1Qe").c_str(), t.checks,
                  fmt(t.check_diff, "%.1Qe").c_str(), fmt(t.bound, "%.1Qe").c_str());
    cheb += buf;
  }
  std::fprintf(out,
               "# what: independent high-precision reference for fsq's Fig. %d curves: Colagrossi, "
               "Antuono & Le Touze, Phys. Rev. E 79, 056701 (2009), flat-surface panels\n",
               n);
  std::fprintf(
      out,
      "# geometry: flat free surface y = 0, fluid y <= 0, points x = (0, -|y|), |y| = extent * i / "
      "%d "
      "(i = 0..%d, in double, as fsq computes them; the grid holds the depths where a curve is not "
      "smooth: d = delta%s), b = %g\n",
      figure_points(curves.front()) - 1, figure_points(curves.front()) - 1,
      n == 3 ? " = 2h for Wendland C2 and the cubic spline, 3h for the Gaussian, and d = h (the "
               "cubic spline's q = 1)"
             : ", the last point",
      b);
  std::fprintf(
      out,
      "# how: tools/reference (no lib/ code): Cartesian strips, nested Boost tanh_sinh in "
      "boost::multiprecision::float128, tolerances outer %s inner %s; every quantity its own "
      "integral "
      "(S = std / Gamma(x), full div = B + surface); analytic curves from the fields' hand-written "
      "derivatives; run time %.0f s on %d threads (values do not depend on the thread count)\n",
      fmt(g_tol.outer, "%.0Qe").c_str(), fmt(g_tol.inner, "%.0Qe").c_str(), seconds, threads);
  std::fprintf(out, "# command: %s\n", command.c_str());
  std::fprintf(out,
               "# precision: largest error estimate %s absolute, %s relative to its curve's scale "
               "(the curve's "
               "largest |value|; for an identically zero curve the panel's)%s\n",
               fmt(worst_abs, "%.1Qe").c_str(), fmt(worst_rel, "%.1Qe").c_str(), cheb.c_str());
  std::fprintf(
      out,
      "# layout: one '# curve k' line per curve, then rows curve,abs_y,value,error (all curves)\n");
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const FigCurve& c = curves[k];
    std::fprintf(out,
                 "# curve %zu: panel %d | quantity=%s | component=%s | field=%s | %s | abs_y in "
                 "[0, %.17g] | points=%d\n",
                 k, c.panel, c.quantity.c_str(), c.component.c_str(), figure_field_text(c).c_str(),
                 figure_kernel_text(c).c_str(), figure_extent(c), figure_points(c));
  }
  std::fprintf(out, "curve,abs_y,value,error\n");
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const FigGroup& g = groups.at(group_key(curves[k]));
    for (std::size_t i = 0; i < g.abs_y.size(); ++i) {
      const Res& r = g.values[i].at(value_key(curves[k]));
      std::fprintf(out, "%zu,%.17g,%s,%s\n", k, g.abs_y[i], csv_value(r.val).c_str(),
                   csv_error(r.err).c_str());
    }
  }
  std::fflush(out);
}

// The Gamma(x*) tables, one per Gaussian kernel with a C curve (keyed by its group).
std::map<std::string, GammaDepthTable> gamma_tables(const std::map<std::string, FigGroup>& groups,
                                                    int threads, double t0) {
  std::map<std::string, GammaDepthTable> tables;
  for (const auto& [key, g] : groups) {
    if (!needs_prefix(g, "gradp_C")) continue;
    std::fprintf(stderr, "[figures] Gamma(x*) table for %s\n", key.c_str());
    tables.emplace(key, GammaDepthTable(figure_kernel(g.proto), threads));
    const GammaDepthTable& t = tables.at(key);
    std::fprintf(stderr,
                 "[figures]   |c_k| at k = 20, 40, 60, 80, %d: %s %s %s %s %s; check %s, bound %s "
                 "(%.1f s)\n",
                 int(t.c.size()) - 1, fmt(abs(t.c[20]), "%.1Qe").c_str(),
                 fmt(abs(t.c[40]), "%.1Qe").c_str(), fmt(abs(t.c[60]), "%.1Qe").c_str(),
                 fmt(abs(t.c[80]), "%.1Qe").c_str(), fmt(abs(t.c.back()), "%.1Qe").c_str(),
                 fmt(t.check_diff, "%.1Qe").c_str(), fmt(t.bound, "%.1Qe").c_str(), now_s() - t0);
  }
  return tables;
}

// Every group's values at every point: tasks (group, point), the costliest groups first.
void compute_figure_groups(std::map<std::string, FigGroup>& groups,
                           const std::map<std::string, GammaDepthTable>& tables, int threads,
                           double t0) {
  struct Task {
    FigGroup* g;
    const GammaDepthTable* table;
    int i;
  };
  std::vector<Task> tasks;
  std::vector<FigGroup*> order;
  for (auto& [key, g] : groups) order.push_back(&g);
  std::stable_sort(order.begin(), order.end(), [](const FigGroup* a, const FigGroup* b) {
    return a->need.size() > b->need.size();
  });
  for (FigGroup* g : order) {
    const auto it = tables.find(group_key(g->proto));
    for (int i = 0; i < int(g->abs_y.size()); ++i)
      tasks.push_back({g, it == tables.end() ? nullptr : &it->second, i});
  }
  std::fprintf(stderr, "[figures] %zu groups, %zu points (%d threads)\n", groups.size(),
               tasks.size(), threads);
  std::vector<Kernel> kernels;
  for (FigGroup* g : order) kernels.push_back(figure_kernel(g->proto));
  long done = 0;
  std::mutex mu;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int t = 0; t < int(tasks.size()); ++t) {
    const Task& task = tasks[t];
    const std::size_t gi =
        std::size_t(std::find(order.begin(), order.end(), task.g) - order.begin());
    const R d = R(task.g->abs_y[task.i]);
    task.g->values[task.i] = figure_point(*task.g, kernels[gi], d, task.table);
    std::lock_guard<std::mutex> lock(mu);
    if (++done % 50 == 0 || done == long(tasks.size()))
      std::fprintf(stderr, "[figures]   %ld / %zu points (%.0f s)\n", done, tasks.size(),
                   now_s() - t0);
  }
}

// Writes each figure's CSV, to stdout (--figure N) or to out_dir (--figures DIR).
int write_figures(const std::vector<int>& numbers, const std::string& out_dir, double b,
                  const std::map<int, std::vector<FigCurve>>& curves,
                  const std::map<std::string, FigGroup>& groups,
                  const std::map<std::string, GammaDepthTable>& tables, double seconds,
                  int threads) {
  for (int n : numbers) {
    char name[64];
    std::snprintf(name, sizeof name, "fig%02d_reference.csv", n);
    std::string command = "build/release/tools/reference/fsq_flat_reference";
    if (out_dir.empty()) {
      command.append(" --figure ")
          .append(std::to_string(n))
          .append(g_extra_args)
          .append(" > reference_data/")
          .append(name);
      write_figure(stdout, n, b, curves.at(n), groups, tables, command, seconds, threads);
    } else {
      command.append(" --figures ").append(out_dir).append(g_extra_args);
      command.append(" (writes every figNN_reference.csv; --figure ").append(std::to_string(n));
      command.append(" > ").append(name).append(" makes this one alone, with the same values)");
      const std::string path = out_dir + "/" + name;
      std::FILE* f = std::fopen(path.c_str(), "w");
      if (!f) {
        std::fprintf(stderr, "cannot write %s\n", path.c_str());
        return 1;
      }
      write_figure(f, n, b, curves.at(n), groups, tables, command, seconds, threads);
      std::fclose(f);
      std::fprintf(stderr, "[figures] wrote %s\n", path.c_str());
    }
  }
  return 0;
}

// --figure N (to stdout) or --figures DIR (DIR/figNN_reference.csv for all).
int run_figures(const std::vector<int>& numbers, const std::string& out_dir, double b,
                int threads) {
  const double t0 = now_s();
  std::map<int, std::vector<FigCurve>> curves;
  std::map<std::string, FigGroup> groups;
  for (int n : numbers) {
    curves[n] = figure_curves(n, b);
    for (const auto& c : curves[n]) {
      FigGroup& g = groups[group_key(c)];
      g.proto = c;
      g.need.push_back(value_key(c));
    }
  }
  for (auto& [key, g] : groups) {
    std::sort(g.need.begin(), g.need.end());
    g.need.erase(std::unique(g.need.begin(), g.need.end()), g.need.end());
    const double extent = figure_extent(g.proto);
    const int np = figure_points(g.proto);
    for (int i = 0; i < np; ++i) g.abs_y.push_back(extent * double(i) / double(np - 1));
    g.values.resize(g.abs_y.size());
  }
  const auto tables = gamma_tables(groups, threads, t0);
  compute_figure_groups(groups, tables, threads, t0);
  const double seconds = now_s() - t0;
  const int rc = write_figures(numbers, out_dir, b, curves, groups, tables, seconds, threads);
  if (rc != 0) return rc;
  std::fprintf(stderr, "[figures] done in %.1f s\n", seconds);
  return 0;
}

// ------------------------------------------------------------------------------------------
// Self-checks
// ------------------------------------------------------------------------------------------
int selfcheck(int threads) {
  (void)threads;
  Quads& q = quads();
  auto pr = [](const char* what, const R& v, const R& e) {
    std::printf("%-58s %s  (err est %s)\n", what, fmt(v, "%.25Qe").c_str(),
                fmt(e, "%.1Qe").c_str());
  };
  // kernel normalisation over the full disc
  for (const auto& cfg : all_configs()) {
    const Kernel& K = cfg.K;
    auto w = [&](const R& xi, const R& eta, const R& s) { return K.W(xi * xi + eta * eta, s); };
    const Res r =
        integrate_region(K, 2 * K.delta, w, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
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
  const Kernel K = Kernel::gaussian(1, 3);
  auto w = [&](const R& xi, const R& eta, const R& s) { return K.W(xi * xi + eta * eta, s); };
  auto gx = [&](const R& xi, const R& eta, const R& s) {
    return -K.G(xi * xi + eta * eta, s) * xi;
  };
  auto gy = [&](const R& xi, const R& eta, const R& s) {
    return -K.G(xi * xi + eta * eta, s) * eta;
  };
  const char* ref[] = {"0.5", "0.76044779901991386", "0.92162678659835138", "0.99781479366078458"};
  const R Ds[] = {R(0), R("0.5"), R(1), R(2)};
  for (int i = 0; i < 4; ++i) {
    const Res r = integrate_region(K, Ds[i], w, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
    char buf[128];
    std::snprintf(buf, sizeof buf, "gaussian h1 b3 Gamma(d=%s) - %s", fmt(Ds[i], "%.2Qg").c_str(),
                  ref[i]);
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
    pr("gaussian d=1: -gradGamma_y - 0.20757455336962107", -vy.val - R("0.20757455336962107"),
       vy.err);
    // central difference of Gamma(d) as an independent check of the sign / value of dGamma/dd
    const R hh = R("1e-6");
    const Res gp = integrate_region(K, d + hh, w, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
    const Res gm = integrate_region(K, d - hh, w, {}, q.outer, q.inner, g_tol.outer, g_tol.inner);
    pr("gaussian d=1: (Gamma(d+1e-6)-Gamma(d-1e-6))/2e-6 (O(1e-12))", (gp.val - gm.val) / (2 * hh),
       R(0));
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
    auto w = [&](const R& xi, const R& eta, const R& s) {
      ++n;
      return K.W(xi * xi + eta * eta, s);
    };
    auto gy = [&](const R& xi, const R& eta, const R& s) {
      ++n;
      return -K.G(xi * xi + eta * eta, s) * eta;
    };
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
      std::fprintf(stderr, "%s gradGamma_y(d=%s h): %s err %s  n=%ld  %.3f s\n", cfg.name.c_str(),
                   ds, fmt(r.val, "%.30Qe").c_str(), fmt(r.err, "%.2Qe").c_str(), n, now_s() - t0);
    }
  }
  return 0;
}

void usage() {
  std::fprintf(
      stderr,
      "usage: fsq_flat_reference --config NAME [--threads N] > flat_NAME.csv\n"
      "       fsq_flat_reference --cases NAME [--threads N] > flat_NAME.csv   (case lists: "
      "--list)\n"
      "       fsq_flat_reference --list\n"
      "       fsq_flat_reference --selfcheck\n"
      "       fsq_flat_reference --figure N [--threads N] > figNN_reference.csv   (N in 3 6 7 8 9 "
      "10 11)\n"
      "       fsq_flat_reference --figures DIR [--threads N]   (DIR/figNN_reference.csv for all)\n"
      "options: --tol-outer X --tol-inner X --tol-gouter X --tol-ginner X --max-levels N\n");
}

// The command line: what to run (the tolerances and development aids go straight into the
// globals they set).
struct Cli {
  std::string config, figures_dir, case_list;
  std::vector<int> figures;
  int threads = 2;
  bool list = false, check = false, probe = false;
};

// -1 when the command line is complete, else the exit code (0 after --help, 2 on an error).
int parse_cli(int argc, char** argv, Cli& cli) {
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
    if (a == "--config")
      cli.config = next();
    else if (a == "--cases")
      cli.case_list = next();
    else if (a == "--threads")
      cli.threads = std::atoi(next().c_str());
    else if (a == "--figure")
      cli.figures.push_back(std::atoi(next().c_str()));
    else if (a == "--figures")
      cli.figures_dir = next();
    else if (a == "--figure-points") {
      g_figure_points = std::max(2, std::atoi(next().c_str()));
      g_extra_args += " --figure-points " + std::to_string(g_figure_points);
    } else if (a == "--list")
      cli.list = true;
    else if (a == "--selfcheck")
      cli.check = true;
    else if (a == "--probe")
      cli.probe = true;
    else if (a == "--tol-outer")
      g_tol.outer = R(next());
    else if (a == "--tol-inner")
      g_tol.inner = R(next());
    else if (a == "--tol-gouter")
      g_tol.g_outer = R(next());
    else if (a == "--tol-ginner")
      g_tol.g_inner = R(next());
    else if (a == "--max-levels")
      g_tol.max_levels = std::strtoul(next().c_str(), nullptr, 10);
    else if (a == "--only-depth")
      g_only_depth = next();
    else if (a == "--skip-cd")
      g_skip_cd = true;
    else if (a == "--tol-cd-outer")
      g_tol_cd_outer = R(next());
    else if (a == "--min-complement")
      g_tol.min_complement = R(next());
    else if (a == "-h" || a == "--help") {
      usage();
      return 0;
    } else {
      usage();
      return 2;
    }
  }
  return -1;
}

int run_figure_mode(Cli cli) {
  if (!cli.figures_dir.empty() && cli.figures.empty()) cli.figures = kFigureNumbers;
  if (cli.figures_dir.empty() && cli.figures.size() != 1) {
    std::fprintf(stderr, "--figure N writes one figure to stdout; use --figures DIR for several\n");
    return 2;
  }
  try {
    return run_figures(cli.figures, cli.figures_dir, 3.0, cli.threads);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsq_flat_reference: %s\n", e.what());
    return 2;
  }
}

int run(Cli cli) {
  if (cli.threads < 1) cli.threads = 1;
  const auto cfgs = all_configs();
  if (cli.list) {
    for (const auto& c : cfgs) std::printf("%s\n", c.name.c_str());
    for (const auto& c : all_case_lists()) std::printf("--cases %s\n", c.name.c_str());
    return 0;
  }
  for (const auto& c : all_case_lists())
    if (!cli.case_list.empty() && c.name == cli.case_list) return run_case_list(c, cli.threads);
  if (!cli.case_list.empty()) {
    std::fprintf(stderr, "unknown case list '%s' (use --list)\n", cli.case_list.c_str());
    return 2;
  }
  if (cli.check) return selfcheck(cli.threads);
  if (cli.probe) return probe_main();
  if (!cli.figures_dir.empty() || !cli.figures.empty()) return run_figure_mode(cli);
  for (const auto& c : cfgs)
    if (c.name == cli.config) return run_config(c, cli.threads);
  std::fprintf(stderr, "unknown config '%s' (use --list)\n", cli.config.c_str());
  usage();
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Cli cli;
  const int rc = parse_cli(argc, argv, cli);
  return rc >= 0 ? rc : run(cli);
}
