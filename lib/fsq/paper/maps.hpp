// Maps of Gamma and |grad Gamma| near a corner and near a drop (they join the paper's
// Fig. 3, which shows Gamma against depth under a flat surface only).
//
// A map is a regular grid over a rectangle; grid points outside the fluid are NaN, so a plot
// leaves them blank. Lengths are in units of h (h = 1), the Gaussian kernel with the given b.
#pragma once

#include <string>
#include <vector>

#include "fsq/geometry/surface.hpp"

namespace fsq::maps {

struct MapSpec {
  std::string name;  ///< file stem, e.g. "map_corner"
  std::string title;
  Surface surface;
  double b = 3.0;   ///< Gaussian, h = 1
  Vec2 lo{}, hi{};  ///< the rectangle shown
  int n = 121;      ///< grid points per side
};

struct MapGrid {
  std::vector<double> x, y;                    ///< n values each
  std::vector<double> gamma, grad_gamma_norm;  ///< n * n, row-major in y; NaN outside the fluid
  double worst_error = 0.0;                    ///< largest estimate over the map
};

/// The corner of a rectangular block (interior angle 90 degrees) and a drop of radius 2 delta.
std::vector<MapSpec> standard_maps(double b = 3.0, int n = 121);

MapGrid evaluate(const MapSpec& spec);

/// CSV with a header saying what, how and the command; columns x, y, Gamma, abs_gradGamma.
std::string to_csv(const MapSpec& spec, const MapGrid& grid);
/// A gnuplot script drawing both panels from datadir/<name>.csv into outdir/<name>.png and .svg;
/// datadir defaults to data_dir (relative to the script's folder, so the script holds no path of
/// the machine that wrote it) and outdir to the script's folder.
std::string to_gnuplot(const MapSpec& spec, const std::string& data_dir);

}  // namespace fsq::maps
