// Long runs of `fsq eval`: the output is streamed point by point in exactly the JSON
// that one dump of the whole document gives, its peak memory does not grow with the number of
// points, `-o FILE` replaces FILE only when the run is complete (an interrupted run leaves no
// half-written file), and a tolerance that cannot be reached exits 2 saying what was reached.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "fsq/numerics/format.hpp"
#include "fsq/oracle/scene.hpp"
#include "support/subprocess.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string temp(const std::string& name) { return fsq_test::temp_path(name); }

std::string write_scene(const std::string& name, const json& scene) {
  const std::string path = temp(name);
  std::ofstream(path) << scene.dump();
  return path;
}

json sweep_scene(long long n, const json& quantities) {
  return {{"kernel", {{"type", "gaussian"}, {"h", 0.05}, {"b", 3}}},
          {"sweep", {{"x", 0.0}, {"y", {-0.2, 0.0}}, {"n", n}}},
          {"quantities", quantities}};
}

// The run-dependent timings of the summary, removed to compare two runs.
json without_timings(json j) {
  j["summary"].erase("seconds");
  j["summary"].erase("setup_seconds");
  return j;
}

TEST(LongRuns, SweepIsMadePointByPointAndEndsExactlyAtItsEnds) {
  // (y1 - y0) (n - 1) / (n - 1) rounds to 0.2 + 2^-55 for y = [-0.2, 0], n = 10^5: a last point
  // made that way would lie 2.8e-17 above the surface, and the scene would be refused. Nothing is
  // stored per point.
  const fsq::Scene s = fsq::parse_scene(sweep_scene(100'000, {"Gamma"}));
  EXPECT_TRUE(s.points.empty());
  ASSERT_EQ(s.point_count(), 100'000u);
  EXPECT_EQ(s.point(0)[1], -0.2);
  EXPECT_EQ(s.point(99'999)[1], 0.0);
  EXPECT_EQ(s.point(50'000)[1], -0.2 + 0.2 * 50'000.0 / 99'999.0);  // y0 + (y1 - y0) i / (n - 1)
  for (std::size_t i = 0; i < s.point_count(); ++i) ASSERT_LE(s.point(i)[1], 0.0) << i;
}

TEST(LongRuns, StreamedOutputIsExactlyTheDumpOfTheWholeDocument) {
  // The streamed text must be json.dump(1) of {"points": [...], "summary": {...}}, byte for byte
  // (nlohmann prints doubles to round trip exactly).
  for (const char* name : {"flat_quadratic.json", "flat_sweep_wendland.json"}) {
    const auto r =
        fsq_test::run_fsq_args({"eval", std::string(FSQ_SOURCE_DIR) + "/scenes/" + name}, "stream");
    ASSERT_TRUE(r.exit.code == 0 || r.exit.code == 2) << name << ": " << r.err;  // 2: printed too
    EXPECT_EQ(r.out, json::parse(r.out).dump(1) + "\n") << name;
  }
}

TEST(LongRuns, OutputFileHoldsWhatStandardOutputWouldAndNoTemporaryIsLeft) {
  const std::string scene = std::string(FSQ_SOURCE_DIR) + "/scenes/flat_quadratic.json";
  const std::string file = temp("fsq_output.json");
  fs::remove(file);
  const auto to_stdout = fsq_test::run_fsq_args({"eval", scene}, "stdout");
  const auto to_file = fsq_test::run_fsq_args({"eval", scene, "-o", file}, "file");
  ASSERT_EQ(to_file.exit.code, 0) << to_file.err;
  EXPECT_TRUE(to_file.out.empty());
  EXPECT_EQ(without_timings(json::parse(fsq_test::read_text(file))),
            without_timings(json::parse(to_stdout.out)));
  EXPECT_FALSE(fs::exists(file + ".tmp"));
}

TEST(LongRuns, InterruptedRunLeavesThePreviousFileAndNoTemporary) {
  // 10^7 points of every quantity would take hours: the run is interrupted once the temporary
  // holds output, and must exit 130 with FILE untouched and FILE.tmp removed.
  const std::string scene =
      write_scene("fsq_interrupt.json", sweep_scene(10'000'000, {"Gamma", "gradp"}));
  const std::string file = temp("fsq_interrupted.json"), tmp = file + ".tmp";
  std::ofstream(file) << "previous\n";
  fs::remove(tmp);
  const pid_t pid = fsq_test::spawn_fsq({"eval", scene, "-o", file}, temp("interrupt.out"),
                                        temp("interrupt.err"));
  ASSERT_GT(pid, 0);
  // wait (a bounded poll, not a timing assertion) until points are being written
  for (int i = 0; i < 6000 && !(fs::exists(tmp) && fs::file_size(tmp) > 1000); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_TRUE(fs::exists(tmp)) << "no temporary after 60 s";
  kill(pid, SIGINT);
  const auto e = fsq_test::wait_fsq(pid);
  EXPECT_TRUE(e.exited);
  EXPECT_EQ(e.code, 130);
  EXPECT_FALSE(fs::exists(tmp));
  EXPECT_EQ(fsq_test::read_text(file), "previous\n");
}

TEST(LongRuns, PeakMemoryDoesNotGrowWithTheNumberOfPoints) {
  // The points are made one at a time and nothing is kept per point: the two peaks may differ
  // only by allocator noise, allowed 4 MiB (under 50 bytes a point; holding every point's result
  // and JSON to the end would take kilobytes a point).
  // AddressSanitizer quarantines freed memory (256 MiB by default), which would count every
  // allocation ever made: the quarantine is turned off for the child.
  const std::vector<std::string> env{"ASAN_OPTIONS=quarantine_size_mb=0:detect_leaks=1"};
  long rss[2] = {0, 0};
  const long long n[2] = {10'000, 100'000};
  for (int k = 0; k < 2; ++k) {
    const std::string scene =
        write_scene("fsq_memory.json", sweep_scene(n[k], {"Gamma", "gradGamma"}));
    const auto r =
        fsq_test::run_fsq_args({"eval", scene, "-o", temp("fsq_memory_out.json")}, "memory", env);
    ASSERT_EQ(r.exit.code, 0) << r.err;
    rss[k] = r.exit.max_rss_kb;
  }
  std::printf("peak RSS: %ld KiB for 10^4 points, %ld KiB for 10^5\n", rss[0], rss[1]);
  EXPECT_LT(rss[1] - rss[0], 4 * 1024);
}

TEST(LongRuns, UnreachableToleranceExitsTwoAndSaysWhatWasReached) {
  // Numbers never silently degrade: 1e-15 is below the round-off floor of the C form's estimate
  // (docs/accuracy.md). fsq still writes every value with its estimate, and says on one line
  // which tolerance was asked and which worst estimate was reached: the one in the summary.
  const json scene = {{"kernel", {{"type", "gaussian"}, {"h", 0.05}}},
                      {"points", {{0, -0.05}, {0.01, -0.02}}},
                      {"p", "-y*(1 + x + y)"},
                      {"quantities", {"gradp:C"}},
                      {"tolerance", 1e-15}};
  const std::string file = temp("fsq_not_reached.json");
  const auto r =
      fsq_test::run_fsq_args({"eval", write_scene("fsq_tol.json", scene), "-o", file}, "tol");
  EXPECT_EQ(r.exit.code, 2) << r.err;
  const json out = json::parse(fsq_test::read_text(file));  // the values reached are kept
  const double worst = out["summary"]["worst_relative_error_estimate"].get<double>();
  EXPECT_GT(worst, 1e-15);
  EXPECT_EQ(r.err,
            "fsq eval: requested tolerance 1e-15 not reached: worst relative error estimate " +
                fsq::format_number("%.3g", worst) + "\n");
}

TEST(LongRuns, ValuesThatOverflowAreNotReachedNeverSilentlyAccepted) {
  // p = x^19 at x = 1e17 overflows double (1e323): the value is not finite, so the tolerance is
  // not reached (exit 2), whatever its error estimate says.
  const json scene = {{"kernel", {{"type", "gaussian"}, {"h", 0.05}}},
                      {"points", {{1e17, -0.05}}},
                      {"p", "x^19"},
                      {"quantities", {"p"}}};
  const auto r =
      fsq_test::run_fsq_args({"eval", write_scene("fsq_overflow.json", scene)}, "overflow");
  EXPECT_EQ(r.exit.code, 2) << r.err;
  EXPECT_NE(r.err.find("not reached"), std::string::npos) << r.err;
}

}  // namespace
