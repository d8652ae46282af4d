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
                         ::testing::ValuesIn(reference::flat_reference_files()),
                         [](const auto& test_info) {
                           return reference::test_name(test_info.param, "flat_");
                         });

}  // namespace
}  // namespace fsq
