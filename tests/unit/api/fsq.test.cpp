// The public interface of fsq/fsq.hpp: a batch's columns against the closed forms of the flat
// surface and against the oracle point by point, its messages against the command line's bad-input
// catalogue, and its bits against the thread count.
#include "fsq/fsq.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "fsq/oracle/oracle.hpp"

namespace {

using Points = std::vector<std::array<double, 2>>;

/// The message `fsq eval` prints for a catalogued bad scene, without the program's "fsq: ".
std::string catalogue_message(const std::string& name) {
  std::ifstream in(std::string(FSQ_SOURCE_DIR) + "/tests/cli/bad_inputs/" + name + ".expected");
  std::string line;
  std::getline(in, line);
  const std::string prefix = "fsq: ";
  EXPECT_EQ(line.rfind(prefix, 0), 0u) << name;
  return line.substr(prefix.size());
}

std::string message_of(const fsq::Problem& problem, const Points& points) {
  try {
    (void)fsq::evaluate(problem, points);
  } catch (const fsq::SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

// Gamma = 1/2 on a flat surface and 1 deeper than the support, for any kernel (closed forms
// independent of the quadrature), within each point's own estimate plus 2 eps; every column has
// the layout the header promises and holds what Oracle::evaluate gives at that point.
// A field given by its coefficients is the scene the same polynomial typed as text makes: the
// coefficients (thirds, tenths, a tiny and a dyadic one: none short in decimal) reach the
// oracle's scene as the same doubles, and its exact p is the polynomial's own value, bit for bit.
TEST(PublicApi, AFieldByItsCoefficientsIsTheSameDoubles) {
  fsq::Polynomial2 p, u;
  p.set_coeff(0, 1, -1.0 / 3.0);
  p.set_coeff(1, 1, 0.1);
  p.set_coeff(0, 2, -1e-7);
  u.set_coeff(1, 0, 3.0 * std::ldexp(1.0, -30));
  u.set_coeff(2, 0, 2.0 / 7.0);
  fsq::Problem problem;
  problem.kernel = {"wendland_c4", 0.05};
  problem.p = p;
  problem.u = {u, fsq::Polynomial2::y() * -1.0};
  problem.quantities = {"Gamma", "p", "gradp:B", "divu:B"};
  const Points points{{0.3, -0.02}, {-1.5, -0.11}};
  const fsq::Scene scene = fsq::make_scene(problem, points);
  EXPECT_TRUE(scene.p == p) << scene.p.to_string();
  EXPECT_TRUE(scene.u == u) << scene.u.to_string();
  const fsq::Batch b = fsq::evaluate(problem, points);
  for (std::size_t i = 0; i < points.size(); ++i)
    EXPECT_EQ(b.exact.at("p")[i], p(points[i][0], points[i][1]));
  // and the same bits as the text a user would type with those digits
  fsq::Problem typed = problem;
  typed.p = p.to_string();
  typed.u = {u.to_string(), "-y"};
  const fsq::Batch t = fsq::evaluate(typed, points);
  for (const auto& [name, column] : b.columns) EXPECT_EQ(column.value, t.at(name).value) << name;
}

TEST(PublicApi, ABatchHoldsTheOraclesValuesInItsColumns) {
  fsq::Problem problem;
  problem.kernel = {"wendland_c2", 0.05};
  problem.p = "1 - y + x*y";
  problem.quantities = {"Gamma", "gradGamma", "gradp:S,B", "divu:C"};
  const Points points{{3.0, 0.0}, {3.0, -0.04}, {-2.0, -0.2}, {0.5, -0.07}};
  const fsq::Batch b = fsq::evaluate(problem, points);
  ASSERT_EQ(b.size, points.size());
  EXPECT_TRUE(b.all_reached());
  const fsq::Column& gamma = b.at("Gamma");
  EXPECT_NEAR(gamma.value[0], 0.5, gamma.error[0] + 2 * std::numeric_limits<double>::epsilon());
  EXPECT_NEAR(gamma.value[2], 1.0, gamma.error[2] + 2 * std::numeric_limits<double>::epsilon());
  EXPECT_EQ(b.at("gradGamma").components, 2u);
  EXPECT_EQ(b.at("gradp:S").value.size(), 2 * points.size());
  EXPECT_EQ(b.at("divu:C").value.size(), points.size());
  EXPECT_THROW((void)b.at("gradp:D"), std::out_of_range);
  const fsq::Oracle oracle(fsq::make_scene(problem, points));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const fsq::PointResult r = oracle.evaluate(points[i]);
    EXPECT_EQ(gamma.value[i], r.gamma->value);
    EXPECT_EQ(b.at("gradGamma").value[2 * i + 1], r.grad_gamma->value[1]);
    EXPECT_EQ(b.at("gradp:S").value[2 * i], r.gradp[0].second.value[0]);
    EXPECT_EQ(b.at("gradp:B").error[i], r.gradp[1].second.error);
    EXPECT_EQ(b.at("divu:C").value[i], r.divu[0].second.value);
    EXPECT_EQ(b.exact.at("gradp")[2 * i + 1], r.gradp_exact[1]);
    EXPECT_EQ(b.evaluations[i], r.evaluations);
  }
}

// Bad input is a SceneError with the command line's message for the same scene
// (tests/cli/bad_inputs), the field named.
TEST(PublicApi, BadInputThrowsTheMessageFsqEvalPrints) {
  fsq::Problem problem;
  problem.kernel = {"gaussian", -0.05};
  EXPECT_EQ(message_of(problem, {{0.0, -0.02}}), catalogue_message("17_h_negative"));
  problem.kernel = {"gaussian", 0.05};
  EXPECT_EQ(message_of(problem, {{0.0, -0.02}, {0.0, 0.01}}),
            catalogue_message("35_point_outside_fluid"));
  problem.kernel.h = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message_of(problem, {{0.0, -0.02}}).find("kernel.h"), std::string::npos);
  problem.kernel.h = 0.05;
  EXPECT_EQ(message_of(problem, {}), catalogue_message("31_points_empty"));
  // past the first point too, and a coordinate JSON could not carry
  EXPECT_EQ(message_of(problem, {{0.0, -0.02}, {0.0, -0.03}, {0.0, 0.01}}),
            "scene: points[2]: y = 0.01 is above the free surface y = 0: the point is outside the "
            "fluid");
  EXPECT_EQ(message_of(problem, {{0.0, -0.02}, {std::nan(""), -0.1}}),
            "scene: points[1][0]: must be finite");
  problem.quantities = {"Gama"};
  EXPECT_NE(message_of(problem, {{0.0, -0.02}}).find("quantities"), std::string::npos);
}

// The same batch in one thread and in two: every column equal to the bit.
TEST(PublicApi, OneAndTwoThreadsGiveTheSameBits) {
  fsq::Problem problem;
  problem.kernel = {"gaussian", 0.05, 3.0};
  problem.surface = fsq::DiscSurface{{0.25, -0.5}, 1.0, true};
  problem.quantities = {"Gamma", "gradGamma", "gradp:std,B,S", "divu:B,C"};
  Points points;
  for (int i = 0; i < 60; ++i) {
    const double a = 0.1 * i, r = 1.0 - 0.15 * (i % 11) / 10.0;
    points.push_back({0.25 + r * std::cos(a), -0.5 + r * std::sin(a)});
  }
  const fsq::Batch one = fsq::evaluate(problem, points, 1), two = fsq::evaluate(problem, points, 2);
  ASSERT_EQ(one.columns.size(), two.columns.size());
  for (const auto& [name, c] : one.columns) {
    const fsq::Column& d = two.at(name);
    EXPECT_EQ(std::memcmp(c.value.data(), d.value.data(), c.value.size() * sizeof(double)), 0)
        << name;
    EXPECT_EQ(std::memcmp(c.error.data(), d.error.data(), c.error.size() * sizeof(double)), 0)
        << name;
  }
}
// The header's version is the project's (CMakeLists.txt, passed to the tests).
TEST(PublicApi, TheVersionIsTheProjects) { EXPECT_STREQ(fsq::kVersion, FSQ_PROJECT_VERSION); }

}  // namespace
