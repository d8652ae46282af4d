// Table I measured (lib/fsq/paper/table1.hpp): the fits on synthetic sequences with a known order
// and limit; single e(h) values and limits against closed forms; the test fields' surface
// conditions; the table's verdicts against the analysis (theory()), the paper and the committed
// reference_data/table1.json; `fsq table1` writing both files.
#include "fsq/paper/table1.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "fsq/fields/expression.hpp"
#include "fsq/fields/polynomial.hpp"
#include "support/subprocess.hpp"

namespace {

namespace t1 = fsq::table1;
using fsq::Polynomial2;
using json = nlohmann::json;

// h_k = 0.1 2^-k, k = 0 .. n - 1, as the table's.
std::vector<double> halving(int n) {
  t1::Options o;
  o.levels = n;
  return o.h();
}

template <class F>
t1::Fit fit_of(F e_of_h, int n = 11, int from = 4, double bound = 1e-300) {
  const std::vector<double> h = halving(n);
  std::vector<double> e, est(h.size(), bound);
  for (std::size_t k = 0; k < h.size(); ++k) e.push_back(e_of_h(h[k], int(k)));
  return t1::fit_convergence(h, e, est, from);
}

// ---- the fits, on sequences whose order and limit are known ----

TEST(Table1Fit, PowerLawIsConsistentWithItsOrder) {
  for (double p : {0.5, 1.0, 2.0}) {
    const t1::Fit f = fit_of([p](double h, int) { return 3.0 * std::pow(h, p); });
    EXPECT_TRUE(f.consistent) << p;
    EXPECT_FALSE(f.exact);
    // an exact line in log-log: the slope to round-off of the logs (~1e-15 / log range)
    EXPECT_NEAR(f.order, p, 1e-12) << p;
    // Richardson's q from differences of e: relative round-off eps e / (e_{K-1} - e_K)
    EXPECT_NEAR(f.approach_order, p, 1e-9) << p;
    EXPECT_LE(std::abs(f.limit), 1e-12 * 3.0 * std::pow(halving(11).back(), p)) << p;
    EXPECT_EQ(f.from, 4);
    EXPECT_EQ(f.to, 10);
  }
}

TEST(Table1Fit, OffsetPowerLawHasItsLimitAndApproachOrder) {
  for (double q : {1.0, 1.5, 2.0}) {
    const t1::Fit f = fit_of([q](double h, int) { return 0.7 + 2.0 * std::pow(h, q); });
    EXPECT_FALSE(f.consistent) << q;
    // Richardson is exact for e_inf + C h^q: the limit to the round-off of e (a few eps) times
    // 1 / (2^q - 1) <= 1
    EXPECT_NEAR(f.limit, 0.7, 1e-14) << q;
    // q from two differences of size ~2 h_K^q (2e-8 for q = 2): relative round-off eps/2e-8
    EXPECT_NEAR(f.approach_order, q, 1e-6) << q;
    EXPECT_LE(f.limit_uncertainty, 1e-14) << q;
  }
}

TEST(Table1Fit, HigherOrderTermsLeaveTheOrderAndAnO_h2Remainder) {
  const t1::Fit f = fit_of([](double h, int) { return h + 5.0 * h * h; });
  EXPECT_TRUE(f.consistent);
  // local slope 1 + 5h/(1 + 5h): 1.03 at k = 4 down to 1.0005 at k = 10
  EXPECT_NEAR(f.order, 1.0, 0.02);
  // Richardson with q fitted to three levels leaves O(h_K^2) = 5 h_K^2 ~ 5e-8
  EXPECT_LE(std::abs(f.limit), 5e-7);
  EXPECT_GT(f.limit_uncertainty, 0.0);
}

TEST(Table1Fit, ConstantGrowingAndOscillatingAreInconsistent) {
  const t1::Fit c = fit_of([](double, int) { return 0.25; });
  EXPECT_FALSE(c.consistent);
  EXPECT_EQ(c.limit, 0.25);
  EXPECT_TRUE(std::isnan(c.approach_order));
  EXPECT_NEAR(c.order, 0.0, 1e-14);
  const t1::Fit g = fit_of([](double h, int) { return 1e-6 / h; });
  EXPECT_FALSE(g.consistent);
  EXPECT_NEAR(g.order, -1.0, 1e-12);
  const t1::Fit o = fit_of([](double h, int k) { return 0.5 + 0.1 * h * (k % 2 ? 1 : -1); });
  EXPECT_FALSE(o.consistent);
  EXPECT_NEAR(o.limit, 0.5, 1e-4);  // no extrapolation: the last value, 0.5 + O(h_K)
}

TEST(Table1Fit, ErrorsWithinTheQuadratureBoundAreExact) {
  const t1::Fit f = fit_of([](double, int k) { return k % 2 ? 1e-15 : 3e-16; }, 11, 4, 1e-16);
  EXPECT_TRUE(f.exact);
  EXPECT_TRUE(f.consistent);
  EXPECT_EQ(f.limit, 0.0);
  EXPECT_THROW(t1::fit_convergence(halving(3), {1, 2, 3}, {0, 0, 0}, 0), std::invalid_argument);
  EXPECT_THROW(
      t1::fit_convergence(halving(6), std::vector<double>(6, 1.0), std::vector<double>(6, 0.0), 4),
      std::invalid_argument);
}

// ---- the test fields ----

struct Frame {
  std::array<double, 2> n, t;  // outward normal, tangent
};
Frame frame(t1::Geometry g) {
  const t1::Probe pr = t1::probe(g);
  return {{-pr.inward[0], -pr.inward[1]}, {pr.inward[1], -pr.inward[0]}};
}

// a^T (grad u) b = sum a_k b_l d_k u_l at x
double gradient_form(const Polynomial2& u, const Polynomial2& v, std::array<double, 2> a,
                     std::array<double, 2> b, std::array<double, 2> x) {
  return a[0] * (b[0] * u.dx()(x[0], x[1]) + b[1] * v.dx()(x[0], x[1])) +
         a[1] * (b[0] * u.dy()(x[0], x[1]) + b[1] * v.dy()(x[0], x[1]));
}

TEST(Table1Fields, SatisfyTheSurfaceConditionsWithoutSymmetry) {
  for (t1::Geometry g : {t1::Geometry::flat, t1::Geometry::drop}) {
    const t1::Probe pr = t1::probe(g);
    std::vector<std::array<double, 2>> on_surface;
    for (int i = 0; i <= 24; ++i) {
      const double s = -2.0 + i / 6.0, a = i * std::numbers::pi / 12;
      on_surface.push_back(g == t1::Geometry::flat ? std::array{s, 0.0}
                                                   : std::array{std::cos(a), std::sin(a)});
    }
    const auto [x0, y0] = pr.x0;
    EXPECT_NEAR(g == t1::Geometry::flat ? y0 : std::hypot(x0, y0) - 1.0, 0.0, 1e-16);
    ASSERT_EQ(t1::test_fields(t1::Kind::gradp, g).size(), 2u);
    ASSERT_EQ(t1::test_fields(t1::Kind::divu, g).size(), 2u);
    for (const t1::TestField& f : t1::test_fields(t1::Kind::gradp, g)) {
      const Polynomial2 p = fsq::parse_polynomial(f.p);
      // p = 0 on the surface (eq. 7), to the round-off of evaluating the polynomial (|p| <= 10)
      for (auto [x, y] : on_surface) EXPECT_NEAR(p(x, y), 0.0, 1e-14) << f.p;
      EXPECT_GT(std::hypot(p.dx()(x0, y0), p.dy()(x0, y0)), 1.0) << f.p;
      // a Hessian that does not vanish at x0: the O(h) term of S is (grad grad p) int xi W / Gamma
      const double hess = std::abs(p.dx().dx()(x0, y0)) + std::abs(p.dx().dy()(x0, y0)) +
                          std::abs(p.dy().dy()(x0, y0));
      EXPECT_GT(hess, 0.5) << f.p;
    }
    const Frame fr = frame(g);
    for (const t1::TestField& f : t1::test_fields(t1::Kind::divu, g)) {
      const Polynomial2 u = fsq::parse_polynomial(f.u[0]), v = fsq::parse_polynomial(f.u[1]);
      const Polynomial2 div = u.dx() + v.dy();
      for (auto [x, y] : on_surface)
        EXPECT_NEAR(div(x, y), 0.0, 1e-14) << f.label(t1::Kind::divu);          // eq. 8
      EXPECT_GT(std::abs(div.dx()(x0, y0)) + std::abs(div.dy()(x0, y0)), 0.5);  // div u != 0 inside
      // d_t u_t != 0: the limit of div C is d_t u_t (N_tt - N_nn); d_n u_n != 0 drives div B's
      // layer
      EXPECT_GT(std::abs(gradient_form(u, v, fr.t, fr.t, pr.x0)), 0.5) << f.label(t1::Kind::divu);
      EXPECT_GT(std::abs(gradient_form(u, v, fr.n, fr.n, pr.x0)), 0.5) << f.label(t1::Kind::divu);
    }
  }
}

// ---- single values and limits against closed forms ----

t1::Options quick() {
  t1::Options o;
  o.levels = 6;
  o.fit_from = 2;
  return o;
}

TEST(Table1ClosedForm, StandardGradientOfLinearPressureIsHalfOfIt) {
  // eq. (20): std = Gamma grad p, Gamma = 1/2 on a flat surface for every h: e = |grad p|/2 = 1/2
  const t1::Row r = t1::measure_row({t1::Kind::gradp, fsq::GradientForm::std, {}},
                                    t1::Geometry::flat, quick(), {{"-y", {}}});
  ASSERT_TRUE(r.pending.empty());
  for (double e : r.series[0].surface) EXPECT_NEAR(e, 0.5, 1e-14);  // the oracle's 1e-14 of scale
  EXPECT_FALSE(r.surface.consistent);
  EXPECT_NEAR(r.surface.limit, 0.5, 1e-14);
  const t1::Row s = t1::measure_row({t1::Kind::gradp, fsq::GradientForm::S, {}}, t1::Geometry::flat,
                                    quick(), {{"-y", {}}});
  EXPECT_TRUE(s.surface.exact);  // claim 9: S = grad p for linear p, at every depth
  EXPECT_TRUE(s.layer.exact);
}

// The Gaussian (B1) integrated along the chord at depth d = s h, times h:
// h int W dxi = [sqrt(pi) e^{-s^2} erf(c) - 2 c e^{-b^2}] / (pi N), c = sqrt(b^2 - s^2),
// N = 1 - (1 + b^2) e^{-b^2}.
double chord_integral(double s, double b) {
  const double c = std::sqrt(std::max(0.0, b * b - s * s)), eb = std::exp(-b * b);
  return (std::sqrt(std::numbers::pi) * std::exp(-s * s) * std::erf(c) - 2 * c * eb) /
         (std::numbers::pi * (1 - (1 + b * b) * eb));
}
// div B = full - int (u* - u).n* W dS*; for u linear, at depth d: (u* - u).n* = d d_n u_n on the
// chord, full = 0 (div u = 0), so |B| = |d_n u_n| s chord_integral(s): max over the table's s-grid.
double layer_of_B(double dn_un, const t1::Options& o) {
  double worst = 0;
  for (int j = 0; j <= int(std::lround(o.b / o.layer_step)); ++j) {
    const double s = std::min(o.b, j * o.layer_step);
    worst = std::max(worst, std::abs(dn_un) * s * chord_integral(s, o.b));
  }
  return worst;
}

TEST(Table1ClosedForm, BonetLokDivergenceOfLinearVelocityAcrossTheLayer) {
  // Fig. 10, u = (x, -y): 0 on the surface, an h-independent layer error (claim 12)
  const t1::Row r = t1::measure_row({t1::Kind::divu, {}, fsq::DivergenceForm::B},
                                    t1::Geometry::flat, quick(), {{"", {"x", "-y"}}});
  ASSERT_TRUE(r.pending.empty());
  EXPECT_TRUE(r.surface.exact);
  const double expected = layer_of_B(-1.0, quick());
  EXPECT_GT(expected, 0.2);
  // the oracle's values to ~1e-14 of u's bound / h times h; std::erf/exp to a few eps
  for (double e : r.series[0].layer) EXPECT_NEAR(e, expected, 1e-13);
  EXPECT_FALSE(r.layer.consistent);
  EXPECT_NEAR(r.layer.limit, expected, 1e-13);
}

// ---- the table ----

const json& reference() {
  static const json j =
      json::parse(fsq_test::read_text(std::string(FSQ_SOURCE_DIR) + "/reference_data/table1.json"));
  return j;
}

struct Expected {
  bool surface, layer;
};
// What the numbers show (reference_data/table1.md), the same on the flat surface and the drop.
const std::map<std::string, Expected> kExpected = {
    {"divu:raw", {true, true}},     {"divu:full", {true, true}},   {"divu:B", {true, false}},
    {"divu:S", {true, true}},       {"divu:C", {false, false}},    {"divu:D", {true, false}},
    {"gradp:full", {false, false}}, {"gradp:std", {false, false}}, {"gradp:B", {false, false}},
    {"gradp:S", {true, true}},      {"gradp:C", {true, false}},    {"gradp:D", {false, false}}};
// The only rows that may be pending on the drop, should the oracle refuse their forms there: the
// C and D forms, the ones that need Gamma(x*).
const std::set<std::string> kMayBePending = {"gradp:C", "gradp:D", "divu:C"};

const t1::Row* find(const t1::Table& t, const std::string& form, t1::Geometry g) {
  for (const t1::Row& r : t.rows)
    if (r.form.name() == form && r.geometry == g) return &r;
  return nullptr;
}

double norm_grad(const std::string& p, std::array<double, 2> x) {
  const Polynomial2 q = fsq::parse_polynomial(p);
  return std::hypot(q.dx()(x[0], x[1]), q.dy()(x[0], x[1]));
}

// The measured table, once per process (the two tests below share it).
const t1::Table& measured() {
  static const t1::Table t = t1::measure();
  return t;
}

// Every verdict against the analysis (theory()) and the paper, every consistent order within
// 0.1 of the theory's, the limits against closed forms (|grad p|/2, div B's chord term); C = S
// on the surface and full = std (identities: p(x0) = 0 and p = 0 on the surface make the extra
// terms vanish); D's and div C's limits the same across fields (a relation between fsq's
// numbers). A measurement of the paper's Table I with fsq as the instrument.
TEST(Table1, VerdictsOrdersAndLimits) {
  const t1::Table& t = measured();
  ASSERT_EQ(t.rows.size(), 24u);
  int measured = 0;
  for (const t1::Row& r : t.rows) {
    const std::string name = r.form.name(), where = name + " on " + t1::geometry_name(r.geometry);
    if (!r.pending.empty()) {
      EXPECT_EQ(r.geometry, t1::Geometry::drop) << where;
      EXPECT_TRUE(kMayBePending.count(name)) << where;
      EXPECT_TRUE(r.series.empty());
      continue;
    }
    ++measured;
    const t1::Prediction th = t1::theory(r.form);
    EXPECT_EQ(r.surface.consistent, kExpected.at(name).surface) << where;
    EXPECT_EQ(r.layer.consistent, kExpected.at(name).layer) << where;
    EXPECT_EQ(r.surface.consistent, th.surface) << where << ": the analysis of table1.hpp";
    EXPECT_EQ(r.layer.consistent, th.layer) << where;
    // Table I (and the text for std and raw): the measured surface verdicts agree everywhere
    EXPECT_EQ(r.surface.consistent, t1::paper(r.form).consistent) << where;
    ASSERT_EQ(r.series.size(), 2u);
    for (const t1::Series& s : r.series) {
      for (const auto* fit : {&s.surface_fit, &s.layer_fit}) {
        if (fit->consistent && !fit->exact) {
          EXPECT_NEAR(fit->order, th.order, 0.1) << where;
        }
      }
      // every printed error is quadrature-exact to better than 1% (3 digits printed, the worst
      // bound is divu:raw's on the drop at h_min: 0.6%, its parts cancel as 1/h)
      for (std::size_t k = 0; k < s.surface.size(); ++k) {
        if (!s.surface_fit.exact) {
          EXPECT_LE(s.surface_estimate[k], 1e-2 * s.surface[k]) << where << " k " << k;
        }
        if (!s.layer_fit.exact) {
          EXPECT_LE(s.layer_estimate[k], 1e-2 * s.layer[k]) << where << " k " << k;
        }
      }
    }
  }
  EXPECT_GE(measured, 21);

  // The limits the analysis predicts, per field (relative tolerances: Richardson's O(h_K^2)
  // remainder, h_K ~ 1e-4, with O(1) coefficients).
  for (t1::Geometry g : {t1::Geometry::flat, t1::Geometry::drop}) {
    const t1::Probe pr = t1::probe(g);
    for (const char* form : {"gradp:full", "gradp:std", "gradp:B"}) {
      const t1::Row& r = *find(t, form, g);
      for (const t1::Series& s : r.series)  // -> |grad p|/2: Gamma -> 1/2 (eqs. 13, 20)
        EXPECT_NEAR(s.surface_fit.limit, norm_grad(s.field.p, pr.x0) / 2,
                    1e-6 * norm_grad(s.field.p, pr.x0))
            << form;
    }
    // full = std when p = 0 on the surface (its surface term vanishes), at every depth; the
    // oracle's values to ~1e-13 of |grad p| ~ 6
    for (std::size_t i = 0; i < 2; ++i)
      for (std::size_t k = 0; k < t.options.h().size(); ++k)
        EXPECT_NEAR(find(t, "gradp:full", g)->series[i].layer[k],
                    find(t, "gradp:std", g)->series[i].layer[k], 1e-11);
    // div B across the layer: |d_n u_n(x0)| max_s s (h int W dxi)(s) as h -> 0 (the chord term)
    const Frame fr = frame(g);
    for (const t1::Series& s : find(t, "divu:B", g)->series) {
      const Polynomial2 u = fsq::parse_polynomial(s.field.u[0]),
                        v = fsq::parse_polynomial(s.field.u[1]);
      const double expected = layer_of_B(gradient_form(u, v, fr.n, fr.n, pr.x0), t.options);
      EXPECT_NEAR(s.layer_fit.limit, expected, 1e-5 * expected) << t1::geometry_name(g);
    }
    // C = S on the surface (eq. 40, p(x0) = 0): the same errors at every h, to the oracle's
    // accuracy plus C - S = p(x0) int grad W / Gamma(x*): x0 on the drop is a double, so p(x0) is
    // up to |grad p| eps |x0| (a few eps), and |int grad W / Gamma| <= 3 int |grad W| = 3 sqrt(pi)
    // / h (Gamma(x*) >= 1/2 - O(h/R) > 1/3 in the support; the Gaussian's int |grad W| = sqrt(pi) /
    // h)
    const t1::Row *c = find(t, "gradp:C", g), *sh = find(t, "gradp:S", g);
    ASSERT_TRUE(c->pending.empty()) << t1::geometry_name(g);
    for (std::size_t i = 0; i < 2; ++i)
      for (std::size_t k = 0; k < t.options.h().size(); ++k) {
        const double p_x0 = 4 * std::numeric_limits<double>::epsilon() *
                            std::hypot(pr.x0[0], pr.x0[1]) * norm_grad(c->series[i].field.p, pr.x0);
        const double tolerance = 1e-12 + p_x0 * 3 * std::sqrt(std::numbers::pi) / t.options.h()[k];
        EXPECT_NEAR(c->series[i].surface[k], sh->series[i].surface[k], tolerance)
            << t1::geometry_name(g);
      }
  }
  // D's limit is |1 - N_nn| |grad p|, div C's |N_tt - N_nn| |d_t u_t|: one constant of the
  // kernel each, the same for every field and, as h -> 0, for the drop (locally flat)
  std::vector<double> d_ratio, c_ratio;
  for (t1::Geometry g : {t1::Geometry::flat, t1::Geometry::drop}) {
    const t1::Probe pr = t1::probe(g);
    const Frame fr = frame(g);
    const t1::Row* d = find(t, "gradp:D", g);
    ASSERT_TRUE(d->pending.empty()) << t1::geometry_name(g);
    for (const t1::Series& s : d->series)
      d_ratio.push_back(s.surface_fit.limit / norm_grad(s.field.p, pr.x0));
    const t1::Row* c = find(t, "divu:C", g);
    ASSERT_TRUE(c->pending.empty()) << t1::geometry_name(g);
    for (const t1::Series& s : c->series) {
      const Polynomial2 u = fsq::parse_polynomial(s.field.u[0]),
                        v = fsq::parse_polynomial(s.field.u[1]);
      c_ratio.push_back(s.surface_fit.limit / std::abs(gradient_form(u, v, fr.t, fr.t, pr.x0)));
    }
  }
  ASSERT_GE(d_ratio.size(), 2u);
  ASSERT_GE(c_ratio.size(), 2u);
  for (double x : d_ratio) EXPECT_NEAR(x, d_ratio[0], 1e-5 * d_ratio[0]);
  for (double x : c_ratio) EXPECT_NEAR(x, c_ratio[0], 1e-5 * c_ratio[0]);
}

// The committed reference_data/table1.json (written by `fsq table1`): the same rows and
// verdicts, and the orders to 0.01. A regression check against fsq's own earlier output, not
// accuracy evidence: it says the committed table is what the code measures now.
TEST(Table1, CommittedTableRegression) {
  const t1::Table& t = measured();
  const json mine = t1::to_json(t);
  ASSERT_EQ(reference()["rows"].size(), mine["rows"].size());
  for (std::size_t i = 0; i < mine["rows"].size(); ++i) {
    const json &a = mine["rows"][i], &b = reference()["rows"][i];
    const std::string where =
        a["form"].get<std::string>() + " on " + a["geometry"].get<std::string>();
    ASSERT_EQ(a["form"], b["form"]);
    ASSERT_EQ(a["geometry"], b["geometry"]);
    ASSERT_EQ(a.contains("pending"), b.contains("pending"))
        << where
        << ": the oracle's C/D support changed; regenerate reference_data/table1.{md,json} with "
           "`fsq table1`";
    EXPECT_EQ(a["paper"], b["paper"]) << where;
    if (a.contains("pending")) continue;
    for (const char* part : {"surface", "layer"}) {
      EXPECT_EQ(a[part]["consistent"], b[part]["consistent"]) << where << " " << part;
      if (a[part]["order"].is_number()) {
        EXPECT_NEAR(a[part]["order"].get<double>(), b[part]["order"].get<double>(), 0.01) << where;
      }
    }
  }
}

TEST(Table1Cli, WritesMarkdownAndJson) {
  namespace fs = std::filesystem;
  const fs::path dir = fsq_test::temp_path("table1");  // created by fsq table1
  const auto r = fsq_test::run_fsq_args({"table1", "--json", "--out-dir", dir.string()}, "table1");
  ASSERT_TRUE(r.exit.exited && r.exit.code == 0) << r.err;
  const json printed = json::parse(r.out);
  EXPECT_EQ(printed, json::parse(fsq_test::read_text((dir / "table1.json").string())));
  ASSERT_EQ(printed["rows"].size(), 24u);
  for (const json& row : printed["rows"]) {
    ASSERT_TRUE(row.contains("form") && row.contains("geometry") && row.contains("paper"));
    if (row.contains("pending")) continue;
    for (const char* part : {"surface", "layer"})
      ASSERT_TRUE(row[part].contains("consistent") && row[part].contains("order") &&
                  row[part].contains("limit_error"));
  }
  const std::string md = fsq_test::read_text((dir / "table1.md").string());
  EXPECT_NE(md.find("| gradp:C | flat | Yes | Yes |"), std::string::npos) << md;
  EXPECT_NE(md.find("# Table I, measured"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
