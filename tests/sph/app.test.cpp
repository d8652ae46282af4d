// The fsq-sph program itself (FSQ_BINARY is fsq-sph here): a run that ends draws the progress
// bar to 100 % and writes the series and the snapshots; --quiet silences the bar; a run that
// blows up stops with exit code 3 and the reason, and still writes its last snapshot.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/subprocess.hpp"

namespace {

using nlohmann::json;

/// scenes/sph/NAME with the fields of patch replaced, written to the test's temporary folder.
std::string scene_copy(const std::string& name, const json& patch, const std::string& tag) {
  std::ifstream in(std::string(FSQ_SOURCE_DIR) + "/scenes/sph/" + name);
  json j = json::parse(in, nullptr, true, true);
  j.merge_patch(patch);
  const std::string path = fsq_test::temp_path(tag + ".json");
  std::ofstream(path) << j.dump(1);
  return path;
}

TEST(App, RunDrawsTheProgressBarAndWritesItsOutput) {
  const std::string out = fsq_test::temp_path("hydro_out");
  // Delta x = 0.1 of the 1 x 1 m tank: 100 particles, 0.05 s.
  const std::string sc =
      scene_copy("hydrostatic.json", {{"dx", 0.1}, {"time", {{"end", 0.05}}}}, "hydro");
  const auto r = fsq_test::run_fsq_args({sc, "--out", out}, "hydro");
  ASSERT_TRUE(r.exit.exited);
  EXPECT_EQ(r.exit.code, 0) << r.err;
  EXPECT_NE(r.err.find("100.0%"), std::string::npos) << r.err;  // the bar's last state
  EXPECT_NE(r.err.find("[=============================="), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("fsq-sph: done"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/series.csv"));
  EXPECT_TRUE(std::filesystem::exists(out + "/snapshot_0000.vtp"));
  EXPECT_TRUE(std::filesystem::exists(out + "/snapshot_0000.csv"));

  const auto quiet = fsq_test::run_fsq_args({sc, "--out", out, "--quiet"}, "hydro_quiet");
  EXPECT_EQ(quiet.exit.code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find('%'), std::string::npos) << quiet.err;
}

// (B,S) on the unjittered drop without viscosity, Delta x = 0.1: the density leaves 0.5..1.5 rho0
// near t = 0.0076 s (measured: particle 219, rho/rho0 = 0.4926 at t = 0.00757 s).
TEST(App, BlowUpStopsWithExitCodeThreeAndTheReason) {
  const std::string out = fsq_test::temp_path("drop_out");
  const std::string sc = scene_copy(
      "elliptical_drop.json",
      {{"dx", 0.1},
       {"formulation", "B,S"},
       {"viscosity", {{"alpha", 0.0}}},
       {"output", {{"snapshot_every", 1.0}}}},  // snapshots: the first and the one at the stop
      "drop");
  const auto r = fsq_test::run_fsq_args({sc, "--out", out, "--quiet"}, "drop");
  ASSERT_TRUE(r.exit.exited);
  EXPECT_EQ(r.exit.code, 3) << r.err;
  EXPECT_NE(r.err.find("fsq-sph: run stopped: density blow-up: particle"), std::string::npos)
      << r.err;
  EXPECT_TRUE(std::filesystem::exists(out + "/series.csv"));
  int snapshots = 0;
  for (const auto& e : std::filesystem::directory_iterator(out))
    snapshots += e.path().extension() == ".vtp";
  EXPECT_EQ(snapshots, 2);
}

}  // namespace
