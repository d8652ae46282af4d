// `fsq maps`: maps of Gamma and |grad Gamma| near a corner and a drop (lib/fsq/paper/maps.hpp), as
// CSV in the data folder and PNG/SVG pictures in the plots folder (beside the paper's Fig. 3).
#pragma once

#include <string>

namespace fsq_app {

struct MapsOptions {
  double b = 3.0;
  int n = 121;                              ///< grid points per side
  std::string out_dir = "plots";            ///< .gp, .png, .svg
  std::string data_dir = "reference_data";  ///< .csv
  bool render = true;
};

/// 0 on success, 1 on an unwritable folder, 3 when gnuplot failed (CSV and .gp are written).
int run_maps(const MapsOptions& opt);

}  // namespace fsq_app
