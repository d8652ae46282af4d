// Scene files for fsq-sph (JSON, the same style as the rest of fsq). Every field, its default
// and its meaning are listed in docs/solver.md; an example:
//   {"kernel": {"type": "gaussian", "h_over_dx": 1.33, "b": 3},
//    "formulation": "B,C", "dx": 0.05,
//    "fluid": {"rho0": 1000, "eos": {"type": "tait", "gamma": 7},
//              "blocks": [{"shape": "rectangle", "min": [0, 0], "max": [1, 2]}],
//              "initial": {"type": "hydrostatic"}},
//    "walls": {"left": 0, "right": 4, "bottom": 0}, "gravity": [0, -9.81],
//    "viscosity": {"alpha": 0.02}, "density_diffusion": {"delta": 0.1},
//    "time": {"end": 1.0, "integrator": "rk4", "cfl": 0.5},
//    "output": {"dir": "out", "series_every": 0.01, "snapshot_every": 0.1,
//               "formats": ["csv", "vtp"], "probes": [[4, 0.1]]}}
#pragma once

#include <array>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "fsq/kernels/kernel.hpp"
#include "fsq/sph/eos.hpp"
#include "fsq/sph/formulation.hpp"
#include "fsq/sph/walls.hpp"

namespace fsq::sph {

/// A bad scene: the message names the field ("scene field 'fluid.rho0': ...").
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Block {
  enum class Shape { rectangle, disc } shape = Shape::rectangle;
  std::array<double, 2> min{}, max{};  ///< rectangle
  std::array<double, 2> center{};      ///< disc
  double radius = 0;
};

struct Initial {
  enum class Type {
    rest,
    hydrostatic,
    elliptical_drop,
    standing_wave,
    forced_sway
  } type = Type::rest;
  double A = 0;  ///< elliptical drop: u = (-A x, A y) about the disc centre
  /// standing wave in one rectangular block [x0, x0 + L] x [y0, y0 + H], hydrostatic pressure
  /// plus the linear mode n at its zero crossing (flat surface, peak velocity):
  ///   phi = (a omega / k) cos(k (x - x0)) cosh(k (y - y0)) / sinh(k H),  k = n pi / L,
  ///   omega^2 = g k tanh(k H),  eta(x0, t) = a sin(omega t).
  double amplitude = 0;
  int mode = 1;
  // forced_sway: one rectangular block (the tank, walls at its sides) under the scene's
  // continuous tank_motion, started on the linear steady state of linear_sloshing.hpp at t = 0
  // (flat surface, hydrostatic pressure, the forced-response velocity), so that linear theory
  // excites no free sloshing; the fluid then stays on the forced response if the solver does.
};

/// Tank sway x_T(t) = amplitude sin(omega t): the solver runs in the tank frame with the body
/// force g - a_T(t), a_T = -amplitude omega^2 sin(omega t). With a finite duration the sway
/// acceleration stops at t = duration (the tank then drifts at constant velocity, which the tank
/// frame does not see): a burst that excites free sloshing.
struct TankMotion {
  double amplitude = 0, omega = 0;
  double duration = std::numeric_limits<double>::infinity();
  double acceleration(double t) const;
};

enum class Integrator { rk4, symplectic };

struct OutputSettings {
  std::string dir = "sph_out";
  double series_every = 0;    ///< 0: every step
  double snapshot_every = 0;  ///< 0: first and last only
  bool csv = true, vtp = true;
  std::vector<std::array<double, 2>> probes;
};

struct Scene {
  std::string name = "scene";
  std::string kernel_type = "gaussian";
  double h_over_dx = 1.33, b = 3;
  Formulation formulation = parse_formulation("B,C");
  double dx = 0;
  EquationOfState eos;
  std::vector<Block> blocks;
  Initial initial;
  Walls walls;
  std::array<double, 2> gravity{0, -9.81};
  TankMotion tank;
  double alpha = 0.02;  ///< Monaghan artificial viscosity
  double delta = 0;     ///< delta-SPH density diffusion (0: off)
  double t_end = 1;
  Integrator integrator = Integrator::rk4;
  double cfl = 0.5;
  OutputSettings output;

  double h() const { return h_over_dx * dx; }
  AnyKernel kernel() const { return make_kernel(kernel_type, h(), b); }
};

/// Throws SceneError naming the first bad or missing field.
Scene parse_scene(const nlohmann::json& j);
Scene load_scene(const std::string& path);

}  // namespace fsq::sph
