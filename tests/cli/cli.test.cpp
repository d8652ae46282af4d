// The command-line contract of `fsq eval` (docs/cli.md): JSON output of the documented
// shape, exit code 0 ok / 1 bad input (one line naming the field) / 2 accuracy not reached.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

struct CliRun {
  int code;
  std::string out, err;
};

CliRun run_fsq(const std::string& scene_text) {
  // one file name per process and call: ctest runs the tests of this file in parallel processes
  static int calls = 0;
  const std::string stem =
      ::testing::TempDir() + "/fsq_cli_" + std::to_string(getpid()) + "_" + std::to_string(calls++);
  const std::string scene = stem + "_scene.json", err = stem + "_err.txt";
  std::ofstream(scene) << scene_text;
  const std::string cmd = std::string(FSQ_BINARY) + " eval " + scene + " 2>" + err;
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe) != nullptr) out += buf.data();
  const int status = pclose(pipe);
  std::ifstream e(err);
  std::string err_text((std::istreambuf_iterator<char>(e)), {});
  std::remove(scene.c_str());
  std::remove(err.c_str());
  return {WEXITSTATUS(status), out, err_text};
}

const char* kGood = R"js({"kernel": {"type": "gaussian", "h": 0.05, "b": 3},
  "points": [[0, 0], [0.01, -0.05]], "p": "-y*(1 + x + y)",
  "quantities": ["Gamma", "gradGamma", "gradp:std,B,C", "divu:full"]})js";

// Two flat scenes where one absolute bound of the Gamma(x*) table over all depths would put the C
// and D estimates at 1e-13 - 1e-11: b = 4 near the surface with a cubic p, and b = 6 at depth
// 0.98 delta, where 1 - Gamma(x*) is ~1e-15. Every quantity, the default tolerance 1e-13.
TEST(Cli, FlatCAndDScenesReachTheDefaultTolerance) {
  const char* scenes[] = {
      R"js({"kernel": {"type": "gaussian", "h": 0.1, "b": 4}, "points": [[0.2, -0.07]],
        "p": "x^3 - y^3 + x*y^2", "u": ["x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"]})js",
      R"js({"kernel": {"type": "gaussian", "h": 0.01, "b": 6}, "points": [[0, -0.059]],
        "p": "-y*(1 + x + y)", "u": ["x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"]})js"};
  for (const char* scene : scenes) {
    const CliRun r = run_fsq(scene);
    EXPECT_EQ(r.code, 0) << r.err << scene;
    const auto j = nlohmann::json::parse(r.out);
    const auto& p = j["points"][0];
    for (const char* f : {"C", "D"})
      EXPECT_LT(p["gradp"][f]["error"].get<double>(), 1e-14) << f << scene;
    EXPECT_LT(p["divu"]["C"]["error"].get<double>(), 1e-14) << scene;
  }
}

TEST(Cli, PrintsTheDocumentedJsonShape) {
  const CliRun r = run_fsq(kGood);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["points"].size(), 2u);
  const auto& p = j["points"][0];
  EXPECT_EQ(p["x"][1].get<double>(), 0.0);
  // Gamma = 1/2 on the surface (claim 1) to (8 + 4 b^2) eps (see flat_surface_oracle.test.cpp)
  EXPECT_NEAR(p["Gamma"]["value"].get<double>(), 0.5, 44 * 2.3e-16);
  EXPECT_TRUE(p["gradGamma"]["value"].is_array());
  EXPECT_TRUE(p["gradGamma_surface"]["error"].is_number());
  EXPECT_EQ(p["gradp"]["exact"][1].get<double>(), -1.0);
  for (const char* f : {"std", "B", "C"}) EXPECT_TRUE(p["gradp"].contains(f)) << f;
  EXPECT_FALSE(p["gradp"].contains("S")) << "only the requested forms are computed";
  EXPECT_TRUE(p["divu"].contains("full"));
  EXPECT_FALSE(p.contains("p")) << "<p> was not requested";
}

TEST(Cli, BadInputIsOneLineNamingTheFieldAndExitCodeOne) {
  const std::pair<const char*, const char*> cases[] = {
      {"{not json", "malformed JSON"},
      {R"js({"kernel": {"type": "quintic", "h": 1}, "points": [[0,0]]})js", "kernel.type"},
      {R"js({"kernel": {"type": "gaussian", "h": -1}, "points": [[0,0]]})js", "kernel.h"},
      {R"js({"kernel": {"type": "gaussian", "h": 1, "b": 0}, "points": [[0,0]]})js", "kernel.b"},
      {R"js({"kernel": {"type": "gaussian", "h": 1, "b": 40}, "points": [[0,0]]})js",
       "kernel.b: b = 40 is outside [1, 10]"},
      {R"js({"kernel": {"type": "gaussian", "h": 1}, "points": [[0, 0.1]]})js", "points[0]"},
      {R"js({"kernel": {"type": "gaussian", "h": 1}, "points": [[0, 0]], "p": "-y*(1 + x"})js",
       "column 10"},
      {R"js({"kernel": {"type": "gaussian", "h": 1}, "points": [[0, 0]], "quantities": ["curl"]})js",
       "quantities[0]"},
      {R"js({"kernel": {"type": "gaussian", "h": 1}, "points": [[0, 0]], "quantities": ["gradp:Q"]})js",
       "unknown form 'Q'"},
      {R"js({"kernel": {"type": "gaussian", "h": 1}, "surface": {"type": "torus"}, "points": [[0, 0]]})js",
       "surface.type"},
      {R"js({"kernel": {"type": "gaussian", "h": 1}, "points": [[0, 0]], "tolerance": 1e-18})js",
       "what can be reached"},
      {R"js({"kernel": {"type": "gaussian", "h": 1}, "points": []})js", "points"},
      {R"js({"kernel": {"type": "gaussian", "h": 1}, "points": [[0, "a"]]})js", "points[0][1]"},
      {R"js({"kernel": {"type": "wendland_c2", "h": 1, "b": 3}, "points": [[0, 0]]})js",
       "kernel.b"},
  };
  for (const auto& [scene, needle] : cases) {
    const CliRun r = run_fsq(scene);
    EXPECT_EQ(r.code, 1) << scene;
    EXPECT_NE(r.err.find(needle), std::string::npos)
        << "stderr '" << r.err << "' lacks '" << needle << "'";
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << "no partial output on bad input";
  }
}

TEST(Cli, ToleranceThatCannotBeMetExitsTwoAndSaysWhatWasReached) {
  // 1e-15 relative to max(|value|, scale) is below the round-off floor of the C form's estimate.
  const CliRun r = run_fsq(R"js({"kernel": {"type": "gaussian", "h": 0.05}, "points": [[0, -0.05]],
    "p": "-y*(1 + x + y)", "quantities": ["gradp:C"], "tolerance": 1e-15})js");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("not reached"), std::string::npos) << r.err;
  EXPECT_FALSE(r.out.empty()) << "the values reached are still printed";
}

}  // namespace
