// `fsq figure N` and `fsq figures`: the command-line side of lib/fsq/paper/figures.hpp.
#pragma once

#include <string>
#include <vector>

namespace fsq_app {

struct FiguresOptions {
  std::vector<int> numbers;  ///< empty: all
  double b = 3.0;
  std::string out_dir = "plots";        ///< .gp, .png, .svg
  std::string data_dir = "plots/data";  ///< .csv (the fast-path curves the pictures plot)
  bool render = true;                   ///< run gnuplot
};

/// Writes the CSV and gnuplot script of each requested figure and renders PNG and SVG.
int run_figures(const FiguresOptions& opt);

/// Runs `gnuplot -e VARS SCRIPT...` (no shell) and waits; true when it exited with status 0.
bool run_gnuplot(const std::string& vars, const std::vector<std::string>& scripts);

}  // namespace fsq_app
