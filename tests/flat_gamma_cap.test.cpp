// The tabulated caps of the flat surface (flat_moments.cpp, GaussianCapTable: Chebyshev series of
// the Gaussian's caps in s = sqrt((delta - d)/delta), for Gamma alone and for every other request):
//  - against the adaptive path (the same cap by Gauss-Kronrod: the three-argument flat_moments,
//    which never takes a series) at 2000 depths off the series' nodes, for b = 2, 3, 4 and h = 0.05,
//    1: the difference within the sum of both estimates, and below 3e-15 (each side errs by
//    up to ~1.3e-15 at h = 0.05, the bound is ~1e-14);
//  - the oracle's Gamma-only scene against the float128 references (tests/reference/
//    fsq_flat_reference: reference_data/flat_gaussian_h*_b*.csv, and bench/reference's file):
//    every value within its estimate and within 4e-15 (fsq's goal is 1e-13; the largest error
//    seen is 1.9e-15 at h = 0.05, where the adaptive path is off by 1.3e-15 as well).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "fsq/flat_moments.hpp"
#include "fsq/oracle.hpp"
#include "fsq/scene.hpp"

namespace {

TEST(FlatGammaCap, SeriesAgreesWithTheAdaptivePath) {
  for (const auto& [h, b] : {std::pair{1.0, 3.0}, {0.05, 3.0}, {1.0, 2.0}, {1.0, 4.0}}) {
    const fsq::AnyKernel k = fsq::GaussianKernel(h, b);
    const double delta = b * h;
    double worst = 0.0;
    for (int i = 0; i < 2000; ++i) {
      const double d = delta * (i + 0.123) / 2000;
      const auto fast = fsq::flat_moments(k, d, {0, -1, -1}, 1e-13);
      ASSERT_EQ(fast.evaluations, 1) << "the series serves the default tolerance";
      const auto slow = fsq::flat_moments(k, d, {0, -1, -1});  // the adaptive rule alone, at 1e-14
      const double diff = std::abs(fast.W.value(0, 0) - slow.W.value(0, 0));
      EXPECT_LE(diff, fast.W.error(0, 0) + slow.W.error(0, 0)) << "h " << h << " b " << b << " d " << d;
      // 3e-15: each side errs by up to ~1.3e-15 (h = 0.05; float128 check below)
      EXPECT_LE(diff, 3e-15) << "h " << h << " b " << b << " d " << d;
      EXPECT_LT(fast.W.error(0, 0), 5e-14) << "the series' bound stays near the samples' rounding";
      worst = std::max(worst, diff);
    }
    std::printf("h %g b %g: series vs adaptive worst %.2g\n", h, b, worst);
  }
}

// Every other Gaussian request (orders up to 6) takes its caps from the same kind of table, one
// series per moment, built for h = 1 and scaled to h (flat_moments.cpp): against the adaptive rule
// at 1000 depths off the nodes, for b = 2, 3, 4 and h = 1, 0.05, 0.013. Tolerances: the difference
// within the sum of both estimates (the honest claim), and below 8e-15 of the moment's natural
// scale delta^{i+j} (h^-2 for W'/r) (the largest seen is 5.3e-15 at h = 0.05, where the adaptive
// rule's own error is of that size); the table is used (one evaluation) wherever it converged:
// every order at b = 3 and 4, up to (2, 3) at b = 2.
TEST(FlatCapTables, EveryMomentAgreesWithTheAdaptivePath) {
  struct Case {
    double h, b;
    fsq::FlatMomentOrders orders;
    bool tabulated;
  };
  const std::vector<Case> cases = {{1.0, 3.0, {-1, 1, -1}, true},  {1.0, 3.0, {2, 3, 2}, true},
                                   {1.0, 3.0, {4, 5, -1}, true},   {0.05, 3.0, {2, 3, -1}, true},
                                   {0.013, 4.0, {4, 5, -1}, true}, {1.0, 2.0, {2, 3, -1}, true},
                                   {1.0, 2.0, {4, 5, -1}, false}};
  for (const Case& c : cases) {
    const fsq::AnyKernel k = fsq::GaussianKernel(c.h, c.b);
    const double delta = c.b * c.h;
    double worst = 0.0;
    for (int i = 0; i < 1000; ++i) {
      const double d = delta * (i + 0.123) / 1000;
      const auto fast = fsq::flat_moments(k, d, c.orders, 1e-13);
      const auto slow = fsq::flat_moments(k, d, c.orders);  // the adaptive rule alone, at 1e-14
      if (i == 0) {  // (the chord moments' closed forms count their own evaluations)
        const auto caps = fsq::flat_moments(k, d, {c.orders.W, c.orders.dW, -1}, 1e-13);
        EXPECT_EQ(caps.evaluations == 1, c.tabulated)
            << "h " << c.h << " b " << c.b << " orders " << c.orders.W << " " << c.orders.dW;
      }
      for (int g = 0; g < 2; ++g) {
        const fsq::MomentTable& F = g == 0 ? fast.W : fast.dW;
        const fsq::MomentTable& S = g == 0 ? slow.W : slow.dW;
        for (int a = 0; a <= F.order(); ++a)
          for (int b = 0; a + b <= F.order(); ++b) {
            const double diff = std::abs(F.value(a, b) - S.value(a, b));
            const double scale = std::pow(delta, a + b) / (g == 1 ? c.h * c.h : 1.0);
            EXPECT_LE(diff, F.error(a, b) + S.error(a, b))
                << "h " << c.h << " b " << c.b << " d " << d << (g ? " dW " : " W ") << a << "," << b;
            EXPECT_LE(diff, 8e-15 * scale) << "h " << c.h << " b " << c.b << " d " << d << " " << a << "," << b;
            worst = std::max(worst, diff / scale);
          }
      }
      // the chord moments are closed forms either way: the same
      for (std::size_t q = 0; q < fast.chord.size(); ++q) EXPECT_EQ(fast.chord[q], slow.chord[q]);
    }
    std::printf("h %g b %g orders (%d, %d): table vs adaptive worst %.2g of the scale\n", c.h, c.b, c.orders.W,
                c.orders.dW, worst);
  }
}

TEST(FlatGammaCap, GammaOnlySceneMatchesTheFloat128References) {
  const std::string dir = std::string(FSQ_SOURCE_DIR) + "/reference_data/";
  int checked = 0;
  for (const char* file : {"flat_gaussian_h1_b3.csv", "flat_gaussian_h1_b2.csv", "flat_gaussian_h1_b4.csv",
                           "flat_gaussian_h0.05_b3.csv", "bench_gaussian_h1_b3.csv"}) {
    std::ifstream in(dir + file);
    ASSERT_TRUE(in) << file;
    std::string line;
    while (std::getline(in, line)) {
      // kernel,h,b,fields,x,y,d_over_delta,quantity,component,value,error
      std::stringstream ss(line);
      std::vector<std::string> f;
      for (std::string item; std::getline(ss, item, ',');) f.push_back(item);
      if (f.size() < 11 || f[7] != "Gamma" || f[0] != "gaussian") continue;
      const double h = std::stod(f[1]), b = std::stod(f[2]), x = std::stod(f[4]), y = std::stod(f[5]);
      const double ref = std::stod(f[9]);
      const nlohmann::json scene{{"kernel", {{"type", "gaussian"}, {"h", h}, {"b", b}}},
                                 {"points", {{x, y}}},
                                 {"quantities", {"Gamma"}}};
      const fsq::Oracle oracle(fsq::parse_scene(scene));
      const auto r = oracle.evaluate({x, y});
      ASSERT_TRUE(r.gamma.has_value());
      EXPECT_LE(std::abs(r.gamma->value - ref), r.gamma->error) << file << " y " << y;
      EXPECT_LE(std::abs(r.gamma->value - ref), 4e-15) << file << " y " << y;
      EXPECT_TRUE(r.converged) << file << " y " << y;
      ++checked;
    }
  }
  EXPECT_GE(checked, 50) << "reference Gamma rows read";
}

}  // namespace
