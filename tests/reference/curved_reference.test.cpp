// Curved and composite surfaces against the independent float128 reference
// (reference_data/curved_<group>.csv and curved_cases.json, made by tools/reference/
// fsq_curved_reference: Cartesian strips whose fluid intervals come from the exact geometry,
// nested tanh-sinh in 113-bit precision, sharing no code with lib/). Same tolerance and the same
// promise about estimates as the flat surface (reference_compare.hpp). The hard cases are
// groups of that file: a drop and a cavity at 10 distances from the surface (on it, 1e-12
// delta, ..., exactly delta: the support tangent from either side), drops smaller than the
// support, Wendland and cubic spline drops, h from 1e-6 to 1, b from 1 to 8, a square's corner
// and edge, 5 and 355 degree corners, slabs of 0.2 h and thinner than 2 delta, a steep wave.
#include <nlohmann/json.hpp>

#include "support/reference_compare.hpp"

namespace fsq {
namespace {

using reference::Row;

const std::filesystem::path kData = std::filesystem::path(FSQ_SOURCE_DIR) / "reference_data";

/// Every curved_*.csv but the C and D groups (curved_cd_*.csv), whose scenes must ask for those
/// forms and which tests/reference/curved_cd_reference.test.cpp checks.
std::vector<std::string> curved_files() {
  return reference::reference_files(kData, "curved_", "curved_cd_");
}

std::map<std::string, nlohmann::json> surfaces() { return reference::curved_surfaces(kData); }

TEST(CurvedReference, TheFilesAreThere) {
  EXPECT_GE(curved_files().size(), 10u) << "reference_data/curved_*.csv missing";
  EXPECT_GE(surfaces().size(), 15u) << "reference_data/curved_cases.json missing or short";
}

class CurvedReference : public ::testing::TestWithParam<std::string> {};

/// Groups fsq does not meet, skipped with the reason. None: the hardest, b = 8 (radial tails by
/// the upper incomplete gamma), the 5 and 355 degree corners (sides anchored at their end nearer
/// the centre, sector ends as the sides' unit vectors) and h = 1e-6 R (the disc's distance from
/// the exact inputs), meet the tolerance and the promise.
const std::map<std::string, std::string> kKnownGaps = {};

TEST_P(CurvedReference, EveryValueWithinToleranceAndEveryEstimateHonest) {
  if (const auto gap = kKnownGaps.find(GetParam()); gap != kKnownGaps.end())
    GTEST_SKIP() << gap->second;
  const auto rows = reference::read_rows(kData / GetParam());
  ASSERT_GT(rows.size(), 20u) << GetParam();
  const auto cases = surfaces();
  reference::expect_rows_match(rows, GetParam(), [&](const Row& r) {
    const auto it = cases.find(r.case_name);
    if (it == cases.end())
      throw std::runtime_error("case '" + r.case_name + "' not in curved_cases.json");
    return reference::scene_json(r, it->second, nullptr);
  });
}

// The cone decomposition against the FLAT references too: a box of side 100 with its top side on
// y = 0 is the flat surface for every point of those files (delta <= 4); C and D rows left out.
class ConeDecompositionOnFlatReference : public ::testing::TestWithParam<std::string> {};

TEST_P(ConeDecompositionOnFlatReference, EveryValueWithinToleranceAndEveryEstimateHonest) {
  auto rows = reference::read_rows(kData / GetParam());
  std::erase_if(
      rows, [](const Row& r) { return r.quantity.ends_with("_C") || r.quantity.ends_with("_D"); });
  ASSERT_GT(rows.size(), 100u) << GetParam();
  const nlohmann::json box{{"type", "polygon"},
                           {"vertices", {{-50, -100}, {50, -100}, {50, 0}, {-50, 0}}}};
  reference::expect_rows_match(rows, GetParam() + " (as a polygon)", [&](const Row& r) {
    return reference::scene_json(r, box, nullptr);
  });
}

// Group bench of the same generator (reference_data/bench_curved_gaussian_h0.1_b3.csv: the
// work-precision study's drop and sharp-crested wave at d/h in {0, 0.5, 1, 2, 2.99}, linear and
// quadratic fields, surfaces in reference_compare.hpp): every value but the band-integral forms
// (grad p C and D, div u C: disc_inverse_gamma.test.cpp and wave_inverse_gamma.test.cpp), the
// same tolerance and promise. The bench itself checks only six of these quantities.
TEST(BenchCurvedReference, EveryNonNestedValueWithinToleranceAndEveryEstimateHonest) {
  for (const std::string case_name : {"bench_drop", "bench_wave"}) {
    const auto rows = reference::bench_curved_rows(
        case_name, [](const std::string& q) { return !reference::nested_form(q); });
    ASSERT_GT(rows.size(), 150u) << case_name;
    reference::expect_rows_match(rows, case_name, [](const Row& r) {
      return reference::scene_json(r, reference::bench_curved_surface(r.case_name), nullptr);
    });
  }
}

INSTANTIATE_TEST_SUITE_P(AllKernels, ConeDecompositionOnFlatReference,
                         ::testing::ValuesIn(reference::flat_reference_files()),
                         [](const auto& test_info) {
                           return reference::test_name(test_info.param, "flat_");
                         });

INSTANTIATE_TEST_SUITE_P(Groups, CurvedReference, ::testing::ValuesIn(curved_files()),
                         [](const auto& test_info) {
                           return reference::test_name(test_info.param, "curved_");
                         });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CurvedReference);

}  // namespace
}  // namespace fsq
