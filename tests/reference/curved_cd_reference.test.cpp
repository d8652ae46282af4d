// The C and D forms (gradp_C, gradp_D, eqs. 39, 44; divu_C, eq. 43: 1/Gamma(x*) at every node)
// off the flat surface against the independent float128 reference: the files
// reference_data/curved_cd_<group>.csv of tools/reference/fsq_curved_reference (groups cd_*:
// vertical strips and nested tanh-sinh in float128; Gamma(x*) by erf vertical lines in a polygon,
// from Chebyshev series of the radial integral in a drop; CURVED_SPEC.md) at a 90 and a 270 degree
// corner, in a slab thinner than delta, in drops smaller than the support and one of 1000 delta;
// and the C-form rows of bench_curved_gaussian_h0.1_b3.csv (a drop and a wave), whose gradp_D no
// other test compares. Same tolerance and the same promise about estimates as every reference
// file (reference_compare.hpp). Every row of a cd file is checked: the C and D rows, and the
// others (Gamma, gradGamma, p, the std, B, S forms), each set with the worst ratios printed.
#include <algorithm>
#include <iterator>
#include <nlohmann/json.hpp>

#include "support/reference_compare.hpp"

namespace fsq {
namespace {

using reference::Row;

const std::filesystem::path kData = std::filesystem::path(FSQ_SOURCE_DIR) / "reference_data";

std::vector<std::string> cd_files() { return reference::reference_files(kData, "curved_cd_"); }

std::map<std::string, nlohmann::json> surfaces() { return reference::curved_surfaces(kData); }

bool is_c_form(const Row& r) {
  return r.quantity == "gradp_C" || r.quantity == "gradp_D" || r.quantity == "divu_C";
}

/// A polygon, a disc with R < delta or a wave scene leaves the C and D forms out unless asked.
const nlohmann::json kCForms = nlohmann::json::array({"gradp:C,D", "divu:C"});

TEST(CurvedCdReference, TheFilesAreThere) {
  EXPECT_GE(cd_files().size(), 5u) << "reference_data/curved_cd_*.csv missing";
}

class CurvedCdReference : public ::testing::TestWithParam<std::string> {};

/// Rows fsq does not meet, skipped with the reason (none).
const std::map<std::string, std::string> kKnownGaps = {};

TEST_P(CurvedCdReference, EveryValueWithinToleranceAndEveryEstimateHonest) {
  if (const auto gap = kKnownGaps.find(GetParam()); gap != kKnownGaps.end())
    GTEST_SKIP() << gap->second;
  const auto rows = reference::read_rows(kData / GetParam());
  ASSERT_GT(rows.size(), 20u) << GetParam();
  const auto cases = surfaces();
  auto surface = [&](const Row& r) {
    const auto it = cases.find(r.case_name);
    if (it == cases.end())
      throw std::runtime_error("case '" + r.case_name + "' not in curved_cases.json");
    return it->second;
  };
  // the C and D rows asked for alone (the slow part), the others with the default quantities
  std::vector<Row> c_rows, other;
  std::partition_copy(rows.begin(), rows.end(), std::back_inserter(c_rows),
                      std::back_inserter(other), is_c_form);
  EXPECT_GT(c_rows.size(), 0u) << GetParam() << ": no C rows";
  reference::expect_rows_match(c_rows, GetParam() + " (C, D)", [&](const Row& r) {
    return reference::scene_json(r, surface(r), kCForms);
  });
  reference::expect_rows_match(other, GetParam() + " (the other forms)", [&](const Row& r) {
    return reference::scene_json(r, surface(r), nullptr);
  });
}

INSTANTIATE_TEST_SUITE_P(Groups, CurvedCdReference, ::testing::ValuesIn(cd_files()),
                         [](const auto& test_info) {
                           return reference::test_name(test_info.param, "curved_cd_");
                         });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CurvedCdReference);

// The bench file's C rows (group bench of the same generator: the drop R = 1 by its depth table,
// the wave delta A k^2 = 1.2 by erf vertical lines, five depths each). tests/paper/bench.test.cpp
// checks the wave's gradp_C and divu_C against its own measure; gradp_D is checked only here.
TEST(CurvedCdReference, BenchDropAndWaveCAndDRows) {
  auto rows = reference::read_rows(kData / "bench_curved_gaussian_h0.1_b3.csv");
  std::erase_if(rows, [](const Row& r) { return !is_c_form(r); });
  ASSERT_EQ(rows.size(), 2u * 5u * 2u * 5u)
      << "two cases, five points, two field sets, five values";
  const auto cases = surfaces();
  for (const std::string name : {"bench_drop", "bench_wave"}) {
    std::vector<Row> mine;
    std::copy_if(rows.begin(), rows.end(), std::back_inserter(mine),
                 [&](const Row& r) { return r.case_name == name; });
    ASSERT_EQ(mine.size(), 50u) << name;
    reference::expect_rows_match(
        mine, "bench_curved_gaussian_h0.1_b3.csv " + name,
        [&](const Row& r) { return reference::scene_json(r, cases.at(r.case_name), kCForms); });
  }
}

}  // namespace
}  // namespace fsq
