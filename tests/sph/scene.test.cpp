// Scene parsing (errors name the field) and the equations of state.
#include "fsq/sph/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fsq::sph {
namespace {

using json = nlohmann::json;

json minimal() {
  return json::parse(R"({"dx": 0.1, "fluid": {"blocks": [{"shape": "rectangle",
      "min": [0, 0], "max": [1, 1]}]}, "walls": {"left": 0, "right": 2, "bottom": 0}})");
}

std::string error_of(const json& j) {
  try {
    (void)parse_scene(j);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(Scene, DefaultsArePaperDefaults) {
  const Scene s = parse_scene(minimal());
  EXPECT_EQ(s.kernel_type, "gaussian");
  EXPECT_EQ(s.b, 3.0);
  EXPECT_EQ(s.h_over_dx, 1.33);
  EXPECT_EQ(s.formulation.name(), "B,C");
  // c0 = 10 sqrt(g H), H = 1 the fluid height: rounding only (2 ulp).
  EXPECT_NEAR(s.eos.c0, 10 * std::sqrt(9.81), 4 * std::numeric_limits<double>::epsilon() * 31.4);
  EXPECT_EQ(s.eos.type, EquationOfState::Type::tait);
  EXPECT_EQ(s.eos.gamma, 7.0);
}

TEST(Scene, ErrorsNameTheField) {
  auto j = minimal();
  j.erase("dx");
  EXPECT_NE(error_of(j).find("'dx'"), std::string::npos);
  j = minimal();
  j["kernel"] = {{"type", "quartic"}};
  EXPECT_NE(error_of(j).find("'kernel'"), std::string::npos);
  j = minimal();
  j["formulation"] = "S,S";
  EXPECT_NE(error_of(j).find("'formulation'"), std::string::npos);
  j = minimal();
  j["fluid"]["eos"] = {{"type", "ideal"}};
  EXPECT_NE(error_of(j).find("'fluid.eos.type'"), std::string::npos);
  j = minimal();
  j["walls"]["front"] = 1;
  EXPECT_NE(error_of(j).find("'walls.front'"), std::string::npos);
  j = minimal();
  j["fluid"]["blocks"][0]["max"] = {-1, 1};
  EXPECT_NE(error_of(j).find("'fluid.blocks[0].max'"), std::string::npos);
  j = minimal();
  j["gravty"] = {0, -9.81};
  EXPECT_NE(error_of(j).find("'gravty'"), std::string::npos);
  j = minimal();
  j["gravity"] = {0, 0};
  EXPECT_NE(error_of(j).find("'fluid.eos.c0'"), std::string::npos);
  j = minimal();
  j["tank_motion"] = {{"amplitude", 0.01}, {"omega", 5}, {"duration", 0}};
  EXPECT_NE(error_of(j).find("'tank_motion.duration'"), std::string::npos);
  j = minimal();  // forced_sway starts on the response to a continuous sway: it needs one
  j["fluid"]["initial"] = {{"type", "forced_sway"}};
  EXPECT_NE(error_of(j).find("'fluid.initial.type'"), std::string::npos);
  j["tank_motion"] = {{"amplitude", 0.01}, {"omega", 5}, {"duration", 1}};
  EXPECT_NE(error_of(j).find("'fluid.initial.type'"), std::string::npos);
  j["tank_motion"].erase("duration");
  EXPECT_EQ(error_of(j), "");
}

// A sway burst: the tank acceleration -A w^2 sin(w t) until t = duration, zero after (and for
// ever without a duration). Exact: the same expression is evaluated.
TEST(Scene, TankMotionBurst) {
  auto j = minimal();
  j["tank_motion"] = {{"amplitude", 0.01}, {"omega", 5}};
  const Scene forever = parse_scene(j);
  EXPECT_EQ(forever.tank.acceleration(100.3), -0.01 * 25 * std::sin(5 * 100.3));
  j["tank_motion"]["duration"] = 2.0;
  const Scene burst = parse_scene(j);
  EXPECT_EQ(burst.tank.acceleration(1.3), -0.01 * 25 * std::sin(5 * 1.3));
  EXPECT_EQ(burst.tank.acceleration(2.0), 0.0);
  EXPECT_EQ(burst.tank.acceleration(7.0), 0.0);
}

// p(density(p)) = p and de/drho = p / rho^2 (the definition of the compressible energy).
// Tolerances: round trip 1e-12 relative (pow of pow); derivative by central difference with
// step 1e-4 rho0, truncation O(step^2) ~ 1e-8 relative.
TEST(EquationOfState, RoundTripAndEnergyDerivative) {
  for (auto type : {EquationOfState::Type::tait, EquationOfState::Type::linear}) {
    EquationOfState eos;
    eos.type = type;
    eos.c0 = 30;
    for (double p : {-1e4, 0.0, 1e3, 5e4}) {
      const double rho = eos.density(p);
      EXPECT_NEAR(eos.pressure(rho), p, 1e-12 * (std::abs(p) + eos.B()));
      const double d = 1e-4 * eos.rho0;
      const double dedrho = (eos.internal_energy(rho + d) - eos.internal_energy(rho - d)) / (2 * d);
      EXPECT_NEAR(dedrho, p / (rho * rho), 1e-7 * eos.B() / (rho * rho));
    }
    EXPECT_EQ(eos.internal_energy(eos.rho0), 0.0);
  }
}

}  // namespace
}  // namespace fsq::sph
