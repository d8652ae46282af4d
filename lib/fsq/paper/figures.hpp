// The figures of Colagrossi, Antuono & Le Touzé (2009), Appendix B (Figs. 6-11) and Fig. 3, as
// data: each figure is a list of panels, each panel a list of curves, and each curve says what
// it is (quantity, form, component, field, kernel, h, b, surface) and how to compute it. Evaluating
// a figure fills the curves by sweeping the oracle (oracle.hpp) along x = (0, y), |y| in
// [0, delta] (docs/paper.md#figures): under the flat surface y = 0, or, in Fig. 3's lower row,
// near a curved or cornered surface placed so that (0, 0) is its surface point (or corner vertex)
// and -y its inward normal (or bisector). The CSV writer and the gnuplot-script writer only read
// the filled figure.
//
// Names follow the paper: the legend of a curve is the paper's notation (⟨∇p⟩, ⟨∇p⟩^B, ...),
// written for gnuplot's enhanced-text mode.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "fsq/operators/operators.hpp"

namespace fsq::figures {

/// What a curve plots at each abscissa.
enum class Source {
  gamma,         ///< Gamma(x), eq. (10)
  grad_gamma_y,  ///< d Gamma / dy as a volume integral, eq. (16)
  gradp,         ///< a pressure-gradient form, component `component`
  gradp_exact,   ///< the analytic gradient of p, component `component`
  divu,          ///< a velocity-divergence form
  divu_exact,    ///< the analytic div u
};

struct Curve {
  std::string label;  ///< legend, gnuplot enhanced text, paper notation
  Source source = Source::gamma;
  GradientForm gradient_form = GradientForm::std;
  DivergenceForm divergence_form = DivergenceForm::full;
  int component = 1;  ///< 0: x, 1: y (gradients)
  std::string kernel = "gaussian";
  double h = 0.05, b = 3.0;
  std::string p = "-y";                     ///< the pressure field (scene syntax)
  std::array<std::string, 2> u{"x", "-y"};  ///< the velocity field (scene syntax)
  double y_extent = 0.0;        ///< |y| runs over [0, y_extent]; 0 means the kernel support delta
  std::string style = "solid";  ///< solid, dashed, dashdot, longdash, dotted
  /// The scene's "surface" object (scene.hpp) as JSON text; empty: the flat surface y = 0.
  std::string surface;
  // Filled by evaluate():
  std::vector<double> abs_y, value, error;

  std::string quantity() const;  ///< e.g. "gradp:C, y component" / "Gamma" / "divu:exact"
  std::string field() const;     ///< e.g. "p = -y" / "u = (x, -y)" / "-"
  /// The surface in words, e.g. "flat", "disc centre (0, -6) R 6 fluid inside", "polygon (0, 0)
  /// (-10, -10) (10, -10)" (numbers as %g): what the CSV headers and the reference name.
  std::string geometry() const;
};

/// An arrow sketch of a velocity field (right panels of Figs. 10 and 11).
struct ArrowField {
  std::array<std::string, 2> u{"x", "-y"};
  double x_half_width = 0.15, depth = 0.15;  ///< the box [-w, w] x [-depth, 0]
  int nx = 15, ny = 8;
  // Filled by evaluate(): x, y, ux, uy per arrow (arrows scaled for plotting by the script).
  std::vector<std::array<double, 4>> arrows;
};

struct Panel {
  std::string title, xlabel, ylabel;
  std::vector<Curve> curves;
  bool is_arrow_plot = false;
  ArrowField arrows;
  std::string key_position = "top right";  ///< gnuplot `set key` position
  double ytic_step = 0.0;                  ///< distance between y tics; 0: gnuplot's choice
};

/// Abscissae per curve: |y| in steps of delta / 200, as in the float128 reference curves of
/// reference_data/ that tests/paper/figures.test.cpp compares point by point.
inline constexpr int kPointsPerCurve = 201;

struct Figure {
  int number = 0;
  /// Abscissae per curve, |y| = extent * i / (points - 1): the grid holds the depths where a
  /// curve is not smooth (d = delta is the last point; Fig. 3 takes 241 so that its kernels'
  /// d = h, 2h and 3h are grid points).
  int points = kPointsPerCurve;
  std::string name;     ///< "fig06"
  std::string caption;  ///< one line: what the paper shows
  int rows = 1;         ///< panel rows of the picture (panels fill them left to right)
  std::vector<Panel> panels;
};

/// The figure numbers fsq reproduces, in order.
std::vector<int> figure_numbers();

/// Figure n (one of figure_numbers()); throws std::invalid_argument otherwise. b is the Gaussian
/// support ratio delta/h (paper: b = O(1)).
///  3: Gamma and dGamma/dy against |y|/h for three kernels (flat surface, upper row); Gamma of
///     the Gaussian near a drop and a cavity of radius 2 delta and along the bisectors of 90 and
///     270 degree corners, with the flat curve for comparison (lower row).
///  6: p = -y: <grad p> for h = 0.05, 0.02; <grad p>^B against std.
///  7: p = -y(1 + x + y), h = 0.05: std, B, S in y; std, S in x.
///  8: linear p: B and C, h = 0.05 and 0.02.
///  9: quadratic p, h = 0.05: B and C, y and x derivatives.
/// 10: u = (x, -y): <div u> full and B, h = 0.05 and 0.02; an arrow sketch of u.
/// 11: u = (x^2+xy+y^2, x^2-2xy+y^2), h = 0.05: full and B; an arrow sketch of u.
Figure make_figure(int n, double b = 3.0);

/// Fills every curve (and arrow field) of the figure at points_per_curve abscissae (0: the
/// figure's own `points`). Curves sharing kernel, h, b, fields and surface share one oracle, swept
/// in parallel over the points (sweep.hpp): the results do not depend on the thread count, and an
/// exception of any point reaches the caller.
/// Returns the worst relative error estimate of any value: its error over the largest |value| of
/// its panel.
double evaluate(Figure& fig, int points_per_curve = 0);

/// The CSV of a filled figure: a '#' header (figure, what each curve is, command, precision),
/// then one block per curve ("# curve k" line, rows "abs_y,value,error"), blocks separated by
/// two blank lines (gnuplot `index k`); arrow fields follow as blocks of "x,y,ux,uy,dx,dy".
std::string to_csv(const Figure& fig, const std::string& command, double worst_relative);

/// The gnuplot script for a filled figure: reads `datadir . '/figNN.csv'`, writes
/// `outdir . '/figNN.png'` and `.svg`; datadir and outdir default to 'data' and '.' (relative to
/// the script's own folder, plots/: plots/data/figNN.csv), and may be set with gnuplot -e.
std::string to_gnuplot(const Figure& fig);

/// A curve read back from a CSV written by to_csv (for the regression test).
struct CsvCurve {
  std::string header;  ///< the "# curve k: ..." line
  std::vector<double> abs_y, value;
};
std::vector<CsvCurve> read_csv_curves(const std::string& csv_text);

}  // namespace fsq::figures
