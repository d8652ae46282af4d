// The flat-surface oracle against the independent float128 reference (reference_data/flat_*.csv,
// made by tools/reference: Cartesian strips, nested tanh-sinh in 113-bit precision). Tolerances:
// reference_compare.hpp.
#include "support/reference_compare.hpp"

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

// The case list sharp_cd (tools/reference/SPEC.md): the Gaussian with b = 4 near the surface
// with a cubic p and b = 6 at depth 0.98 delta, where one absolute bound of the Gamma(x*) table
// over all depths would put the C and D estimates at 100-1000x their true errors: they must stay
// within 100x wherever the true error is above 1e-16 of the scale.
TEST(FlatReferenceSharpness, SharpCdCasesWithin100xOfTheirTrueErrors) {
  const auto path = std::filesystem::path(FSQ_SOURCE_DIR) / "reference_data" / "flat_sharp_cd.csv";
  const auto rows = reference::read_rows(path);
  ASSERT_GT(rows.size(), 100u) << path;
  reference::expect_rows_match(
      rows, "flat_sharp_cd.csv (sharpness)",
      [](const Row& r) {
        return reference::scene_json(r, {{"type", "flat"}}, nullptr);
      },
      100.0);
}

INSTANTIATE_TEST_SUITE_P(AllKernels, FlatReference,
                         ::testing::ValuesIn(reference::flat_reference_files()),
                         [](const auto& test_info) {
                           return reference::test_name(test_info.param, "flat_");
                         });

}  // namespace
}  // namespace fsq
