#include "fsq/moments/disc_inverse_gamma_moments.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <span>
#include <utility>
#include <vector>

#include "fsq/numerics/gauss_kronrod.hpp"

namespace fsq {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = std::numbers::pi;

// The moments J_ij in the global frame from the local frame's J'_ab (b even; the odd ones vanish):
// xi = c xi' - s eta', eta = s xi' + c eta' (c, s = cos, sin of the direction of x - c), so
// xi^i eta^j = sum_ab P_ab xi'^a eta'^b and J_ij = sum_ab P_ab J'_ab. The error: sum |P_ab| times
// the local errors, plus the sum's rounding, 2 (i + j + 2) eps sum |P_ab J'_ab|.
std::pair<std::vector<double>, std::vector<double>> rotate_moments(
    double c, double s, int order, std::span<const MomentIndex> local,
    std::span<const double> value, std::span<const double> error,
    std::span<const MomentIndex> global) {
  const int m = order + 1;
  std::vector<double> local_value(m * m, 0.0), local_error(m * m, 0.0);
  for (std::size_t q = 0; q < local.size(); ++q) {
    local_value[local[q].i * m + local[q].j] = value[q];
    local_error[local[q].i * m + local[q].j] = error[q];
  }
  std::vector<double> J(global.size()), J_error(global.size());
  std::vector<double> P(m * m), next(m * m);
  for (std::size_t q = 0; q < global.size(); ++q) {
    std::fill(P.begin(), P.end(), 0.0);
    P[0] = 1.0;
    // multiply by (c xi' - s eta') i times, then by (s xi' + c eta') j times
    auto times = [&](double along, double across) {
      std::fill(next.begin(), next.end(), 0.0);
      for (int a = 0; a < m; ++a)
        for (int b = 0; a + b < m; ++b) {
          if (P[a * m + b] == 0.0) continue;
          if (a + 1 < m) next[(a + 1) * m + b] += along * P[a * m + b];
          if (b + 1 < m) next[a * m + b + 1] += across * P[a * m + b];
        }
      std::swap(P, next);
    };
    for (int k = 0; k < global[q].i; ++k) times(c, -s);
    for (int k = 0; k < global[q].j; ++k) times(s, c);
    double v = 0.0, e = 0.0, magnitude = 0.0;
    for (int a = 0; a < m; ++a)
      for (int b = 0; a + b < m; b += 2) {
        v += P[a * m + b] * local_value[a * m + b];
        e += std::abs(P[a * m + b]) * local_error[a * m + b];
        magnitude += std::abs(P[a * m + b] * local_value[a * m + b]);
      }
    J[q] = v;
    J_error[q] = e + 2 * (global[q].i + global[q].j + 2) * kEps * magnitude;
  }
  return {J, J_error};
}

/// x seen from the disc: its distance D from the centre c, the direction (cb, sb) of x - c, its
/// depth g (>= 0 in the fluid), and the reach of x* - x in the band.
struct DiscView {
  double D, cb, sb, g, reach;
  bool fluid_inside;
  double depth_of(double sigma) const { return fluid_inside ? g - sigma : g + sigma; }
};

template <RadialKernel K>
DiscView disc_view(const K& k, const DiscSurface& disc, Vec2 x) {
  const double delta = k.support(), R = disc.radius;
  const double ax = x[0] - disc.centre[0], ay = x[1] - disc.centre[1];
  const double D = std::hypot(ax, ay);
  const double cb = D > 0 ? ax / D : 1.0, sb = D > 0 ? ay / D : 0.0;
  // Everything in the offset sigma = s - D from x's own radius: near a large disc (h << R)
  // s - D and the depth R - s would lose all but |s - D| / R of their digits. g, x's depth, from
  // R^2 - D^2 in 113-bit arithmetic (as locate() does).
  const __float128 qx = __float128(x[0]) - disc.centre[0], qy = __float128(x[1]) - disc.centre[1],
                   qR = R;
  const double g_drop = double((qR * qR - (qx * qx + qy * qy)) / (qR + __float128(D)));
  const double g = disc.fluid_inside ? g_drop : -g_drop;  // >= 0 in the fluid
  // |x* - x| <= reach in the band: in a drop x* lies within R of the centre, x within D of it.
  // The moments' error scales are reach^{i+j} |M_00|, sharper than delta^{i+j} for a small drop.
  const double reach = disc.fluid_inside ? std::min(delta, R + D) : delta;
  return {D, cb, sb, g, reach, disc.fluid_inside};
}

/// The outer integral's pieces in sigma over [lo, hi]: where M_ij(s) or phi is not smooth.
template <RadialKernel K>
std::vector<double> sigma_cuts(const K& k, const GammaTable& table, const DiscView& v, double lo,
                               double hi) {
  const double delta = k.support(), D = v.D;
  std::vector<double> cuts{lo, hi};
  auto add = [&](double sigma) {
    if (sigma > lo && sigma < hi) cuts.push_back(sigma);
  };
  add(0.0);            // s = D: x* = x on the circle
  add(delta - 2 * D);  // s = delta - D: the circle inside the support
  for (double r : k.breakpoints()) {
    add(r);                        // s = D + r
    add(D >= r ? -r : r - 2 * D);  // s = |D - r|
  }
  for (double b : table.breakpoints()) add(v.fluid_inside ? v.g - b : b - v.g);
  std::sort(cuts.begin(), cuts.end());
  return cuts;
}

/// M'_ij(sigma) (local frame): the integral of xi'^i eta'^j W'/r over the arc of the circle of
/// radius s = D + sigma about the centre inside the support, theta and -theta together. Keeps
/// the inner rules' largest error relative to reach^{i+j} |M_00|.
template <RadialKernel K>
struct ArcMoments {
  const K& k;
  double D, reach, rel_tol;
  std::span<const MomentIndex> local;
  InverseGammaMoments& out;
  double inner_ratio = 0.0;

  void operator()(double sigma, double* m) {
    const std::size_t nl = local.size();
    const double delta = k.support();
    std::fill(m, m + nl, 0.0);
    const double s = D + sigma;
    // 1 - cos theta_m = (delta^2 - sigma^2) / (2 s D), accurate near theta_m = 0
    double theta_m = kPi;
    if (s * D > 0) {
      const double one_minus_c = (delta - sigma) * (delta + sigma) / (2 * s * D);
      if (one_minus_c <= 0) return;
      if (one_minus_c < 2) theta_m = 2 * std::asin(std::sqrt(0.5 * one_minus_c));
    }
    // 0, theta_m and the breakpoints' angles (a kernel has at most kMaxPieces - 1 breakpoints):
    // on the stack, as this runs at every outer node
    std::array<double, PiecewisePolynomialKernel::kMaxPieces + 1> breaks{0.0, theta_m};
    std::size_t n_breaks = 2;
    for (double r : k.breakpoints()) {
      if (s * D <= 0) break;
      const double omc = (r - sigma) * (r + sigma) / (2 * s * D);
      if (omc > 0 && omc < 2) {
        const double t = 2 * std::asin(std::sqrt(0.5 * omc));
        if (t > 0 && t < theta_m) breaks[n_breaks++] = t;
      }
    }
    // at most kMaxPieces + 1 angles, said to GCC: its -Warray-bounds sees std::sort's branch for
    // long ranges
    if (n_breaks > breaks.size()) __builtin_unreachable();
    std::sort(breaks.begin(), breaks.begin() + std::ptrdiff_t(n_breaks));
    auto arc = [&](double theta, double* f) {
      // sin theta = 2 sin(theta/2) cos(theta/2): one sincos a node
      const double half = std::sin(0.5 * theta), half_cos = std::cos(0.5 * theta);
      const double st = 2 * half * half_cos;
      const double r = std::sqrt(sigma * sigma + 4 * s * D * half * half);
      const double w = k.dW_over_r(r);
      // x* - x in the local frame: xi' = s cos theta - D without cancellation, eta' = s sin theta;
      // the arc's halves +-theta give 2 xi'^i eta'^j (j even)
      const double xr = sigma - 2 * s * half * half, yr = s * st;
      for (std::size_t q = 0; q < nl; ++q)
        f[q] = 2 * w * ipow(xr, local[q].i) * ipow(yr, local[q].j);
    };
    // G20-K41: one panel resolves the arc (the Gaussian in theta spans at most b widths)
    const VectorIntegral r = integrate_gauss_kronrod<41>(
        arc, std::span<const double>(breaks.data(), n_breaks), nl, rel_tol);
    out.evaluations += r.evaluations;
    out.converged = out.converged && r.converged;
    // W'/r <= 0 for every fsq kernel: |xi^i eta^j W'/r| <= reach^{i+j} |W'/r|, so each
    // component's error is a multiple of reach^{i+j} |M_00|, the largest kept for J_00
    const double scale = std::abs(r.value[0]);
    for (std::size_t q = 0; q < nl; ++q) {
      m[q] = r.value[q];
      if (scale > 0)
        inner_ratio =
            std::max(inner_ratio, r.error[q] / (std::pow(reach, local[q].i + local[q].j) * scale));
    }
  }
};

/// J'_ab in the local frame with its error, and the table error's two weights:
/// int_band |W'/r| / Gamma*^2 and int_band |W'/r| phi (1 + phi) (the table error e + rho (1 -
/// Gamma) moves phi by (e + rho (1 - Gamma)) / Gamma^2 <= e (1 + phi)^2 + rho phi (1 + phi)).
struct LocalBand {
  std::vector<double> value, error;
  double table_weight = 0.0, table_relative_weight = 0.0;
  explicit LocalBand(std::size_t nl) : value(nl, 0.0), error(nl, 0.0) {}
};

/// The outer integral over the band [lo, hi] in sigma, piece by piece.
template <RadialKernel K>
LocalBand band_integral(const K& k, const GammaTable& table, const DiscView& v,
                        std::span<const MomentIndex> local, double lo, double hi,
                        const MomentTable& mu_dW, int order, double rel_tol,
                        InverseGammaMoments& out) {
  const std::size_t nl = local.size();
  LocalBand band(nl);
  const std::vector<double> cuts = sigma_cuts(k, table, v, lo, hi);
  ArcMoments<K> inner{k, v.D, v.reach, rel_tol, local, out};
  std::vector<double> m(nl);
  // J to the accuracy nu needs, shared by the pieces and by the rotation's coefficients (|P_ab|
  // sum to at most 2^order); the two table weights are not chased
  const std::vector<double> abs_tol =
      band_tolerances(local, rel_tol, v.reach, std::abs(mu_dW.value(0, 0)),
                      double(cuts.size()) * std::ldexp(1.0, order), 2);
  for (std::size_t p = 0; p + 1 < cuts.size(); ++p) {
    const double alpha = cuts[p], beta = cuts[p + 1];
    if (!(beta > alpha)) continue;
    auto integrand = [&](double u, double* f) {
      const double sigma = alpha + (beta - alpha) * 0.5 * (1 - std::cos(u));
      const double s = v.D + sigma;
      const double jac = 0.5 * (beta - alpha) * std::sin(u);
      const double phi = table.phi(std::max(v.depth_of(sigma), 0.0));
      if (phi == 0.0 || jac == 0.0) {
        std::fill(f, f + nl + 2, 0.0);
        return;
      }
      inner(sigma, m.data());
      for (std::size_t c = 0; c < nl; ++c) f[c] = jac * phi * s * m[c];
      // the table error's weights: |M_00| = int |W'/r| (W'/r <= 0), 1/Gamma^2 = (1 + phi)^2
      f[nl] = jac * s * std::abs(m[0]) * (1 + phi) * (1 + phi);
      f[nl + 1] = jac * s * std::abs(m[0]) * phi * (1 + phi);
    };
    const double range[] = {0.0, kPi};
    const auto r =
        integrate_gauss_kronrod<21>(integrand, range, nl + 2, rel_tol, kBandMaxPanels, abs_tol);
    out.converged = out.converged && r.converged;
    for (std::size_t q = 0; q < nl; ++q) {
      band.value[q] += r.value[q];
      band.error[q] += r.error[q];
    }
    band.table_weight += r.value[nl] + r.error[nl];
    band.table_relative_weight += r.value[nl + 1] + r.error[nl + 1];
  }
  for (std::size_t q = 0; q < nl; ++q)
    band.error[q] +=
        inner.inner_ratio * std::pow(v.reach, local[q].i + local[q].j) * std::abs(band.value[0]);
  return band;
}

template <RadialKernel K>
InverseGammaMoments compute(const K& k, const GammaTable& table, const DiscSurface& disc, Vec2 x,
                            const MomentTable& mu_dW, int order, double rel_tol) {
  InverseGammaMoments out;
  out.nu = MomentTable(order);
  const double delta = k.support();
  const DiscView v = disc_view(k, disc, x);
  std::vector<MomentIndex> comps;
  for (int i = 0; i <= order; ++i)
    for (int j = 0; i + j <= order; ++j) comps.push_back({i, j});
  // The band integrals are taken in x's local frame (xi', eta') = (along x - c, across it), where
  // the disc is symmetric about eta' = 0: the moments odd in eta' vanish and the two halves of an
  // arc (theta and -theta) add without cancellation. (Summed in the global frame, xi and eta of
  // the two halves would cancel to |sigma| / delta of their size, beyond what the inner rules can
  // resolve at h = 1e-4 R.) rotate_moments() turns them into the global ones.
  std::vector<MomentIndex> local;
  for (int i = 0; i <= order; ++i)
    for (int j = 0; i + j <= order; j += 2) local.push_back({i, j});

  // the band where phi may be nonzero (depth < delta, s >= 0), within the support's annulus
  const double band_lo = disc.fluid_inside ? std::max(v.g - delta, -v.D) : -v.g;
  const double band_hi = disc.fluid_inside ? v.g : delta - v.g;
  const double lo = std::max(band_lo, -delta), hi = std::min(band_hi, delta);
  LocalBand band(local.size());
  if (hi > lo) band = band_integral(k, table, v, local, lo, hi, mu_dW, order, rel_tol, out);
  const auto [J, J_error] = rotate_moments(v.cb, v.sb, order, local, band.value, band.error, comps);
  assemble_inverse_gamma_moments(
      out.nu, mu_dW, comps, J, J_error, v.reach,
      table.error() * band.table_weight + table.relative_error() * band.table_relative_weight);
  return out;
}

/// The radial integral samples the disc's Gamma table to the round-off floor of fsq's estimates
/// (kMinTolerance), relative to itself, so that the table serves every scene tolerance; a sample
/// that reaches the panel cap keeps its estimate, which the table's error carries.
constexpr double kSampleTolerance = 1e-15;
constexpr int kSampleMaxPanels = 400;

/// The angle of the circle of radius r about x* (at depth D, s from the centre) outside the
/// fluid, and the angle inside it, 2 pi minus the other.
struct CircleAngles {
  double outside, inside;
};

/// omega = 4 asin sqrt(w/2); where w/2 nears 1 (the circle about x* nearly all outside the drop,
/// or inside the cavity) asin loses digits, and omega = 2 pi - 4 asin sqrt(1 - w/2) with 1 - w/2
/// formed from its own factors: (r_full - r)(r + D) / (4 s r) for a drop, (r + D)(r + 2 R + D) /
/// (4 s r) for a cavity, r_full - r = (r_full - b) + (b - r) at a node r of a piece ending at b.
CircleAngles circle_angles(const DiscSurface& disc, double D, double s, double r_full, double r,
                           double b, double b_minus_r) {
  const double R = disc.radius;
  const double half_w = disc.fluid_inside ? (r - D) * (r - D + 2 * R) / (4 * s * r)
                                          : (r - D) * (2 * R + D - r) / (4 * s * r);
  if (half_w <= 0.5) {
    const double omega = 4 * std::asin(std::sqrt(std::clamp(half_w, 0.0, 1.0)));
    return {omega, 2 * kPi - omega};
  }
  const double rest = disc.fluid_inside ? ((r_full - b) + b_minus_r) * (r + D) / (4 * s * r)
                                        : (r + D) * (r + 2 * R + D) / (4 * s * r);
  const double omega_in = 4 * std::asin(std::sqrt(std::clamp(rest, 0.0, 1.0)));
  return {2 * kPi - omega_in, omega_in};
}

/// The radial integral at depth D: 1 - Gamma = int r W omega dr (omega the angle of the circle of
/// radius r about x* outside the fluid), or, `inside`, Gamma of a drop itself =
/// 2 pi int_0^D r W dr + int r W (2 pi - omega) dr, each accurate relative to itself.
template <RadialKernel K>
std::pair<double, double> radial_integral(const K& k, const DiscSurface& disc, double D,
                                          bool inside) {
  const double delta = k.support(), R = disc.radius;
  if (!(D < delta)) return {inside ? 1.0 : 0.0, 0.0};
  D = std::clamp(D, 0.0, disc.fluid_inside ? R : delta);
  const double s = disc.fluid_inside ? R - D : R + D;
  // Beyond r_full the circle of radius r about x holds the whole drop (omega = 2 pi: all of it
  // outside the fluid) or passes the whole cavity (omega = 0); below it omega has a square root
  // there. Only for R < delta (r_full >= 2 R - D).
  const double r_full = disc.fluid_inside ? R + s : D + 2 * R;
  double sum = 0.0, error = 0.0, l1 = 0.0, l1_exponent = 0.0;
  // int_a^b r W omega dr with r = a + (b - a)(1 - cos u)/2 (square roots at both ends analytic),
  // split at the kernel's breakpoints; full: omega = 2 pi (a drop) or 0 (a cavity) throughout.
  // A second component weighs the integrand by the Gaussian's exponent r^2/h^2 (its rounding,
  // below).
  auto piece = [&](double a, double b, bool full) {
    if (!(b > a) || (full && !disc.fluid_inside)) return;
    std::vector<double> cuts{0.0, kPi};
    for (double r : k.breakpoints())
      if (r > a && r < b) cuts.push_back(std::acos(1 - 2 * (r - a) / (b - a)));
    std::sort(cuts.begin(), cuts.end());
    auto integrand = [&](double u, double* f) {
      const double r = a + (b - a) * 0.5 * (1 - std::cos(u));
      const double gap =
          (delta - b) + (b - a) * 0.5 * (1 + std::cos(u));  // delta - r, accurate near delta
      const double jac = 0.5 * (b - a) * std::sin(u);
      CircleAngles omega{2 * kPi, 0.0};
      if (!full) {
        const double u_minus = (b - a) * 0.5 * (1 + std::cos(u));  // b - r
        omega = circle_angles(disc, D, s, r_full, r, b, u_minus);
      }
      f[0] = jac * r * k.W_gap(r, gap) * (inside ? omega.inside : omega.outside);
      f[1] = std::abs(f[0]) * (r / k.h()) * (r / k.h());
    };
    const double not_chased[] = {0.0, std::numeric_limits<double>::infinity()};
    const VectorIntegral v = integrate_gauss_kronrod<21>(integrand, cuts, 2, kSampleTolerance,
                                                         kSampleMaxPanels, not_chased);
    sum += v.value[0];
    error += v.error[0];
    l1 += v.l1[0];
    l1_exponent += v.value[1] + v.error[1];
  };
  double inner = 0.0;
  if (inside) {
    // the circles of radius r < D lie wholly in the drop
    k.radial_moments(RadialWeight::value, 0.0, D, 0, &inner);
    inner *= 2 * kPi;
    piece(D, std::min(r_full, delta), false);
  } else if (r_full < delta) {
    piece(D, r_full, false);
    piece(r_full, delta, true);
  } else {
    piece(D, delta, false);
  }
  sum += inner;
  // Each node errs by a few eps (W, omega's asin and sqrt, the products: 12 eps) and, for the
  // Gaussian, by the rounding of its exponent z = r^2/h^2 carried into e^{-z}: 2 z eps (W_gap
  // keeps the truncated difference accurate near the edge). Weighted by the integrand, z
  // averages to about 1 where the outer nodes, z ~ b^2, carry e^{-b^2}-small weights.
  const double gaussian = std::is_same_v<K, GaussianKernel> ? 1.0 : 0.0;
  return {sum, error + 12 * kEps * l1 + 2 * kEps * gaussian * l1_exponent +
                   (k.inner_rounding() + 2 * kEps) * inner};
}

}  // namespace

std::pair<double, double> disc_gamma_complement(const AnyKernel& kernel, const DiscSurface& disc,
                                                double depth) {
  return std::visit([&](const auto& k) { return radial_integral(k, disc, depth, false); }, kernel);
}

std::vector<double> disc_gamma_breakpoints(const AnyKernel& kernel, const DiscSurface& disc) {
  const double delta = std::visit([](const auto&k) { return k.support(); }, kernel),
               R = disc.radius;
  std::vector<double> radii{delta}, out;
  std::visit(
      [&](const auto& k) {
        for (double r : k.breakpoints()) radii.push_back(r);
      },
      kernel);
  for (double rho : radii) {
    // the circle of radius rho about x* holds the whole drop (rho = s + R = 2R - D) or the whole
    // cavity (rho = s + R = 2R + D); below the surface by rho (D = rho) is the flat table's own
    const double d = disc.fluid_inside ? 2 * R - rho : rho - 2 * R;
    if (d > 0 && d < (disc.fluid_inside ? R : delta)) out.push_back(d);
  }
  return out;
}

std::pair<double, double> disc_gamma_inside(const AnyKernel& kernel, const DiscSurface& disc,
                                            double depth) {
  return std::visit([&](const auto& k) { return radial_integral(k, disc, depth, true); }, kernel);
}

GammaTable disc_gamma_table(const AnyKernel& kernel, const DiscSurface& disc) {
  const double delta = std::visit([](const auto& k) { return k.support(); }, kernel);
  auto sampler = [&kernel, disc](double depth) {
    const auto [complement, error] = disc_gamma_complement(kernel, disc, depth);
    return std::pair{1.0 - complement, error};
  };
  if (disc.radius >= delta) return GammaTable(kernel, sampler);
  const std::vector<double> breaks = disc_gamma_breakpoints(kernel, disc);
  // a drop whose Gamma stays below 1/2 (even at its centre): the table holds Gamma itself, from
  // its own radial integral, whose digits phi = 1/Gamma - 1 needs
  if (disc.fluid_inside && disc_gamma_inside(kernel, disc, disc.radius).first < 0.5) {
    auto inside = [&kernel, disc](double depth) { return disc_gamma_inside(kernel, disc, depth); };
    return GammaTable(kernel, inside, breaks, disc.radius, 48, GammaTable::Stored::gamma);
  }
  return GammaTable(kernel, sampler, breaks, disc.fluid_inside ? disc.radius : delta);
}

InverseGammaMoments disc_inverse_gamma_moments(const AnyKernel& kernel, const GammaTable& table,
                                               const DiscSurface& disc, Vec2 x,
                                               const MomentTable& mu_dW, int order,
                                               double rel_tol) {
  return std::visit(
      [&](const auto& k) { return compute(k, table, disc, x, mu_dW, order, rel_tol); }, kernel);
}

namespace {

/// A disc's band: by the radial integral about its centre, over the scene's Gamma(depth) table.
class DiscBand final : public InverseGammaBand {
 public:
  DiscBand(const AnyKernel& kernel, const DiscSurface& disc)
      : kernel_(kernel), disc_(disc), table_(disc_gamma_table(kernel, disc)) {}
  InverseGammaMoments moments(const LocalSurface& local, const MomentTable& mu_dW, int order,
                              double rel_tol) const override {
    return disc_inverse_gamma_moments(kernel_, table_, disc_, local.centre(), mu_dW, order,
                                      rel_tol);
  }
  const GammaTable* table() const override { return &table_; }

 private:
  AnyKernel kernel_;
  DiscSurface disc_;
  GammaTable table_;
};

}  // namespace

std::unique_ptr<const InverseGammaBand> inverse_gamma_band(const AnyKernel& kernel,
                                                           const DiscSurface& disc) {
  return std::make_unique<const DiscBand>(kernel, disc);
}

}  // namespace fsq
