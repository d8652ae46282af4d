#include "fsq/particles/particle_sum.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "fsq/sph/neighbours.hpp"
#include "fsq/sph/operators.hpp"

namespace fsq {

struct ParticleSummation::Neighbours {
  sph::CellList cells;
};

bool is_particle_form(GradientForm f) {
  return f == GradientForm::std || f == GradientForm::B || f == GradientForm::S ||
         f == GradientForm::C || f == GradientForm::D;
}
bool is_particle_form(DivergenceForm f) {
  return f == DivergenceForm::B || f == DivergenceForm::C || f == DivergenceForm::D;
}

namespace {

sph::GradForm solver_form(GradientForm f) {
  switch (f) {
    case GradientForm::std:
      return sph::GradStd{};
    case GradientForm::B:
      return sph::GradB{};
    case GradientForm::S:
      return sph::GradS{};
    case GradientForm::C:
      return sph::GradC{};
    case GradientForm::D:
      return sph::GradD{};
    default:
      throw std::logic_error("particle_sum: not a particle gradient form");
  }
}
sph::DivForm solver_form(DivergenceForm f) {
  switch (f) {
    case DivergenceForm::B:
      return sph::DivB{};
    case DivergenceForm::C:
      return sph::DivC{};
    case DivergenceForm::D:
      return sph::DivD{};
    default:
      throw std::logic_error("particle_sum: not a particle divergence form");
  }
}

bool needs_neighbour_gamma(GradientForm f) { return f == GradientForm::C || f == GradientForm::D; }
bool needs_neighbour_gamma(DivergenceForm f) { return f == DivergenceForm::C; }

}  // namespace

ParticleSummation::ParticleSummation(ParticleField particles, const AnyKernel& kernel)
    : particles_(std::move(particles)),
      kernel_(kernel),
      gamma_(particles_.size(), std::numeric_limits<double>::quiet_NaN()) {
  const Eigen::Index n = static_cast<Eigen::Index>(particles_.size());
  const Eigen::Map<const sph::Array> x(particles_.x.data(), n), y(particles_.y.data(), n);
  const double delta = std::visit([](const auto& k) { return k.support(); }, kernel_);
  cells_ = std::make_unique<Neighbours>(Neighbours{sph::CellList(x, y, delta)});
}

ParticleSummation::~ParticleSummation() = default;

double ParticleSummation::gamma_at(std::size_t j) const {
  if (std::isnan(gamma_[j])) {
    const auto& P = particles_;
    gamma_[j] = std::visit(
        [&](const auto& k) {
          const double d2 = k.support() * k.support();
          double s = 0.0;
          cells_->cells.for_each_candidate(P.x[j], P.y[j], [&](int m) {
            const double dx = P.x[j] - P.x[m], dy = P.y[j] - P.y[m];
            const double r2 = dx * dx + dy * dy;
            if (r2 < d2) s += k.W(std::sqrt(r2)) * P.volume[m];
          });
          return s;
        },
        kernel_);
  }
  return gamma_[j];
}

ParticleValues ParticleSummation::at_particle(std::size_t i, const Request& request) const {
  const auto& P = particles_;
  return at_point({P.x[i], P.y[i]}, P.p[i], {P.u[i], P.v[i]}, request);
}

ParticleValues ParticleSummation::at_point(Vec2d x, double p_i, Vec2d u_i,
                                           const Request& request) const {
  const auto& P = particles_;
  ParticleValues out;
  bool neighbour_gamma = false;
  for (auto f : request.gradp)
    if (is_particle_form(f)) {
      out.gradp.push_back({f, {0.0, 0.0}});
      neighbour_gamma = neighbour_gamma || needs_neighbour_gamma(f);
    }
  for (auto f : request.divu)
    if (is_particle_form(f)) {
      out.divu.push_back({f, 0.0});
      neighbour_gamma = neighbour_gamma || needs_neighbour_gamma(f);
    }
  std::vector<sph::GradForm> grad_forms;
  std::vector<sph::DivForm> div_forms;
  for (const auto& g : out.gradp) grad_forms.push_back(solver_form(g.first));
  for (const auto& d : out.divu) div_forms.push_back(solver_form(d.first));
  std::visit(
      [&](const auto& k) {
        const double d2 = k.support() * k.support();
        // pass 1: Gamma_i, grad Gamma_i, <p>_i (the coefficients of S, C, D read Gamma_i)
        cells_->cells.for_each_candidate(x[0], x[1], [&](int j) {
          const double dx = x[0] - P.x[j], dy = x[1] - P.y[j];
          const double r2 = dx * dx + dy * dy;
          if (!(r2 < d2)) return;
          const double r = std::sqrt(r2), W = k.W(r) * P.volume[j],
                       F = k.dW_over_r(r) * P.volume[j];
          out.gamma += W;
          out.p_mean += P.p[j] * W;
          out.grad_gamma[0] += F * dx;
          out.grad_gamma[1] += F * dy;
        });
        if (grad_forms.empty() && div_forms.empty()) return;
        // pass 2: the forms, with the solver's pair coefficients
        cells_->cells.for_each_candidate(x[0], x[1], [&](int j) {
          const double dx = x[0] - P.x[j], dy = x[1] - P.y[j];
          const double r2 = dx * dx + dy * dy;
          if (!(r2 < d2)) return;
          const double F = k.dW_over_r(std::sqrt(r2)) * P.volume[j];
          const sph::PairScalars s{p_i, P.p[j], out.gamma,
                                   neighbour_gamma ? gamma_at(std::size_t(j)) : 1.0};
          for (std::size_t a = 0; a < grad_forms.size(); ++a) {
            const double c =
                std::visit([&](const auto& form) { return form.coefficient(s); }, grad_forms[a]);
            out.gradp[a].second[0] += c * F * dx;
            out.gradp[a].second[1] += c * F * dy;
          }
          const double du = (P.u[j] - u_i[0]) * dx + (P.v[j] - u_i[1]) * dy;
          for (std::size_t a = 0; a < div_forms.size(); ++a) {
            const double w =
                std::visit([&](const auto& form) { return form.weight(s); }, div_forms[a]);
            out.divu[a].second += w * F * du;
          }
        });
      },
      kernel_);
  return out;
}

}  // namespace fsq
