// Output of fsq-sph: a CSV time series of the integral quantities and particle snapshots as CSV
// and VTK PolyData (.vtp, ASCII, for ParaView).
#pragma once

#include <fstream>
#include <string>

#include "fsq/sph/solver.hpp"

namespace fsq::sph {

/// series.csv: t, dt, mass, px, py, angular, kinetic, potential, internal, energy, wall_fx,
/// wall_fy, max_speed, eta_left, eta_right, x_front, p_probe0, p_probe1, ...
class SeriesWriter {
 public:
  SeriesWriter(const std::string& path, std::size_t probes);
  void write(const Diagnostics& d);

 private:
  std::ofstream out_;
};

/// Fluid particles of the cloud (ghosts left out): x, y, u, v, rho, p, m, gamma.
void write_snapshot_csv(const std::string& path, const Cloud& c);
void write_snapshot_vtp(const std::string& path, const Cloud& c, double t);

}  // namespace fsq::sph
