// `fsq bench --quick --json` (issue 6): the documented JSON shape, every error finite, and fsq's
// own true errors (against the float128 references reference_data/bench_gaussian_h1_b3.csv and,
// for the drop and wave rows, bench_curved_gaussian_h0.1_b3.csv) at most 1e-13 for every
// geometry, quantity and depth d/h in {0, 0.5, 1, 2, 2.99}. The error is
// max |value - ref| / max(|ref|, natural scale): 1e-13 is the study's goal for fsq (and the
// flat oracle's tolerance in tests/flat_reference.test.cpp). No time is checked, only that the
// times are positive numbers.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <sys/wait.h>

namespace {

TEST(BenchCli, QuickJsonHasTheDocumentedShapeAndFsqIsWithin1e13) {
  const std::string cmd = std::string(FSQ_BINARY) + " bench --quick --json --reference " + FSQ_SOURCE_DIR +
                          "/reference_data/bench_gaussian_h1_b3.csv 2>/dev/null";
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
  const std::set<std::string> quantities = {"Gamma", "gradGamma", "gradp_B", "gradp_C", "divu_full", "divu_C"};
  const std::set<std::string> c_forms = {"gradp_C", "divu_C"};  // flat and drop (fsq has none on waves)
  const std::set<std::string> geometries = {"flat", "drop", "wave"};
  const std::set<double> depths = {0.0, 0.5, 1.0, 2.0, 2.99};
  for (const auto& r : j["rows"]) {
    for (const char* key : {"method", "quantity", "geometry", "d_over_h", "error", "seconds_per_eval"})
      ASSERT_TRUE(r.contains(key)) << key << " missing in " << r.dump();
    const std::string m = r["method"], q = r["quantity"], g = r["geometry"];
    const double d = r["d_over_h"], error = r["error"], secs = r["seconds_per_eval"];
    methods.insert(m);
    EXPECT_TRUE(geometries.count(g)) << g;
    EXPECT_TRUE(g != "wave" || !c_forms.count(q)) << r.dump();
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
  const std::size_t wave_quantities = quantities.size() - c_forms.size();
  EXPECT_EQ(fsq_cells.size(), (2 * quantities.size() + wave_quantities) * depths.size())
      << "fsq at every geometry, quantity and depth";
  for (const char* m : {"fsq", "hcubature_box", "hcubature_split", "hcubature_split_nested", "gsl_cquad",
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
  const std::string cmd = std::string(FSQ_BINARY) + " bench --quick --methods nope --reference " + FSQ_SOURCE_DIR +
                          "/reference_data/bench_gaussian_h1_b3.csv 2>/dev/null >/dev/null";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 1);
}

}  // namespace
