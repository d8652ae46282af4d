// Table II (docs/paper.md#table-ii): the domain integrator against closed forms, and `fsq table2`
// against the paper's verdicts and against the committed reference_data/table2.json.
#include "fsq/paper/table2.hpp"

#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "fsq/oracle/oracle.hpp"
#include "fsq/paper/detail/domain_integral.hpp"
#include "fsq/paper/detail/exchanged_forms.hpp"
#include "support/subprocess.hpp"

namespace {

using nlohmann::json;
using Vec2 = std::array<double, 2>;
constexpr double kPi = std::numbers::pi;
constexpr double kDelta = 0.3;        // the table's support: Gaussian h = 0.1, b = 3
constexpr double kL = 1.2, kH = 0.9;  // the table's rectangle
constexpr double kEps = 2.220446049250313e-16;

double integrate(const fsq::DomainRule& rule, const std::function<double(Vec2)>& f,
                 double* error = nullptr, int threads = 0) {
  const auto I = fsq::integrate_domain(
      rule, 1,
      [&](Vec2 x, std::span<double> v, std::span<double> e) {
        v[0] = f(x);
        e[0] = 0.0;
      },
      threads);
  if (error != nullptr) *error = I.error[0];
  return I.value[0];
}

// int_0^{2 pi} cos^i sin^j = 2 Gamma((i+1)/2) Gamma((j+1)/2) / Gamma((i+j+2)/2), i and j even; else
// 0
double trig_moment(int i, int j) {
  if (i % 2 != 0 || j % 2 != 0) return 0.0;
  return 2.0 * std::tgamma((i + 1) / 2.0) * std::tgamma((j + 1) / 2.0) /
         std::tgamma((i + j + 2) / 2.0);
}

// Polynomials to degree 8: every rule is exact up to round-off (the coarse rule too, so the
// estimate is round-off as well). Tolerance: 20 eps of int |f| <= pi (disc) or L H (rectangle).
TEST(DomainIntegral, PolynomialsOverDiscAndRectangle) {
  const auto disc = fsq::disc_rule({0.0, 0.0}, 1.0, kDelta);
  const auto rect = fsq::rectangle_rule(kL, kH, kDelta);
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; i + j <= 8; ++j) {
      auto mono = [=](Vec2 x) { return std::pow(x[0], i) * std::pow(x[1], j); };
      double e = 0.0;
      const double exact_disc = trig_moment(i, j) / (i + j + 2);  // R = 1
      EXPECT_NEAR(integrate(disc, mono, &e), exact_disc, 20 * kEps * kPi)
          << "x^" << i << " y^" << j;
      EXPECT_LE(e, 1e-14) << "disc x^" << i << " y^" << j;
      const double exact_rect = std::pow(kL, i + 1) / (i + 1) * std::pow(kH, j + 1) / (j + 1);
      EXPECT_NEAR(integrate(rect, mono, &e), exact_rect, 20 * kEps * kL * kH)
          << "x^" << i << " y^" << j;
      EXPECT_LE(e, 1e-14) << "rectangle x^" << i << " y^" << j;
    }
}

// The forms' kind of non-smoothness, (delta - d)_+^(k + 1/2) at distance delta from a side and
// about a corner, in closed form: relative error <= 1e-14 and the estimate bounds it.
TEST(DomainIntegral, HalfIntegerPowersAtDistanceDelta) {
  const double R = 1.0, d = kDelta;
  const auto disc = fsq::disc_rule({0.0, 0.0}, R, d);
  for (double k : {1.5, 2.5, 3.5}) {
    auto f = [&](Vec2 x) { return std::pow(std::max(d - (R - std::hypot(x[0], x[1])), 0.0), k); };
    // 2 pi int_0^delta s^k (s + R - delta) ds
    const double exact =
        2 * kPi * (std::pow(d, k + 2) / (k + 2) + (R - d) * std::pow(d, k + 1) / (k + 1));
    double e = 0.0;
    const double got = integrate(disc, f, &e);
    EXPECT_NEAR(got, exact, 1e-14 * exact) << "k = " << k;
    EXPECT_GE(e + 4 * kEps * exact, std::abs(got - exact)) << "k = " << k;
  }
  const auto rect = fsq::rectangle_rule(kL, kH, d);
  const std::array<Vec2, 4> vertices{Vec2{0, 0}, Vec2{kL, 0}, Vec2{kL, kH}, Vec2{0, kH}};
  for (double k : {1.5, 2.5}) {
    auto plus = [&](double t) { return std::pow(std::max(t, 0.0), k); };
    // each side, each corner circle, and a product that is singular along both lines in a corner
    auto f = [&](Vec2 x) {
      double s = plus(d - x[0]) + plus(d - (kL - x[0])) + plus(d - x[1]) + plus(d - (kH - x[1]));
      for (const Vec2& v : vertices) s += plus(d - std::hypot(x[0] - v[0], x[1] - v[1]));
      return s + plus(d - x[0]) * plus(d - x[1]) * (1 + x[0] * x[1]);
    };
    const double side = std::pow(d, k + 1) / (k + 1);  // int_0^delta (delta - t)^k
    const double corner =
        (kPi / 2) * std::pow(d, k + 2) / ((k + 1) * (k + 2));  // (pi/2) delta^(k+2) B(2, k+1)
    // int_0^d int_0^d (d-x)^k (d-y)^k (1 + x y) = side^2 + (int_0^d x (d-x)^k)^2
    const double first = std::pow(d, k + 2) / ((k + 1) * (k + 2));
    const double exact = 2 * (kL + kH) * side + 4 * corner + side * side + first * first;
    double e = 0.0;
    const double got = integrate(rect, f, &e);
    EXPECT_NEAR(got, exact, 1e-14 * exact) << "k = " << k;
    EXPECT_GE(e + 4 * kEps * exact, std::abs(got - exact)) << "k = " << k;
  }
}

// The paper's kernel (eq. B1), written out here independently of lib/fsq/kernels/kernel.hpp.
double gaussian_w(double r, double h, double b) {
  const double e = std::exp(-b * b);
  return (std::exp(-r * r / (h * h)) - e) / (kPi * h * h * (1 - (1 + b * b) * e));
}

// int_0^delta r^n W(r) dr by Boost's G30-K61 on 4 panels (W is smooth on [0, delta]).
template <class F>
double radial(F&& f) {
  double s = 0.0;
  for (int k = 0; k < 4; ++k)
    s += boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
        f, kDelta * k / 4, kDelta * (k + 1) / 4, 0, 1e-16);
  return s;
}

fsq::Oracle gamma_oracle(const json& surface) {
  return fsq::Oracle(fsq::parse_scene(json{{"kernel", {{"type", "gaussian"}, {"h", 0.1}, {"b", 3}}},
                                           {"surface", surface},
                                           {"points", {{0.5, 0.4}}},
                                           {"quantities", {"Gamma"}}}));
}

// int_Omega Gamma dV = int int_{Omega x Omega} W(x - x*) = int W(s) |Omega ∩ (Omega + s)| ds: a
// different algorithm (a 1-D integral of the kernel times the overlap area: the lens of two discs,
// (L - |s_x|)(H - |s_y|) for the rectangle) against the oracle's Gamma integrated over Omega.
// Tolerance 1e-13 relative (the oracle's Gamma is asked to 1e-13); the estimate bounds the error.
// Also: the same with 1 and 2 threads, bit for bit.
TEST(DomainIntegral, GammaOverTheDomainAgainstOverlapAreas) {
  const double h = 0.1, b = 3.0, R = 1.0;
  {
    const auto oracle = gamma_oracle({{"type", "disc"}, {"center", {0, 0}}, {"radius", R}});
    auto lens = [&](double s) {
      return 2 * R * R * std::acos(s / (2 * R)) - s / 2 * std::sqrt(4 * R * R - s * s);
    };
    const double exact =
        radial([&](double s) { return gaussian_w(s, h, b) * lens(s) * 2 * kPi * s; });
    const auto rule = fsq::disc_rule({0.0, 0.0}, R, kDelta);
    auto gamma = [&](Vec2 x) { return oracle.evaluate(x).gamma->value; };
    double e = 0.0;
    const double got = integrate(rule, gamma, &e, 2);
    EXPECT_NEAR(got, exact, 1e-13 * exact);
    EXPECT_GE(e, std::abs(got - exact));
    EXPECT_EQ(integrate(rule, gamma, nullptr, 1), got) << "depends on the number of threads";
  }
  {
    const auto oracle = gamma_oracle(
        {{"type", "polygon"}, {"vertices", {{0.0, 0.0}, {kL, 0.0}, {kL, kH}, {0.0, kH}}}});
    const double m1 = 2 * kPi * radial([&](double r) { return r * gaussian_w(r, h, b); });
    const double m2 = radial([&](double r) { return r * r * gaussian_w(r, h, b); });
    const double m3 = radial([&](double r) { return r * r * r * gaussian_w(r, h, b); });
    // int W(s) (L - |s_x|)(H - |s_y|) ds, int |cos| = 4, int |cos sin| = 2 over the circle
    const double exact = kL * kH * m1 - 4 * (kL + kH) * m2 + 2 * m3;
    double e = 0.0;
    const double got = integrate(
        fsq::rectangle_rule(kL, kH, kDelta),
        [&](Vec2 x) { return oracle.evaluate(x).gamma->value; }, &e);
    EXPECT_NEAR(got, exact, 1e-13 * exact);
    EXPECT_GE(e, std::abs(got - exact));
  }
}

TEST(DomainIntegral, RefusesDomainsTooSmallForTheSplit) {
  EXPECT_THROW(fsq::disc_rule({0, 0}, 0.2, kDelta), std::invalid_argument);
  EXPECT_THROW(fsq::rectangle_rule(0.5, 1.0, kDelta), std::invalid_argument);
  EXPECT_THROW(fsq::rectangle_rule(1.0, 1.0, kDelta, 31), std::invalid_argument);
}

// exchanged_forms.hpp against the nested integrals on a drop (R = 0.8, off the origin) with
// weights, p and u other than Table II's: int g.<grad p>^{C,D} dV and int q <div u>^C dV, the
// nested ones from the oracle's C/D forms at every node (Gamma(x*) at ~10^3 points a node), the
// exchanged from Gamma and the moments at the node alone. The same rule (K41, 32 angles)
// for both; tolerance: their summed estimates (each includes the rule's |K21 - G10|), and 1e-13
// of the value. Two algorithms sharing the moments and Gamma (support_moments, held to the
// float128 references elsewhere); what differs is the band integral with Gamma(x*).
TEST(ExchangedForms, EqualTheNestedIntegralsOnADrop) {
  const double R = 0.8;
  const Vec2 c{0.2, -0.1};
  const json scene{{"kernel", {{"type", "gaussian"}, {"h", 0.1}, {"b", 3}}},
                   {"surface", {{"type", "disc"}, {"center", {c[0], c[1]}}, {"radius", R}}},
                   {"points", {{c[0], c[1]}}},
                   {"p", "(0.64 - (x - 0.2)^2 - (y + 0.1)^2)*(2 + x^2 - x*y)"},
                   {"u", {"1 + y^2 - x", "x*y + 0.5"}},
                   {"quantities", {"gradp:C,D", "divu:C"}},
                   {"tolerance", 1e-13}};
  const fsq::Scene s = fsq::parse_scene(scene);
  const fsq::Oracle oracle(s);
  using fsq::Polynomial2;
  const Polynomial2 X = Polynomial2::x(), Y = Polynomial2::y();
  const fsq::VectorWeight g{X * X + Polynomial2::constant(0.5), X * Y - Y};
  const Polynomial2 q = Polynomial2::constant(1.0) + X - Y * Y * Y;
  const fsq::ExchangedForms forms(s.kernel, s.surface, s.p, s.u, s.v, {g}, q);
  const auto rule = fsq::disc_rule(c, R, kDelta, 41, 32);
  const auto nested =
      fsq::integrate_domain(rule, 3, [&](Vec2 x, std::span<double> v, std::span<double> e) {
        const fsq::PointResult r = oracle.evaluate(x);
        const double gx = g.x(x[0], x[1]), gy = g.y(x[0], x[1]), qx = q(x[0], x[1]);
        for (const auto& [form, G] : r.gradp) {
          const std::size_t k = form == fsq::GradientForm::C ? 0 : 1;
          v[k] = gx * G.value[0] + gy * G.value[1];
          e[k] = (std::abs(gx) + std::abs(gy)) * G.error;
        }
        v[2] = qx * r.divu.front().second.value;
        e[2] = std::abs(qx) * r.divu.front().second.error;
      });
  const auto exchanged =
      fsq::integrate_domain(rule, 3, [&](Vec2 x, std::span<double> v, std::span<double> e) {
        const fsq::ExchangedValues r = forms(x);
        v[0] = r.grad_C[0].value, e[0] = r.grad_C[0].error;
        v[1] = r.grad_D[0].value, e[1] = r.grad_D[0].error;
        v[2] = r.div_C.value, e[2] = r.div_C.error;
      });
  const char* names[] = {"g.<grad p>^C", "g.<grad p>^D", "q <div u>^C"};
  for (std::size_t k = 0; k < 3; ++k) {
    const double diff = std::abs(exchanged.value[k] - nested.value[k]);
    const double estimates = nested.error[k] + exchanged.error[k];
    std::printf(
        "%s: nested %.16g, exchanged %.16g, |difference| %.2g, estimates %.2g (relative %.2g)\n",
        names[k], nested.value[k], exchanged.value[k], diff, estimates,
        estimates / std::abs(nested.value[k]));
    EXPECT_LE(diff, estimates) << names[k];
    EXPECT_GT(std::abs(nested.value[k]), 1e3 * estimates) << names[k] << ": too small to tell";
    // and, whatever the estimates (pessimistic here, ~1e-11 relative), within 1e-13 of the value:
    // the accuracy asked of every node (measured: 3e-16)
    EXPECT_LE(diff, 1e-13 * std::abs(nested.value[k])) << names[k];
  }
}

// Whether the oracle gives C and D on this surface (else those rows must be pending).
bool oracle_has_c_and_d(const json& surface) {
  try {
    // the table's kernel (h = 0.1, b = 3)
    fsq::Oracle(fsq::parse_scene(json{{"kernel", {{"type", "gaussian"}, {"h", 0.1}, {"b", 3}}},
                                      {"surface", surface},
                                      {"points", {{0.5, 0.4}}},
                                      {"quantities", {"gradp:C,D", "divu:C"}}}));
    return true;
  } catch (const fsq::SceneError&) {
    return false;
  }
}

// Two measured numbers agree within twice their summed estimates (plus 1e-14 of the value):
// the same computation on another compiler may take other adaptive panels in the oracle.
void expect_same_measure(const json& now, const json& ref, const char* key,
                         const std::string& where) {
  const double a = now[key].get<double>(), b = ref[key].get<double>();
  const std::string err = std::string(key) + "_error";
  const double tol = 2 * (now[err].get<double>() + ref[err].get<double>()) + 1e-14 * std::abs(b);
  EXPECT_NEAR(a, b, tol) << where << " " << key
                         << ": reference_data/table2.json is stale? regenerate it with `fsq "
                            "table2` (docs/paper.md#table-ii)";
}

// One run of `fsq table2 --json --out-dir DIR` per process (the two tests below share it): the
// printed JSON, and the files written (the same JSON; the Markdown table).
const json& table2_run() {
  static const json now = [] {
    namespace fs = std::filesystem;
    const fs::path dir = fsq_test::temp_path("table2");
    fs::create_directories(dir);
    const fs::path table1 = fs::path(FSQ_SOURCE_DIR) / "reference_data" / "table1.json";
    if (fs::exists(table1))
      fs::copy_file(table1, dir / "table1.json", fs::copy_options::overwrite_existing);
    const auto run =
        fsq_test::run_fsq_args({"table2", "--json", "--out-dir", dir.string()}, "table2");
    EXPECT_TRUE(run.exit.exited && run.exit.code == 0) << run.err;
    if (!(run.exit.exited && run.exit.code == 0)) return json();
    json j = json::parse(run.out);
    EXPECT_EQ(json::parse(fsq_test::read_text((dir / "table2.json").string())), j);
    EXPECT_NE(fsq_test::read_text((dir / "table2.md").string()).find("| B | B | disc |"),
              std::string::npos);
    return j;
  }();
  return now;
}

// `fsq table2 --json`: every row that is not pending has every verdict decided and equal to the
// paper's (satisfied: residual + estimate <= 1e-10; violated: residual - estimate >= 1e-4); the
// rows are pending exactly where the oracle refuses C and D; the files are written. A
// measurement of the paper's Table II with fsq as the instrument; the exchange check inside is
// a consistency check of two ways to the same integrals.
TEST(Table2, VerdictsMatchThePaper) {
  const json& now = table2_run();
  ASSERT_TRUE(now.is_object()) << "fsq table2 failed";

  // the disc's C and D are nested (the oracle's forms at each node) where the oracle has them;
  // the rectangle's by the exchanged order (exchanged_forms.hpp), which needs no Gamma(x*)
  const bool disc_cd = oracle_has_c_and_d({{"type", "disc"}, {"center", {0, 0}}, {"radius", 1.0}});
  ASSERT_EQ(now["rows"].size(), 18u);
  for (const json& r : now["rows"]) {
    const std::string div = r["div"], grad = r["grad"], domain = r["domain"];
    const std::string where = div + "," + grad + " " + domain;
    const bool needs_cd = div == "C" || grad == "C" || grad == "D";
    const bool supported = domain == "disc" ? disc_cd : true;
    EXPECT_EQ(r["pending"].get<bool>(), needs_cd && !supported) << where;
    const char* method = !needs_cd ? "pointwise" : domain == "disc" ? "nested" : "exchanged";
    if (!r["pending"].get<bool>()) {
      EXPECT_EQ(r["method"], method) << where;
    }
    const json& paper = r["paper"];
    if (r["consistency_source"] == "paper Table I") {
      EXPECT_EQ(r["consistent"], paper["consistent"]) << where;
    }
    if (r["pending"].get<bool>()) {
      EXPECT_TRUE(r["pvw"].is_null() && r["pvw_residual"].is_null())
          << where << ": a pending row has no number";
      continue;
    }
    EXPECT_EQ(r["pvw"], paper["pvw"])
        << where << " PVW residual " << r["pvw_residual"] << " ± " << r["pvw_residual_error"];
    EXPECT_EQ(r["momenta"], paper["momenta"])
        << where << " momenta " << r["momentum_linear"] << ", " << r["momentum_angular"];
    EXPECT_EQ(r["no_surface_terms"], paper["no_surface_terms"])
        << where << " surface terms " << r["surface_terms"];
    EXPECT_EQ(r["surface_integral_in_definition"].get<bool>(),
              div == "full" || div == "S" || grad == "full")
        << where;
  }

  // The exchanged order against the nested C/D integrals on the disc, where both are computed: an
  // independent check of exchanged_forms.hpp (one integrand needs Gamma(x*) at 10^3 points a node,
  // the other Gamma at the node only). They must agree within their summed estimates, and those
  // estimates must be at quadrature level (1e-13 of each integrand's L1 norm).
  int exchange_checks = 0;
  for (const json& d : now["domains"]) {
    if (d["cd_method"] != "nested" || !disc_cd) continue;
    ASSERT_TRUE(d.contains("exchange_check")) << d["name"];
    const json& c = d["exchange_check"];
    EXPECT_LE(c["ratio"].get<double>(), 1.0) << d["name"] << ": worst " << c["worst"];
    EXPECT_LE(c["relative"].get<double>(), 1e-13) << d["name"] << ": worst " << c["worst"];
    ++exchange_checks;
  }
  EXPECT_EQ(exchange_checks, disc_cd ? 1 : 0) << "the disc, where both orders are computed";
}

// The committed reference_data/table2.json (written by `fsq table2`): the same rows and verdicts,
// and the numbers within twice their summed estimates. A regression check against fsq's own
// earlier output, not accuracy evidence.
TEST(Table2, CommittedTableRegression) {
  const json& now = table2_run();
  ASSERT_TRUE(now.is_object()) << "fsq table2 failed";
  const json ref =
      json::parse(fsq_test::read_text(std::string(FSQ_SOURCE_DIR) + "/reference_data/table2.json"));
  ASSERT_EQ(ref["rows"].size(), now["rows"].size());
  for (std::size_t i = 0; i < ref["rows"].size(); ++i) {
    const json &a = now["rows"][i], &b = ref["rows"][i];
    const std::string where = b["div"].get<std::string>() + "," + b["grad"].get<std::string>() +
                              " " + b["domain"].get<std::string>();
    for (const char* key :
         {"div", "grad", "domain", "pending", "consistent", "pvw", "momenta", "no_surface_terms"})
      EXPECT_EQ(a[key], b[key]) << where << " " << key
                                << ": reference_data/table2.json is stale? regenerate it with `fsq "
                                   "table2` (docs/paper.md#table-ii)";
    if (a["pending"].get<bool>() || b["pending"].get<bool>()) continue;
    for (const char* key : {"pvw_residual", "momentum_linear", "momentum_angular", "surface_terms"})
      expect_same_measure(a, b, key, where);
  }
}

}  // namespace
