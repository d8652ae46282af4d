// The figures of the paper (lib/fsq/paper/figures.hpp), regenerated in memory with the fast path
// and compared with
// 1. the independent reference reference_data/figNN_reference.csv (tools/reference, float128,
//    nested tanh-sinh on Cartesian strips, no lib/ code; Fig. 3's curved surfaces and corners:
//    fig03_curved_reference.csv): every curve, >= 201 points each (d = delta
//    among them), to 1e-12 of the curve's scale. Scale: the curve's largest |reference value| over
//    |y| in [0, extent]; for a curve that is zero to that precision (the full divergence and div u
//    of u = (x, -y), Fig. 10) the panel's largest |reference value|. The reference's own error
//    estimates must be below 1e-15 of that scale, so that the comparison measures fsq;
// 2. the committed plot data plots/data/figNN.csv (written by `fsq figures` through the same fast
//    path: a regression check that the committed pictures' data are current, not an independent
//    one), to 1e-12 of the panel's largest |value|.
#include "fsq/paper/figures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "fsq/oracle/scene.hpp"

namespace fsq::figures {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// One curve of reference_data/figNN_reference.csv: the '# curve k: panel P | key=value | ...'
// header fields and the rows of that curve.
struct RefCurve {
  int panel = 0;
  std::map<std::string, std::string> meta;
  std::vector<double> abs_y, value, error;
};

std::vector<RefCurve> read_reference(const std::string& text) {
  std::vector<RefCurve> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# curve ", 0) == 0) {
      RefCurve c;
      std::string rest = line.substr(line.find(':') + 2);
      std::size_t pos = 0;
      while (pos != std::string::npos) {
        const std::size_t bar = rest.find(" | ", pos);
        const std::string item =
            rest.substr(pos, bar == std::string::npos ? std::string::npos : bar - pos);
        const std::size_t eq = item.find('=');
        if (item.rfind("panel ", 0) == 0)
          c.panel = std::stoi(item.substr(6));
        else if (eq != std::string::npos)
          c.meta[item.substr(0, eq)] = item.substr(eq + 1);
        pos = bar == std::string::npos ? bar : bar + 3;
      }
      out.push_back(c);
      continue;
    }
    if (line.empty() || line[0] == '#' || line[0] == 'c') continue;
    std::size_t k = 0;
    double y = 0, v = 0, e = 0;
    if (std::sscanf(line.c_str(), "%zu,%lf,%lf,%lf", &k, &y, &v, &e) == 4 && k < out.size()) {
      out[k].abs_y.push_back(y);
      out[k].value.push_back(v);
      out[k].error.push_back(e);
    }
  }
  return out;
}

// The reference's name of what a fast-path curve plots (tools/reference/SPEC.md names).
std::string reference_quantity(const Curve& c) {
  switch (c.source) {
    case Source::gamma:
      return "Gamma";
    case Source::grad_gamma_y:
      return "gradGamma";
    case Source::gradp:
      return "gradp_" + gradient_form_name(c.gradient_form);
    case Source::gradp_exact:
      return "gradp_exact";
    case Source::divu:
      return "divu_" + divergence_form_name(c.divergence_form);
    case Source::divu_exact:
      return "divu_exact";
  }
  return "?";
}
std::string reference_component(const Curve& c) {
  switch (c.source) {
    case Source::gradp:
    case Source::gradp_exact:
      return c.component == 0 ? "x" : "y";
    case Source::grad_gamma_y:
      return "y";
    default:
      return "0";
  }
}

class FigureIndependentReference : public ::testing::TestWithParam<int> {};

TEST_P(FigureIndependentReference, EveryCurveWithin1e12OfItsScale) {
  const int n = GetParam();
  Figure fig = make_figure(n, 3.0);
  evaluate(fig);
  const std::string path =
      std::string(FSQ_SOURCE_DIR) + "/reference_data/" + fig.name + "_reference.csv";
  auto ref = read_reference(read_text(path));
  // Fig. 3's lower row (curved surfaces and corners) has its own reference file, from
  // tools/reference/fsq_curved_reference --figure3: its curves follow those of the first.
  const std::string curved_path =
      std::string(FSQ_SOURCE_DIR) + "/reference_data/" + fig.name + "_curved_reference.csv";
  if (std::ifstream(curved_path)) {
    const auto more = read_reference(read_text(curved_path));
    ref.insert(ref.end(), more.begin(), more.end());
  }
  std::size_t curves = 0;
  for (const auto& panel : fig.panels) curves += panel.curves.size();
  ASSERT_EQ(ref.size(), curves) << path << ": one reference curve per fast-path curve";
  std::size_t k = 0;
  double worst_fig = 0.0;
  for (std::size_t p = 0; p < fig.panels.size(); ++p) {
    const auto& panel = fig.panels[p];
    double panel_scale = 0.0;
    for (std::size_t j = 0; j < panel.curves.size(); ++j)
      for (double v : ref[k + j].value) panel_scale = std::max(panel_scale, std::abs(v));
    for (const auto& c : panel.curves) {
      const RefCurve& r = ref[k];
      const std::string what =
          "fig " + std::to_string(n) + " curve " + std::to_string(k) + " (" + c.label + ")";
      // The reference curve is the same curve: panel, quantity, component, field, kernel, h, b.
      EXPECT_EQ(r.panel, int(p) + 1) << what;
      EXPECT_EQ(r.meta.at("quantity"), reference_quantity(c)) << what;
      EXPECT_EQ(r.meta.at("component"), reference_component(c)) << what;
      EXPECT_EQ(r.meta.at("field"), c.field()) << what;
      EXPECT_EQ(r.meta.at("kernel").substr(0, r.meta.at("kernel").find(' ')), c.kernel) << what;
      EXPECT_EQ(std::stod(r.meta.at("h")), c.h) << what;
      EXPECT_EQ(r.meta.count("surface") ? r.meta.at("surface") : "flat", c.geometry()) << what;
      if (c.kernel == "gaussian") {
        EXPECT_EQ(std::stod(r.meta.at("b")), c.b) << what;
      }
      ASSERT_EQ(r.abs_y.size(), c.abs_y.size()) << what;
      ASSERT_GE(c.abs_y.size(), 201u) << what;
      // The curve is not smooth at d = delta (Gamma reaches 1 there): that depth is a grid point.
      const double delta = std::stod(r.meta.at("delta"));
      if (delta <= c.abs_y.back()) {
        EXPECT_NE(std::find(c.abs_y.begin(), c.abs_y.end(), delta), c.abs_y.end())
            << what << ": d = delta missing";
      }
      double scale = 0.0;
      for (double v : r.value) scale = std::max(scale, std::abs(v));
      if (scale <= 1e-12 * panel_scale) scale = panel_scale;  // a curve that is zero
      double worst = 0.0, worst_at = 0.0, worst_ref_err = 0.0;
      for (std::size_t i = 0; i < c.abs_y.size(); ++i) {
        // the same abscissae, bit for bit (both are extent * i / 200 in double)
        ASSERT_EQ(r.abs_y[i], c.abs_y[i]) << what << " point " << i;
        worst_ref_err = std::max(worst_ref_err, r.error[i] / scale);
        const double ratio = std::abs(c.value[i] - r.value[i]) / (1e-12 * scale);
        if (ratio > worst) {
          worst = ratio;
          worst_at = c.abs_y[i];
        }
        EXPECT_LE(ratio, 1.0) << what << " at |y| = " << c.abs_y[i] << ": fsq " << c.value[i]
                              << ", reference " << r.value[i];
      }
      EXPECT_LE(worst_ref_err, 1e-15) << what << ": reference not precise enough";
      std::printf(
          "fig %2d curve %zu %-28s %-13s %-34s h=%-5g scale %-9.3g worst |fsq-ref|/(1e-12 scale) "
          "%.3g at |y| = %g\n",
          n, k, (r.meta.at("quantity") + " " + r.meta.at("component")).c_str(),
          r.meta.at("kernel").substr(0, r.meta.at("kernel").find(' ')).c_str(),
          (c.surface.empty() ? r.meta.at("field") : c.geometry()).c_str(), c.h, scale, worst,
          worst_at);
      worst_fig = std::max(worst_fig, worst);
      ++k;
    }
  }
  std::printf("fig %2d: %zu curves, worst |fsq - reference| / (1e-12 x curve scale) = %.3g\n", n, k,
              worst_fig);
}

INSTANTIATE_TEST_SUITE_P(Paper, FigureIndependentReference, ::testing::ValuesIn(figure_numbers()),
                         [](const ::testing::TestParamInfo<int>& p) {
                           return "Fig" + std::to_string(p.param);
                         });

// A regression check (see the top): the committed plots/data/figNN.csv were written by fsq.
class FigurePlotDataRegression : public ::testing::TestWithParam<int> {};

TEST_P(FigurePlotDataRegression, CurvesMatchCommittedCsv) {
  const int n = GetParam();
  Figure fig = make_figure(n, 3.0);
  const double worst = evaluate(fig);
  // The oracle's own error estimate, relative to each panel's scale; the scene asks 1e-13, and
  // the C form's nested Gamma table brings it to ~1e-12 (Fig. 9); 1e-11 leaves room.
  EXPECT_LT(worst, 1e-11) << "worst relative error estimate";
  const std::string path = std::string(FSQ_SOURCE_DIR) + "/plots/data/" + fig.name + ".csv";
  const std::string text = read_text(path);
  ASSERT_FALSE(text.empty()) << "missing " << path
                             << " (run `fsq figures` from the repository root)";
  const auto committed = read_csv_curves(text);
  // The regenerated CSV must describe the same curves (same header lines, same order).
  const auto regenerated = read_csv_curves(to_csv(fig, "fsq figure " + std::to_string(n), worst));
  ASSERT_EQ(committed.size(), regenerated.size());
  std::size_t k = 0;
  double worst_seen = 0.0;
  for (const auto& panel : fig.panels) {
    double scale = 0.0;
    for (const auto& c : panel.curves)
      for (double v : c.value) scale = std::max(scale, std::abs(v));
    for (const auto& c : panel.curves) {
      const auto& ref = committed[k];
      EXPECT_EQ(ref.header, regenerated[k].header);
      ASSERT_EQ(ref.abs_y.size(), c.abs_y.size()) << ref.header;
      ASSERT_GE(c.abs_y.size(), 201u);
      for (std::size_t i = 0; i < c.abs_y.size(); ++i) {
        ASSERT_NEAR(ref.abs_y[i], c.abs_y[i], 1e-15 * c.abs_y.back()) << ref.header;
        const double diff = std::abs(ref.value[i] - c.value[i]);
        worst_seen = std::max(worst_seen, diff / scale);
        ASSERT_LE(diff, 1e-12 * scale) << ref.header << " at |y| = " << c.abs_y[i];
      }
      ++k;
    }
  }
  std::printf("fig %d: %zu curves, max |regenerated - committed| / panel scale = %.3g\n", n, k,
              worst_seen);
}

INSTANTIATE_TEST_SUITE_P(Paper, FigurePlotDataRegression, ::testing::ValuesIn(figure_numbers()),
                         [](const ::testing::TestParamInfo<int>& p) {
                           return "Fig" + std::to_string(p.param);
                         });

// The gnuplot script plots every block of the CSV once, with the paper's legends.
TEST(FigureScripts, EveryBlockPlottedWithLegend) {
  for (int n : figure_numbers()) {
    Figure fig = make_figure(n);
    evaluate(fig, 3);
    const std::string gp = to_gnuplot(fig);
    std::size_t blocks = 0;
    for (const auto& p : fig.panels) blocks += p.curves.size() + (p.is_arrow_plot ? 1 : 0);
    for (std::size_t b = 0; b < blocks; ++b)
      EXPECT_NE(gp.find("data index " + std::to_string(b) + " "), std::string::npos)
          << "fig " << n << " block " << b;
    EXPECT_EQ(gp.find("data index " + std::to_string(blocks) + " "), std::string::npos);
    EXPECT_NE(gp.find("pngcairo"), std::string::npos);
    EXPECT_NE(gp.find("set terminal svg"), std::string::npos);
    for (const auto& p : fig.panels)
      for (const auto& c : p.curves) EXPECT_NE(gp.find(c.label), std::string::npos) << c.label;
  }
}

// What the figures are (docs/paper.md#figures): checked on the definitions, not the numbers.
TEST(FigureDefinitions, MatchPaperNotes) {
  const Figure f6 = make_figure(6);
  ASSERT_EQ(f6.panels.size(), 2u);
  EXPECT_EQ(f6.panels[0].curves.size(), 3u);  // exact, std h = 0.05, std h = 0.02
  EXPECT_EQ(f6.panels[0].curves[2].h, 0.02);
  const Figure f7 = make_figure(7);
  EXPECT_EQ(f7.panels[0].curves.size(), 4u);  // exact, std, B, S in y
  EXPECT_EQ(f7.panels[1].curves.size(), 3u);  // exact, std, S in x
  EXPECT_EQ(f7.panels[1].curves[0].component, 0);
  EXPECT_TRUE(make_figure(10).panels[1].is_arrow_plot);
  EXPECT_TRUE(make_figure(11).panels[1].is_arrow_plot);
  EXPECT_THROW(make_figure(5), std::invalid_argument);
  // |y| runs over [0, delta] for each h: 0.15 for h = 0.05 and 0.06 for h = 0.02 (b = 3).
  Figure f8 = make_figure(8);
  evaluate(f8, 201);
  EXPECT_DOUBLE_EQ(f8.panels[0].curves[1].abs_y.back(), 0.15);
  EXPECT_DOUBLE_EQ(f8.panels[1].curves[1].abs_y.back(), 0.06);
  // Fig. 3: the flat row (three kernels), then the Gaussian near a drop and a cavity of radius
  // 2 delta and along the bisector of 90 and 270 degree corners, each with the flat curve.
  const Figure f3 = make_figure(3);
  ASSERT_EQ(f3.panels.size(), 4u);
  EXPECT_EQ(f3.rows, 2);
  EXPECT_EQ(f3.panels[2].curves[0].geometry(), "flat");
  EXPECT_EQ(f3.panels[2].curves[1].geometry(), "disc centre (0, -6) R 6 fluid inside");
  EXPECT_EQ(f3.panels[2].curves[2].geometry(), "disc centre (0, 6) R 6 fluid outside");
  EXPECT_EQ(f3.panels[3].curves[1].geometry(), "polygon (0, 0) (-10, -10) (10, -10)");
  EXPECT_EQ(f3.panels[3].curves[2].geometry(),
            "polygon (0, 0) (-10, 10) (-10, -10) (10, -10) (10, 10)");
}

}  // namespace
}  // namespace fsq::figures
