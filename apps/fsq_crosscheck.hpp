// `fsq crosscheck`: the oracle against particles, the command-line side of
// lib/fsq/particles/crosscheck.hpp.
//
//   fsq crosscheck SNAPSHOT.csv SCENE.json [--columns field=header,...] [--json]
//                  [--plot plots/crosscheck.png] [-o per-particle.csv] [--shift DX,DY]
//                  [--region X0,X1,Y0,Y1]
//   fsq crosscheck --study [--ratios 1.33,2,4,8,16] [--plot plots/crosscheck_convergence.png]
//   [--json]
#pragma once

#include <string>
#include <vector>

namespace fsq_app {

struct CrosscheckOptions {
  std::string snapshot, scene, columns, plot, output;
  std::vector<double> shift;   ///< dx, dy added to every particle position (empty: none)
  std::vector<double> region;  ///< x0, x1, y0, y1 of the particles summarised (empty: all)
  bool json = false;
  bool study = false;
  std::vector<double> ratios{1.33, 2, 4, 8, 16};  ///< h / dx of the convergence study
  bool render = true;
};

/// 0 ok, 1 bad input (SnapshotError, SceneError), 2 an oracle value missed its tolerance,
/// 3 gnuplot failed (the data and the script are written).
int run_crosscheck(const CrosscheckOptions& opt);

}  // namespace fsq_app
