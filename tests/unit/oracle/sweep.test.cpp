// Parallel sweeps (lib/fsq/oracle/sweep.hpp): the results of evaluate_points are bit-for-bit
// those of a serial loop, whatever the number of OpenMP threads. Compared: every double of
// every result (values and estimates), as raw bits, for 1 and 2 threads and against
// Oracle::evaluate point by point. No time is measured.
#include "fsq/oracle/sweep.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>

#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"

namespace fsq {
namespace {

/// Every number of a result, in a fixed order.
std::vector<double> numbers(const PointResult& r) {
  std::vector<double> v{r.x[0], r.x[1], r.worst_relative, double(r.evaluations),
                        r.converged ? 1.0 : 0.0};
  auto scalar = [&](const ScalarEstimate& e) { v.insert(v.end(), {e.value, e.error}); };
  auto vector = [&](const VectorEstimate& e) {
    v.insert(v.end(), {e.value[0], e.value[1], e.error});
  };
  if (r.gamma) scalar(*r.gamma);
  if (r.p_mean) scalar(*r.p_mean);
  if (r.grad_gamma) vector(*r.grad_gamma);
  if (r.grad_gamma_surface) vector(*r.grad_gamma_surface);
  for (const auto& [f, e] : r.gradp) vector(e);
  for (const auto& [f, e] : r.divu) scalar(e);
  return v;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Bit-identity of one computation run three ways (a determinism check, not accuracy evidence).
TEST(Sweep, OneAndTwoThreadsAndASerialLoopBitIdentity) {
  // every quantity (C and D included: they read the shared Gamma(x*) table), 203 points through
  // the layer and below it, and off the axis
  const Scene scene =
      parse_scene(nlohmann::json{{"kernel", {{"type", "gaussian"}, {"h", 0.05}, {"b", 3}}},
                                 {"sweep", {{"x", 0.013}, {"y", {0.0, -0.2}}, {"n", 203}}},
                                 {"p", "-y*(1 + x + y)"},
                                 {"u", {"x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"}}});
  const Oracle oracle(scene);
  const auto points = scene.all_points();
  ASSERT_EQ(points.size(), 203u);
  const auto one = evaluate_points(oracle, points, 1);
  const auto two = evaluate_points(oracle, points, 2);
  ASSERT_EQ(one.size(), points.size());
  ASSERT_EQ(two.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto serial = numbers(oracle.evaluate(points[i]));
    EXPECT_GT(serial.size(), 20u);
    EXPECT_TRUE(same_bits(numbers(one[i]), serial)) << "point " << i << " (1 thread)";
    EXPECT_TRUE(same_bits(numbers(two[i]), serial)) << "point " << i << " (2 threads)";
  }
}

// An exception in a worker thread reaches the caller: a point above the flat surface (a negative
// depth, which the scene's own points are checked against) among points in the fluid.
TEST(Sweep, AnExceptionOfOnePointReachesTheCaller) {
  const Scene scene = parse_scene(
      nlohmann::json{{"kernel", {{"type", "wendland_c2"}, {"h", 1}}}, {"points", {{0, -1}}}});
  const Oracle oracle(scene);
  std::vector<std::array<double, 2>> points(64, {0.0, -0.5});
  points[37] = {0.0, 0.5};
  EXPECT_THROW(evaluate_points(oracle, points, 2), std::invalid_argument);
}

TEST(Sweep, AnEmptyListGivesAnEmptyResult) {
  const Scene scene = parse_scene(
      nlohmann::json{{"kernel", {{"type", "wendland_c2"}, {"h", 1}}}, {"points", {{0, 0}}}});
  const Oracle oracle(scene);
  EXPECT_TRUE(evaluate_points(oracle, {}, 2).empty());
}

}  // namespace
}  // namespace fsq
