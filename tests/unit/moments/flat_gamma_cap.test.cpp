// The Gamma-only path of the flat surface (flat_moments.cpp, GaussianCapTable: a Chebyshev series
// of the Gaussian's cap in s = sqrt((delta - d)/delta), used when only mu^W_00 is asked):
//  - against the adaptive path (the same cap by Gauss-Kronrod, asked together with mu^dW so that
//    the series is not used) at 2000 depths off the series' nodes, for b = 2, 3, 4 and h = 0.05,
//    1: the difference within the sum of both estimates, and below 2e-15 (the samples' rounding
//    noise is ~2e-16, the bound ~1e-14); a consistency check, the series being made from that path;
//  - the oracle's Gamma-only scene against the float128 references of tools/reference/
//    (reference_data/flat_gaussian_h*_b*.csv of fsq_flat_reference, bench_gaussian_h1_b3.csv of
//    fsq_bench_reference):
//    every value within its estimate and within 4e-15 (fsq's goal is 1e-13; the largest error
//    seen is 1.9e-15 at h = 0.05, where the adaptive path is off by 1.3e-15 as well).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "fsq/moments/flat_moments.hpp"
#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"

namespace {

// A consistency check, not accuracy evidence: the series is built from samples of the very
// adaptive path it is compared with (the next test holds the series to the float128 references).
TEST(FlatGammaCap, SeriesAgreesWithTheAdaptivePathConsistency) {
  for (const auto& [h, b] : {std::pair{1.0, 3.0}, {0.05, 3.0}, {1.0, 2.0}, {1.0, 4.0}}) {
    const fsq::AnyKernel k = fsq::GaussianKernel(h, b);
    const double delta = b * h;
    double worst = 0.0;
    for (int i = 0; i < 2000; ++i) {
      const double d = delta * (i + 0.123) / 2000;
      // Gamma alone at the scenes' default 1e-13 takes the series for all four kernels (asked
      // 1e-14, b = 2's series does not serve and the "fast" leg would be the adaptive path again);
      // Gamma with mu^dW takes the adaptive path at 1e-14
      const auto fast = fsq::flat_moments(k, d, {0, -1, -1}, 1e-13);
      const auto slow = fsq::flat_moments(k, d, {0, 0, -1}, 1e-14);
      // each took its own path: one series sum, and the Gauss-Kronrod panels
      ASSERT_EQ(fast.evaluations, 1) << "h " << h << " b " << b << " d " << d;
      ASSERT_GT(slow.evaluations, 1) << "h " << h << " b " << b << " d " << d;
      const double diff = std::abs(fast.W.value(0, 0) - slow.W.value(0, 0));
      EXPECT_LE(diff, fast.W.error(0, 0) + slow.W.error(0, 0))
          << "h " << h << " b " << b << " d " << d;
      EXPECT_LE(diff, 2e-15) << "h " << h << " b " << b << " d " << d;
      EXPECT_LT(fast.W.error(0, 0), 5e-14) << "the series' bound stays near the samples' rounding";
      worst = std::max(worst, diff);
    }
    std::printf("h %g b %g: series vs adaptive worst %.2g\n", h, b, worst);
  }
}

TEST(FlatGammaCap, GammaOnlySceneMatchesTheFloat128References) {
  const std::string dir = std::string(FSQ_SOURCE_DIR) + "/reference_data/";
  int checked = 0;
  for (const char* file :
       {"flat_gaussian_h1_b3.csv", "flat_gaussian_h1_b2.csv", "flat_gaussian_h1_b4.csv",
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
      const double h = std::stod(f[1]), b = std::stod(f[2]), x = std::stod(f[4]),
                   y = std::stod(f[5]);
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
