// The flat-surface oracle against the independent float128 reference (reference_data/flat_*.csv,
// made by tests/reference: Cartesian strips, nested tanh-sinh in 113-bit precision). Tolerances:
// reference_compare.hpp.
#include "reference_compare.hpp"

namespace fsq {
namespace {

using reference::Row;

class FlatReference : public ::testing::TestWithParam<std::string> {};

TEST_P(FlatReference, EveryValueWithinToleranceAndEveryEstimateHonest) {
  const auto path = std::filesystem::path(FSQ_SOURCE_DIR) / "reference_data" / GetParam();
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  const auto rows = reference::read_rows(path);
  ASSERT_GT(rows.size(), 100u) << "reference file too small: " << path;
  reference::expect_rows_match(rows, GetParam(), [](const Row& r) {
    return reference::scene_json(r, {{"type", "flat"}}, nullptr);
  });
}

INSTANTIATE_TEST_SUITE_P(AllKernels, FlatReference,
                         ::testing::Values("flat_gaussian_h1_b2.csv", "flat_gaussian_h1_b3.csv",
                                           "flat_gaussian_h1_b4.csv", "flat_gaussian_h0.05_b3.csv",
                                           "flat_wendland_c2_h1.csv", "flat_cubic_spline_h1.csv"),
                         [](const auto& test_info) {
                           std::string n = test_info.param.substr(5, test_info.param.size() - 9);
                           for (char& ch : n)
                             if (ch == '.') ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace fsq
