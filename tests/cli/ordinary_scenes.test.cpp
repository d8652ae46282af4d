// The catalogue of ordinary scenes (scenes/ordinary/: tanks 10 h to 1e5 h long, corners of 5 to
// 355 degrees at h from 1e-4 to 1, drops and cavities of radius delta/6 to 1e4 delta far from
// the origin, waves of 0.01 to 6 wavelengths across the support, Gaussian b from 1.5 to 10,
// Wendland C2 and the cubic spline, every form, C and D included) run as a user runs them: `fsq
// eval` at the default tolerance, which must end with exit 0 (every estimate within 1e-13 of its
// value's scale). The values' truth is checked elsewhere (the reference files); this checks
// that the estimates on scenes of real size and place are sharp enough to pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/subprocess.hpp"

namespace {

const std::filesystem::path kCatalogue =
    std::filesystem::path(FSQ_SOURCE_DIR) / "scenes" / "ordinary";

std::vector<std::string> catalogue() {
  std::vector<std::string> names;
  if (std::filesystem::exists(kCatalogue))
    for (const auto& e : std::filesystem::directory_iterator(kCatalogue))
      if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(OrdinaryScenes, TheCatalogueIsThere) { EXPECT_GE(catalogue().size(), 60u) << kCatalogue; }

class OrdinaryScene : public ::testing::TestWithParam<std::string> {};

TEST_P(OrdinaryScene, PassesAtTheDefaultTolerance) {
  const std::string file = (kCatalogue / (GetParam() + ".json")).string();
  const fsq_test::Run r = fsq_test::run_fsq_args({"eval", file}, "ordinary_" + GetParam());
  ASSERT_TRUE(r.exit.exited) << GetParam() << ": " << r.err;
  EXPECT_EQ(r.exit.code, 0) << GetParam() << ": " << r.err;
  if (r.exit.code != 0) return;
  const auto out = nlohmann::json::parse(r.out);
  const auto& summary = out.at("summary");
  EXPECT_LE(summary.at("worst_relative_error_estimate").get<double>(),
            summary.at("tolerance").get<double>());
  std::printf("%s: worst relative estimate %.3g in %.2f s\n", GetParam().c_str(),
              summary.at("worst_relative_error_estimate").get<double>(),
              summary.at("seconds").get<double>());
}

INSTANTIATE_TEST_SUITE_P(Catalogue, OrdinaryScene, ::testing::ValuesIn(catalogue()),
                         [](const ::testing::TestParamInfo<std::string>& scene) {
                           std::string n = scene.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
