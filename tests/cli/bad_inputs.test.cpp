// The catalogue of bad inputs, tests/cli/bad_inputs/ (README there): every NN_name.json, run
// through the real `fsq eval`, must exit with code 1, print nothing on standard output and exactly
// the one line of NN_name.expected on standard error (the message names the field and the problem).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "support/subprocess.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> catalogue() {
  std::vector<fs::path> cases;
  for (const auto& entry :
       fs::directory_iterator(fs::path(FSQ_SOURCE_DIR) / "tests" / "cli" / "bad_inputs"))
    if (entry.path().extension() == ".json") cases.push_back(entry.path());
  std::sort(cases.begin(), cases.end());
  return cases;
}

TEST(BadInputs, CatalogueHasAtLeastThirtyCasesEachWithItsMessage) {
  const auto cases = catalogue();
  EXPECT_GE(cases.size(), 30u);
  for (const auto& c : cases) {
    fs::path expected = c;
    expected.replace_extension(".expected");
    EXPECT_TRUE(fs::exists(expected)) << expected;
  }
}

TEST(BadInputs, EachExitsOneWithItsOneLineMessage) {
  for (const auto& c : catalogue()) {
    fs::path expected_path = c;
    expected_path.replace_extension(".expected");
    const std::string expected = fsq_test::read_text(expected_path);
    const auto r = fsq_test::run_fsq_args({"eval", c.string()}, "bad_input");
    SCOPED_TRACE(c.filename().string());
    EXPECT_TRUE(r.exit.exited) << "killed by signal " << r.exit.code;
    EXPECT_EQ(r.exit.code, 1);
    EXPECT_EQ(r.err, expected);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << "no partial output on bad input";
  }
}

TEST(BadInputs, MissingSceneFileAndBadOptionsExitOne) {
  const auto missing = fsq_test::run_fsq_args({"eval", "/nonexistent/scene.json"}, "bad_input");
  EXPECT_EQ(missing.exit.code, 1);
  EXPECT_EQ(missing.err, "fsq: cannot read scene file '/nonexistent/scene.json'\n");
  const auto option = fsq_test::run_fsq_args({"eval", "--no-such-option", "x.json"}, "bad_input");
  EXPECT_EQ(option.exit.code, 1) << option.err;
  const std::string scene = std::string(FSQ_SOURCE_DIR) + "/scenes/flat_quadratic.json";
  const auto dir =
      fsq_test::run_fsq_args({"eval", scene, "-o", "/nonexistent/out.json"}, "bad_input");
  EXPECT_EQ(dir.exit.code, 1);
  EXPECT_NE(dir.err.find("cannot write '/nonexistent/out.json.tmp'"), std::string::npos) << dir.err;
  EXPECT_TRUE(dir.out.empty());
}

}  // namespace
