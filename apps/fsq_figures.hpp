// `fsq figure N` and `fsq figures` (issue 3): the command-line side of lib/fsq/figures.hpp.
#pragma once

#include <string>
#include <vector>

namespace fsq_app {

struct FiguresOptions {
  std::vector<int> numbers;          ///< empty: all
  double b = 3.0;
  std::string out_dir = "plots";     ///< .gp, .png, .svg
  std::string data_dir = "plots/data";     ///< .csv (the fast-path curves the pictures plot)
  bool render = true;                ///< run gnuplot
};

/// Writes the CSV and gnuplot script of each requested figure and renders PNG and SVG.
int run_figures(const FiguresOptions& opt);

}  // namespace fsq_app
