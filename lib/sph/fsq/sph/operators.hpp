// The discrete SPH operators of Colagrossi, Antuono & Le Touze (2009), one small piece each.
//
// Notation: grad W_ij = grad_i W(x_i - x_j) = F_ij (x_i - x_j), V_j = m_j / rho_j,
// Gamma_i = sum_j W_ij V_j (eq. 10). Every pressure-gradient form is a pair coefficient c_ij,
//   G_i(p) = sum_j c_ij grad W_ij V_j,
// and every divergence form a pair weight w_ij,
//   D_i(u) = sum_j w_ij (u_j - u_i) . grad W_ij V_j.
//
// Forms that need the free-surface integral are not available in a particle code and are
// refused by parse_formulation(): grad "full" (eqs. 14-15), div "raw"/"full" (eqs. 21, 23),
// div "S" (eq. 38, which is [full]/Gamma).
#pragma once

#include <string_view>
#include <variant>

#include "fsq/sph/neighbours.hpp"

namespace fsq::sph {

/// The pair scalars a form may read.
struct PairScalars {
  double p_i, p_j, gamma_i, gamma_j;
};

// ---- pressure-gradient forms -----------------------------------------------------------------

/// [std] sum_j p_j grad W_ij V_j: eq. (17), the surface term dropped.
struct GradStd {
  static constexpr std::string_view name = "std";
  static double coefficient(const PairScalars& s) { return s.p_j; }
};
/// [B] Bonet-Lok, eq. (31): sum_j (p_j + p_i) grad W_ij V_j. Antisymmetric: conserves momenta.
struct GradB {
  static constexpr std::string_view name = "B";
  static double coefficient(const PairScalars& s) { return s.p_j + s.p_i; }
};
/// [S] Shepard, eqs. (36)-(37): (1/Gamma_i) sum_j p_j grad W_ij V_j.
struct GradS {
  static constexpr std::string_view name = "S";
  static double coefficient(const PairScalars& s) { return s.p_j / s.gamma_i; }
};
/// [C] symmetrised Shepard, eq. (39): sum_j [p_j/Gamma_i + p_i/Gamma_j] grad W_ij V_j.
struct GradC {
  static constexpr std::string_view name = "C";
  static double coefficient(const PairScalars& s) { return s.p_j / s.gamma_i + s.p_i / s.gamma_j; }
};
/// [D] eq. (44): sum_j [p_j/Gamma_j + p_i/Gamma_i] grad W_ij V_j.
struct GradD {
  static constexpr std::string_view name = "D";
  static double coefficient(const PairScalars& s) { return s.p_j / s.gamma_j + s.p_i / s.gamma_i; }
};

// ---- velocity-divergence forms ---------------------------------------------------------------

/// [B] eq. (29): sum_j (u_j - u_i) . grad W_ij V_j.
struct DivB {
  static constexpr std::string_view name = "B";
  static double weight(const PairScalars&) { return 1.0; }
};
/// [C] eq. (43): sum_j (u_j - u_i) . grad W_ij V_j / Gamma_j.
struct DivC {
  static constexpr std::string_view name = "C";
  static double weight(const PairScalars& s) { return 1.0 / s.gamma_j; }
};
/// [D] eq. (44): sum_j (u_j - u_i) . grad W_ij V_j / Gamma_i.
struct DivD {
  static constexpr std::string_view name = "D";
  static double weight(const PairScalars& s) { return 1.0 / s.gamma_i; }
};

using GradForm = std::variant<GradStd, GradB, GradS, GradC, GradD>;
using DivForm = std::variant<DivB, DivC, DivD>;

/// G_i(p) for the fluid rows of the cloud, with p = cloud.p.
template <class G>
void pressure_gradient(const G&, const PairList& pl, const Cloud& c, Array& gx, Array& gy) {
  gx.setZero(c.n_fluid);
  gy.setZero(c.n_fluid);
#pragma omp parallel for schedule(static) if (c.n_fluid > parallel_min_rows)
  for (Eigen::Index i = 0; i < c.n_fluid; ++i) {
    double sx = 0, sy = 0;
    for (std::int64_t e = pl.offset[i]; e < pl.offset[i + 1]; ++e) {
      const int j = pl.j[e];
      const double f = G::coefficient({c.p[i], c.p[j], c.gamma[i], c.gamma[j]}) * pl.F[e] * c.V[j];
      sx += f * (c.x[i] - c.x[j]);
      sy += f * (c.y[i] - c.y[j]);
    }
    gx[i] = sx;
    gy[i] = sy;
  }
}

/// D_i(u) for the fluid rows of the cloud, with u = (cloud.u, cloud.v).
template <class D>
void velocity_divergence(const D&, const PairList& pl, const Cloud& c, Array& div) {
  div.setZero(c.n_fluid);
#pragma omp parallel for schedule(static) if (c.n_fluid > parallel_min_rows)
  for (Eigen::Index i = 0; i < c.n_fluid; ++i) {
    double s = 0;
    for (std::int64_t e = pl.offset[i]; e < pl.offset[i + 1]; ++e) {
      const int j = pl.j[e];
      const double w = D::weight({c.p[i], c.p[j], c.gamma[i], c.gamma[j]}) * pl.F[e] * c.V[j];
      s += w * ((c.u[j] - c.u[i]) * (c.x[i] - c.x[j]) + (c.v[j] - c.v[i]) * (c.y[i] - c.y[j]));
    }
    div[i] = s;
  }
}

/// Run-time versions (the variant picks the form).
inline void pressure_gradient(const GradForm& g, const PairList& pl, const Cloud& c, Array& gx,
                              Array& gy) {
  std::visit([&](const auto& form) { pressure_gradient(form, pl, c, gx, gy); }, g);
}
inline void velocity_divergence(const DivForm& d, const PairList& pl, const Cloud& c, Array& div) {
  std::visit([&](const auto& form) { velocity_divergence(form, pl, c, div); }, d);
}

}  // namespace fsq::sph
