// `fsq bench --quick --json`: the documented JSON shape, every error finite, and fsq's
// own true errors (against the float128 references reference_data/bench_gaussian_h1_b3.csv and,
// for the drop and wave rows, bench_curved_gaussian_h0.1_b3.csv) at most 1e-13 for every
// geometry, quantity and depth d/h in {0, 0.5, 1, 2, 2.99}. The error is
// max |value - ref| / max(|ref|, natural scale): 1e-13 is the study's goal for fsq (and the
// flat oracle's tolerance in tests/reference/flat_reference.test.cpp); --quick has fsq's wave C
// forms at d/h 1 only (the slow ones), all five depths being checked by BenchWaveCForms below. No
// time is checked, only that the times are positive numbers.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "baselines.hpp"
#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"
#include "reference.hpp"
#include "study.hpp"

namespace {

TEST(BenchCli, QuickJsonHasTheDocumentedShapeAndFsqIsWithin1e13) {
  const std::string cmd = std::string(FSQ_BINARY) + " bench --quick --json --reference " +
                          FSQ_SOURCE_DIR + "/reference_data/bench_gaussian_h1_b3.csv 2>/dev/null";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe) != nullptr) out += buf.data();
  const int status = pclose(pipe);
  ASSERT_EQ(WEXITSTATUS(status), 0);
  const auto j = nlohmann::json::parse(out);
  ASSERT_TRUE(j["rows"].is_array());
  std::set<std::string> methods, fsq_cells;
  const std::set<std::string> quantities = {"Gamma",   "gradGamma", "gradp_B",
                                            "gradp_C", "divu_full", "divu_C"};
  const std::set<std::string> c_forms = {"gradp_C",
                                         "divu_C"};  // --quick: on the wave at d/h 1 only
  const std::set<std::string> geometries = {"flat", "drop", "wave"};
  const std::set<double> depths = {0.0, 0.5, 1.0, 2.0, 2.99};
  for (const auto& r : j["rows"]) {
    for (const char* key :
         {"method", "quantity", "geometry", "d_over_h", "error", "seconds_per_eval"})
      ASSERT_TRUE(r.contains(key)) << key << " missing in " << r.dump();
    const std::string m = r["method"], q = r["quantity"], g = r["geometry"];
    const double d = r["d_over_h"], error = r["error"], secs = r["seconds_per_eval"];
    methods.insert(m);
    EXPECT_TRUE(geometries.count(g)) << g;
    EXPECT_TRUE(g != "wave" || !c_forms.count(q) ||
                (fsq::bench::study::kWaveCForms && (m != "fsq" || d == 1.0)))
        << r.dump();
    EXPECT_TRUE(quantities.count(q)) << q;
    EXPECT_TRUE(depths.count(d)) << d;
    EXPECT_TRUE(std::isfinite(error) && error >= 0) << r.dump();
    EXPECT_TRUE(std::isfinite(secs) && secs > 0) << r.dump();
    // every baseline computes the same integral: even its loosest setting is within 10%
    EXPECT_LT(error, 0.1) << r.dump();
    if (m == "fsq") {
      EXPECT_LE(error, 1e-13) << r.dump();
      fsq_cells.insert(g + ":" + q + "@" + std::to_string(d));
    }
  }
  const std::size_t wave_quantities =
      quantities.size() - c_forms.size();  // at every depth, the C forms at one
  EXPECT_EQ(fsq_cells.size(), (2 * quantities.size() + wave_quantities) * depths.size() +
                                  (fsq::bench::study::kWaveCForms ? c_forms.size() : 0))
      << "fsq at every geometry, quantity and depth";
  for (const char* m :
       {"fsq", "hcubature_box", "hcubature_split", "hcubature_split_nested", "gsl_cquad",
        "boost_gauss_kronrod", "boost_tanh_sinh", "gsl_vegas", "particle_lattice"})
    EXPECT_TRUE(methods.count(m)) << m;
  ASSERT_TRUE(j["scaling"].is_array());
  EXPECT_FALSE(j["scaling"].empty());
  for (const auto& s : j["scaling"]) {
    EXPECT_GT(s["points"].get<long>(), 0);
    EXPECT_TRUE(s["threads"] == 1 || s["threads"] == 2);
  }
}

TEST(BenchCli, AnUnknownMethodIsBadInput) {
  const std::string cmd = std::string(FSQ_BINARY) + " bench --quick --methods nope --reference " +
                          FSQ_SOURCE_DIR +
                          "/reference_data/bench_gaussian_h1_b3.csv 2>/dev/null >/dev/null";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 1);
}

// --merge: a part of the study re-measured, the earlier run's other cells kept. An earlier run of
// two rows in to_csv()'s format (a flat fsq Gamma row with a made-up time, which the new run
// replaces, and a drop hcubature_box row, which it keeps as it is) and one sweep; the new run
// measures fsq's flat Gamma.
TEST(BenchCli, MergeKeepsTheEarlierRunsOtherCells) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("fsq_bench_merge_" + std::to_string(::getpid()));
  fs::create_directories(dir / "earlier");
  const std::string kept =
      "drop,hcubature_box,Gamma,1,tolerance,9.9999999999999995e-07,1.234500e-05,6.789000e-03,1."
      "000e-06,17,1,none";
  {
    std::ofstream csv(dir / "earlier" / "work_precision.csv");
    csv << "# fsq bench: work-precision rows (load average 1 2 3)\n"
           "geometry,method,quantity,d_over_h,setting_name,setting,error,seconds_per_eval,error_"
           "estimate,evaluations,converged,gamma_star\n"
           "flat,fsq,Gamma,0,tolerance,1e-13,9.000000e-01,4.200000e+01,1.000e-14,1,1,none\n"
        << kept << "\n";
    std::ofstream dat(dir / "earlier" / "cost_growth.dat");
    dat << "# figure 1 thread(s)\n10 1.000000e-04 5.000000e-06\n";
  }
  const std::string cmd = std::string(FSQ_BINARY) +
                          " bench --geometries flat --methods fsq --quantities Gamma --merge " +
                          (dir / "earlier").string() + " --out-dir " + (dir / "new").string() +
                          " --no-render --reference " + FSQ_SOURCE_DIR +
                          "/reference_data/bench_gaussian_h1_b3.csv 2>/dev/null >/dev/null";
  ASSERT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0);
  std::ifstream in(dir / "new" / "work_precision.csv");
  ASSERT_TRUE(in);
  int fsq_gamma = 0, kept_rows = 0;
  for (std::string line; std::getline(in, line);) {
    if (line == kept) ++kept_rows;
    if (line.rfind("flat,fsq,Gamma,", 0) == 0) {
      ++fsq_gamma;
      EXPECT_EQ(line.find("4.200000e+01"), std::string::npos)
          << "the earlier fsq row is replaced: " << line;
    }
  }
  EXPECT_EQ(kept_rows, 1);
  EXPECT_EQ(fsq_gamma, 5 * 6) << "five depths, six tolerances";
  std::ifstream dat(dir / "new" / "cost_growth.dat");
  std::stringstream sweeps;
  sweeps << dat.rdbuf();
  EXPECT_NE(sweeps.str().find("10 1.000000e-04 5.000000e-06"), std::string::npos)
      << "the earlier sweep kept";
  std::ifstream md(dir / "new" / "work_precision.md");
  std::stringstream summary;
  summary << md.rdbuf();
  EXPECT_NE(summary.str().find("--merge"), std::string::npos) << "the command is on record";
  fs::remove_all(dir);
}

// The wave's C forms (the study's last rows): fsq's Oracle (wave_inverse_gamma_moments.hpp, the
// band integral with an adaptive Gamma(x*) a node) at tolerance 1e-13 against the float128
// reference's (tools/reference/fsq_curved_reference, group bench: nested tanh-sinh, Gamma(x*) by
// erf vertical lines at every node, split on the offset curve) at all five depths under the
// sharp-crested bench wave (delta A k^2 = 1.2). Each component within fsq's own estimate (plus the
// reference's) and within 1e-13 of max(|reference|, the natural scale), the study's error measure.
TEST(BenchWaveCForms, FsqAgreesWithTheFloat128ReferenceWithinItsEstimate) {
  namespace study = fsq::bench::study;
  if (!study::kWaveCForms)
    GTEST_SKIP() << "the wave's C rows are not yet in bench_curved_gaussian_h0.1_b3.csv";
  using fsq::bench::Quantity;
  const fsq::bench::Reference ref(std::string(FSQ_SOURCE_DIR) +
                                  "/reference_data/bench_curved_gaussian_h0.1_b3.csv");
  double worst = 0;
  for (double d : study::kDepths) {
    const auto x = study::point("wave", d);
    const fsq::Scene scene =
        fsq::parse_scene(study::scene_json({x}, {"gradp:C", "divu:C"}, 1e-13, "wave"));
    const fsq::PointResult r = fsq::Oracle(scene).evaluate(x);
    for (Quantity q : {Quantity::gradp_C, Quantity::divu_C}) {
      double estimate = 0;
      const auto v = study::fsq_value(r, q, &estimate);
      const auto reference = ref.at(x, q);
      const fsq::bench::Problem p = study::curved_problem(q, "wave", d);
      const double scale =
          std::max(p.scale(), std::max(std::abs(reference[0]), std::abs(reference[1])));
      for (int c = 0; c < p.components(); ++c) {
        const double err = std::abs(v[std::size_t(c)] - reference[std::size_t(c)]);
        EXPECT_LE(err, estimate + 1e-20)
            << "d/h " << d << " " << fsq::bench::quantity_name(q) << " component " << c;
        EXPECT_LE(err, 1e-13 * scale)
            << "d/h " << d << " " << fsq::bench::quantity_name(q) << " component " << c;
        worst = std::max(worst, err / scale);
      }
    }
  }
  std::printf("wave C forms: worst |fsq - reference| / scale = %.3g\n", worst);
}

// The wave's C-form baselines (their Gamma(x*) fsq's support_moments, study::wave_gamma_star)
// against the float128 reference, through Gauss-Kronrod on vertical strips: their
// strips are not split on the offset curve, where Gamma(x*) is not smooth: asked 1e-6,
// Gauss-Kronrod stops ~3e-11 from the reference at d/h 1; checked at 1e-9 of the natural scale. A
// wrong provider (Gamma(x*) = 1 or at the wrong point) is off by 1e-2 or more.
TEST(BenchWaveCForms, BaselinesWithFsqGammaStarGiveTheFloat128Reference) {
  namespace study = fsq::bench::study;
  if (!study::kWaveCForms)
    GTEST_SKIP() << "the wave's C rows are not yet in bench_curved_gaussian_h0.1_b3.csv";
  using fsq::bench::Quantity;
  const fsq::bench::Reference ref(std::string(FSQ_SOURCE_DIR) +
                                  "/reference_data/bench_curved_gaussian_h0.1_b3.csv");
  for (double d : {1.0})
    for (Quantity q : {Quantity::gradp_C, Quantity::divu_C}) {
      const fsq::bench::Problem p = study::curved_problem(q, "wave", d);
      const auto reference = ref.at(study::point("wave", d), q);
      const auto gk = fsq::bench::boost_gauss_kronrod_method().run(p, 1e-6);
      EXPECT_LE(fsq::bench::true_error(gk.value, reference, p.components(), p.scale()), 1e-9)
          << "d/h " << d << " " << fsq::bench::quantity_name(q);
    }
}

}  // namespace
