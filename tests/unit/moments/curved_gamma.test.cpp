// The Gamma-only fast paths on discs and polygons (curved_gamma.hpp: a series in the depth, Owen's
// T per side) against the independent float128 references (reference_data/curved_*.csv): every
// Gamma row asked for alone, so that the oracle takes the fast path where it applies, to the same
// tolerance and promise as curved_reference.test.cpp (reference_compare.hpp); and the fast path
// against the cone decomposition it replaces (Gamma asked for with gradGamma) at the bench's
// points below a drop, a cavity, a block's side and corner.
#include <nlohmann/json.hpp>

#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"
#include "support/reference_compare.hpp"

namespace fsq {
namespace {

using reference::Row;

const std::filesystem::path kData = std::filesystem::path(FSQ_SOURCE_DIR) / "reference_data";

TEST(CurvedGamma, EveryGammaRowAloneWithinToleranceAndEstimateHonest) {
  std::map<std::string, nlohmann::json> cases;
  {
    std::ifstream in(kData / "curved_cases.json");
    ASSERT_TRUE(in) << "reference_data/curved_cases.json missing";
    for (const auto& c : nlohmann::json::parse(in))
      cases[c.at("case").get<std::string>()] = c.at("surface");
  }
  int rows = 0, fast = 0;
  for (const auto& e : std::filesystem::directory_iterator(kData)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("curved_", 0) != 0 || e.path().extension() != ".csv") continue;
    auto all = reference::read_rows(e.path());
    std::erase_if(all, [](const Row& r) { return r.quantity != "Gamma"; });
    for (const Row& r : all) {
      const Scene scene = parse_scene(reference::scene_json(r, cases.at(r.case_name), {"Gamma"}));
      const PointResult p = Oracle(scene).evaluate(scene.points[0]);
      ASSERT_TRUE(p.gamma.has_value());
      const double true_error = std::abs(p.gamma->value - r.value);
      const std::string where = name + " " + r.case_name + " " + r.kernel +
                                " h=" + std::to_string(r.h) + " (" + std::to_string(r.x) + ", " +
                                std::to_string(r.y) + ")";
      EXPECT_LE(true_error, 1e-13 * std::abs(r.value) + 1e-14) << where;
      EXPECT_GE(p.gamma->error + 1e-300, true_error - r.error)
          << "estimate below the true error: " << where;
      ++rows;
      fast += p.evaluations == 1;  // the fast paths count one evaluation, the quadrature hundreds
    }
  }
  std::printf("%d Gamma rows, %d by a fast path\n", rows, fast);
  EXPECT_GE(rows, 80);
  // the Gaussian drops, cavities and polygons of the files (35 of 87; the points inside the 5
  // degree wedge, Gamma < 0.2, take the cone decomposition's direct form instead)
  EXPECT_GE(fast, 35);
}

TEST(CurvedGamma, AgreesWithTheConeDecompositionBelowEachSurface) {
  const double c = std::cos(0.7), s = std::sin(0.7);
  const nlohmann::json block = {{"type", "polygon"},
                                {"vertices", {{-1, -1}, {1, -1}, {1, 0}, {-1, 0}}}};
  struct Case {
    nlohmann::json surface;
    std::array<double, 2> s0, n;
  };
  const std::vector<Case> cases = {
      {{{"type", "disc"}, {"center", {0, 0}}, {"radius", 1}, {"fluid", "inside"}},
       {c, s},
       {-c, -s}},
      {{{"type", "disc"}, {"center", {0, 0}}, {"radius", 1}, {"fluid", "outside"}}, {c, s}, {c, s}},
      {block, {0.01, 0}, {0, -1}},
      {block, {1, 0}, {-M_SQRT1_2, -M_SQRT1_2}}};
  for (const auto& cs : cases) {
    auto scene_for = [&](const nlohmann::json& quantities) {
      return parse_scene({{"kernel", {{"type", "gaussian"}, {"h", 0.05}, {"b", 3}}},
                          {"surface", cs.surface},
                          {"sweep",
                           {{"from", {cs.s0[0] + 0.001 * cs.n[0], cs.s0[1] + 0.001 * cs.n[1]}},
                            {"to", {cs.s0[0] + 0.2 * cs.n[0], cs.s0[1] + 0.2 * cs.n[1]}},
                            {"n", 40}}},
                          {"quantities", quantities}});
    };
    const Scene alone = scene_for({"Gamma"}), with = scene_for({"Gamma", "gradGamma"});
    const Oracle fast(alone), general(with);
    for (std::size_t i = 0; i < alone.point_count(); ++i) {
      const PointResult a = fast.evaluate(alone.point(i)), b = general.evaluate(with.point(i));
      EXPECT_EQ(a.evaluations, 1) << cs.surface.dump() << " point " << i;  // the fast path
      // two algorithms (a series of the disc's radial integral or Owen's T per side, against the
      // cone decomposition): both estimates bound their errors, so the difference is within
      // their sum; and, whatever the estimates, within 1e-13 (the scenes' default tolerance,
      // Gamma being of size 1)
      const double diff = std::abs(a.gamma->value - b.gamma->value);
      EXPECT_LE(diff, a.gamma->error + b.gamma->error) << cs.surface.dump() << " point " << i;
      EXPECT_LE(diff, 1e-13) << cs.surface.dump() << " point " << i;
      EXPECT_LE(a.gamma->error, 1e-13);
    }
  }
}

}  // namespace
}  // namespace fsq
