// Free-slip walls by mirror (ghost) particles across straight, axis-aligned walls of a tank
// (Colagrossi & Landrini 2003, the paper's ref. [5]).
//
// Every fluid particle closer than the kernel support to a wall gets a mirror image across it
// (and across both walls near a corner). The image carries the parent's mass, tangential
// velocity and Gamma, the opposite normal velocity, and the pressure extrapolated along the body
// force f = g - a_tank, p_g = p_i + rho_i f.(x_g - x_i), so that a hydrostatic field is continued
// linearly through the wall instead of being mirrored (which would leave a pressure-gradient
// defect in the first layer). rho_g follows from the equation of state, V_g = m / rho_g.
#pragma once

#include <optional>

#include "fsq/sph/eos.hpp"
#include "fsq/sph/particles.hpp"

namespace fsq::sph {

struct Walls {
  std::optional<double> left, right, bottom, top;  ///< x = left, x = right, y = bottom, y = top
  bool any() const { return left || right || bottom || top; }
};

/// Appends the ghosts of the cloud's fluid particles to it (cloud.n_fluid stays). Needs x, y, u,
/// v, rho, p, m of the fluid; fills those and V of the ghosts.
void add_ghosts(const Walls& walls, double support, double fx, double fy,
                const EquationOfState& eos, Cloud& cloud);

}  // namespace fsq::sph
