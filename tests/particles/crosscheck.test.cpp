// fsq crosscheck: the snapshot reader, the particle sums, the cross-check, the study.
//
// References: the bad-snapshot catalogue (tests/particles/bad_snapshots/, exact messages); the
// particle sums against an independent long-double brute-force loop with the Gaussian written out
// here (not kernel.cpp, not the cell list, not the solver's coefficients); the oracle column
// against Oracle::evaluate; the convergence order against the theory of the lattice midpoint rule.
#include "fsq/particles/crosscheck.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "fsq/particles/particle_sum.hpp"
#include "fsq/particles/snapshot.hpp"
#include "support/subprocess.hpp"

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const fs::path kSource = FSQ_SOURCE_DIR;

// ---- the reader ---------------------------------------------------------------------------------

TEST(Snapshot, ReadsTheSolversFormatWithVolumeFromMassAndDensity) {
  // fsq-sph's write_snapshot_csv header (lib/sph/fsq/sph/output.cpp)
  const auto s = fsq::parse_snapshot_text(
      "x,y,u,v,rho,p,m,gamma\n0.025,-0.025,1,2,1000,9564.75,2.5,0.99\n0.075,-0.025,0,0,1250,1,2.5,"
      "0.5\n",
      "solver.csv");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_TRUE(s.volume_from_mass);
  EXPECT_EQ(s.volume[0], 2.5 / 1000);
  EXPECT_EQ(s.volume[1], 2.5 / 1250);
  EXPECT_EQ(s.p[0], 9564.75);
  EXPECT_EQ(s.u[0], 1.0);
  EXPECT_EQ(s.v[0], 2.0);
  ASSERT_EQ(s.gamma.size(), 2u);
  EXPECT_EQ(s.gamma[1], 0.5);
  EXPECT_TRUE(s.gradp_x.empty());
  EXPECT_TRUE(s.ignored.empty());
  EXPECT_EQ(s.line[1], 3u);
}

TEST(Snapshot, QuotesCrlfSpacesAndAVolumeColumn) {
  const auto s = fsq::parse_snapshot_text(
      "\"x\" , \"y\",volume,p,u,v,gradp_x,gradp_y,divu,extra\r\n 1e-3 "
      ",+2,0.5,3,4,5,6,7,8,abc\r\n\r\n",
      "q.csv");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_FALSE(s.volume_from_mass);
  EXPECT_EQ(s.x[0], 1e-3);
  EXPECT_EQ(s.y[0], 2.0);
  EXPECT_EQ(s.gradp_y[0], 7.0);
  EXPECT_EQ(s.divu[0], 8.0);
  ASSERT_EQ(s.ignored.size(), 1u);  // an unknown column is not read, and said so
  EXPECT_EQ(s.ignored[0], "extra");
}

// Every case of tests/particles/bad_snapshots/ (README there): read (with NN.columns as the mapping
// when present) and checked against scene.json; the SnapshotError must be exactly NN.expected.
TEST(Snapshot, BadSnapshotCatalogue) {
  const fs::path dir = kSource / "tests" / "particles" / "bad_snapshots";
  const std::string scene = slurp(dir / "scene.json");
  std::vector<fs::path> cases;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".csv") cases.push_back(e.path());
  std::sort(cases.begin(), cases.end());
  EXPECT_GE(cases.size(), 28u);
  for (const auto& c : cases) {
    SCOPED_TRACE(c.filename().string());
    fs::path expected = c, columns = c;
    expected.replace_extension(".expected");
    columns.replace_extension(".columns");
    std::string want = slurp(expected);
    ASSERT_FALSE(want.empty());
    want.pop_back();  // the newline
    std::string map = fs::exists(columns) ? slurp(columns) : "";
    if (!map.empty()) map.pop_back();
    try {
      const auto s =
          fsq::parse_snapshot_text(slurp(c), c.filename().string(), fsq::parse_column_map(map));
      fsq::crosscheck_scene(scene, s);
      ADD_FAILURE() << "accepted";
    } catch (const fsq::SnapshotError& e) {
      EXPECT_EQ(std::string(e.what()), want);
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  }
}

// The import example: a ParaView CSV export of DualSPHysics 2-D data (x-z plane).
TEST(Snapshot, DualSPHysicsParaViewExportWithAColumnMapping) {
  const auto map =
      fsq::parse_column_map("x=Points:0,y=Points:2,p=Press,rho=Rhop,mass=Mass,u=Vel:0,v=Vel:2");
  const auto s = fsq::read_snapshot(
      (kSource / "tests/particles/data/dualsphysics_paraview.csv").string(), map);
  ASSERT_EQ(s.size(), 96u);
  EXPECT_TRUE(s.volume_from_mass);
  EXPECT_EQ(s.x[13], 0.015);
  EXPECT_EQ(s.y[13], -0.015);  // Points:2, the vertical of DualSPHysics' x-z plane
  EXPECT_EQ(s.p[13], 147.15);
  EXPECT_EQ(s.v[13], 0.0075);
  EXPECT_DOUBLE_EQ(s.volume[0], 0.1 / 1000.00779);
  EXPECT_EQ(s.ignored, (std::vector<std::string>{"Idp", "Vel:1", "Type", "Points:1"}));
  // without the mapping the file does not read: its columns are not fsq's names
  EXPECT_THROW(
      fsq::read_snapshot((kSource / "tests/particles/data/dualsphysics_paraview.csv").string()),
      fsq::SnapshotError);
  // and the cross-check runs on it: the continuous column is the oracle's
  const fsq::Scene scene = fsq::crosscheck_scene(
      slurp(kSource / "tests/particles/data/dualsphysics_paraview.scene.json"), s);
  const auto c = fsq::run_crosscheck(s, scene);
  EXPECT_TRUE(c.converged);
  const fsq::Oracle oracle(scene);
  const auto r = oracle.evaluate({s.x[40], s.y[40]});
  EXPECT_EQ(c.columns[0].spec.name, "Gamma");
  EXPECT_EQ(c.columns[0].continuous[40], r.gamma->value);
}

// ---- particle sums against a brute-force long-double loop
// -----------------------------------------

/// The paper's truncated Gaussian (eq. B1) and (dW/dr)/r, written out in long double.
struct BruteGaussian {
  long double h, b;
  long double norm() const {
    return 1.0L /
           (3.14159265358979323846264338327950288L * h * h * (1 - (1 + b * b) * std::exp(-b * b)));
  }
  long double W(long double r) const {
    return r < b * h ? (std::exp(-r * r / (h * h)) - std::exp(-b * b)) * norm() : 0;
  }
  long double F(long double r) const {
    return r < b * h ? -2 / (h * h) * std::exp(-r * r / (h * h)) * norm() : 0;
  }
};

struct Lattice {
  fsq::ParticleField f;
  double dx;
};

/// Square lattice (i dx, (j + 1/2) dx) of the box, with p and u polynomials.
Lattice lattice(double dx, double x0, double x1, double y0, double y1, double ymax) {
  Lattice L{{}, dx};
  for (long j = std::lround(std::floor(y0 / dx)); j <= std::lround(std::ceil(y1 / dx)); ++j)
    for (long i = std::lround(std::floor(x0 / dx)); i <= std::lround(std::ceil(x1 / dx)); ++i) {
      const double x = dx * double(i), y = dx * (double(j) + 0.5);
      if (y > ymax) continue;
      L.f.x.push_back(x);
      L.f.y.push_back(y);
      L.f.volume.push_back(dx * dx);
      L.f.p.push_back(-y * (1 + x + y));
      L.f.u.push_back(x * x + x * y + y * y);
      L.f.v.push_back(x * x - 2 * x * y + y * y);
    }
  return L;
}

fsq::Request all_particle_forms() {
  fsq::Request r;
  r.gamma = r.grad_gamma = r.p_mean = true;
  using G = fsq::GradientForm;
  using D = fsq::DivergenceForm;
  r.gradp = {G::std, G::B, G::S, G::C, G::D};
  r.divu = {D::B, D::C, D::D};
  return r;
}

TEST(ParticleSum, EveryFormEqualsABruteForceLongDoubleLoop) {
  const double h = 0.05, b = 3;
  const BruteGaussian K{h, b};
  // a lattice under the surface y = 0 at h/dx = 2; particles near the surface and deep
  const Lattice L = lattice(h / 2, -0.5, 0.5, -0.6, 0.0, 0.0);
  const auto& f = L.f;
  const fsq::ParticleSummation sums(f, fsq::make_kernel("gaussian", h, b));
  auto brute_gamma = [&](std::size_t i) {
    long double s = 0;
    for (std::size_t j = 0; j < f.size(); ++j)
      s +=
          K.W(std::hypot((long double)f.x[i] - f.x[j], (long double)f.y[i] - f.y[j])) * f.volume[j];
    return s;
  };
  std::vector<std::size_t> probes;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (std::abs(f.x[i] - 0.025) < 1e-12 && f.y[i] > -0.3) probes.push_back(i);  // a column
  ASSERT_GE(probes.size(), 10u);
  for (std::size_t i : probes) {
    SCOPED_TRACE(f.y[i]);
    const auto pv = sums.at_particle(i, all_particle_forms());
    const long double gi = brute_gamma(i);
    long double gg[2] = {0, 0}, pm = 0, g[5][2] = {}, d[3] = {};
    for (std::size_t j = 0; j < f.size(); ++j) {
      const long double dx = (long double)f.x[i] - f.x[j], dy = (long double)f.y[i] - f.y[j];
      const long double r = std::hypot(dx, dy);
      if (r >= b * h) continue;
      const long double V = f.volume[j], F = K.F(r) * V, W = K.W(r) * V;
      const long double gj = brute_gamma(j), pi = f.p[i], pj = f.p[j];
      pm += pj * W;
      gg[0] += F * dx, gg[1] += F * dy;
      const long double c[5] = {pj, pj + pi, pj / gi, pj / gi + pi / gj,
                                pj / gj + pi / gi};  // std B S C D
      for (int k = 0; k < 5; ++k) g[k][0] += c[k] * F * dx, g[k][1] += c[k] * F * dy;
      const long double du =
          ((long double)f.u[j] - f.u[i]) * dx + ((long double)f.v[j] - f.v[i]) * dy;
      const long double w[3] = {1, 1 / gj, 1 / gi};  // B C D
      for (int k = 0; k < 3; ++k) d[k] += w[k] * F * du;
    }
    // tolerance: double sums of ~110 terms of size |F V r| ~ 1/h against long double: 1e-13 of
    // the scale (the terms' sum of magnitudes), far above the ~1e-15 round-off, far below any
    // formula error
    const double scale_g = 40.0, tol = 1e-13;
    EXPECT_NEAR(pv.gamma, double(gi), tol);
    EXPECT_NEAR(pv.p_mean, double(pm), tol);
    for (int c = 0; c < 2; ++c) EXPECT_NEAR(pv.grad_gamma[c], double(gg[c]), tol * scale_g);
    for (int k = 0; k < 5; ++k)
      for (int c = 0; c < 2; ++c)
        EXPECT_NEAR(pv.gradp[k].second[c], double(g[k][c]), tol * scale_g) << k;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(pv.divu[k].second, double(d[k]), tol * scale_g) << k;
    EXPECT_EQ(sums.gamma_at(i), pv.gamma);
  }
}

TEST(ParticleSum, GammaOfAFullLatticeDeepInTheFluidIsOne) {
  // Gamma of a full lattice tends to 1 as the lattice sum of W tends to its integral; the error
  // falls fast (the Gaussian is smooth inside; its kink at r = delta sets it, a lattice-point
  // term of the support circle, erratic in dx): measured at this particle 3.2e-7 at h/dx = 8 (there
  // lattice points lie on the circle r = 24 dx), at off-lattice points 4e-6 (h/dx = 2) and 4e-9
  // (h/dx = 8) (fsq crosscheck --study). The bounds are about 3x the worst of these.
  const double h = 0.05;
  for (const auto& [ratio, bound] : {std::pair{2.0, 1.5e-5}, std::pair{8.0, 1e-6}}) {
    const Lattice L = lattice(h / ratio, -0.4, 0.4, -0.4, 0.4, 1.0);
    const fsq::ParticleSummation sums(L.f, fsq::make_kernel("gaussian", h, 3));
    std::size_t centre = 0;
    for (std::size_t i = 0; i < L.f.size(); ++i)
      if (std::hypot(L.f.x[i], L.f.y[i]) < std::hypot(L.f.x[centre], L.f.y[centre])) centre = i;
    const auto pv = sums.at_particle(centre, fsq::Request{});
    EXPECT_NEAR(pv.gamma, 1.0, bound) << ratio;
    // grad Gamma vanishes by the lattice's symmetry about the particle (round-off, 1e-12/h)
    EXPECT_NEAR(pv.grad_gamma[0], 0.0, 1e-12 / h);
  }
}

// ---- the cross-check ----------------------------------------------------------------------------

fsq::Snapshot lattice_snapshot(double dx) {
  const Lattice L = lattice(dx, -0.3, 0.3, -0.4, 0.0, 0.0);
  fsq::Snapshot s;
  s.source = "lattice";
  s.x = L.f.x, s.y = L.f.y, s.volume = L.f.volume, s.p = L.f.p, s.u = L.f.u, s.v = L.f.v;
  for (std::size_t i = 0; i < s.size(); ++i) s.line.push_back(i + 2), s.gamma.push_back(0.5);
  return s;
}

// An identity check, not accuracy evidence: the crosscheck's columns against the same calls it
// makes (Oracle::evaluate, the particle sums) and the split particle - exact = smoothing +
// discretisation, which holds by construction; it checks the plumbing of fsq crosscheck.
TEST(Crosscheck, OracleColumnIsOracleEvaluateAndTheSplitAddsUpIdentity) {
  const std::string scene_text = R"J({"kernel": {"type": "gaussian", "h": 0.05, "b": 3},
    "surface": {"type": "flat"}, "p": "-y*(1 + x + y)", "u": ["x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"],
    "quantities": ["Gamma", "gradGamma", "p", "gradp:std,B,S,C,D,full", "divu:full,B,S,C,D,raw"]})J";
  fsq::Snapshot s = lattice_snapshot(0.05 / 1.33);
  // keep the particles within 2 delta of x = 0: the others see the box's sides
  fsq::Snapshot near;
  near.source = s.source;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (std::abs(s.x[i]) < 0.02 && s.y[i] > -0.25) {
      for (auto [to, from] : {std::pair{&near.x, &s.x},
                              {&near.y, &s.y},
                              {&near.volume, &s.volume},
                              {&near.p, &s.p},
                              {&near.u, &s.u},
                              {&near.v, &s.v},
                              {&near.gamma, &s.gamma}})
        to->push_back((*from)[i]);
      near.line.push_back(s.line[i]);
    }
  ASSERT_GE(near.size(), 5u);
  const fsq::Scene scene = fsq::crosscheck_scene(scene_text, near);
  const auto c = fsq::run_crosscheck(near, scene);
  EXPECT_TRUE(c.converged);
  EXPECT_NE(std::find(c.notes.begin(), c.notes.end(),
                      "divu:raw is not compared (not a particle form; continuously raw = full)"),
            c.notes.end());
  fsq::Scene oscene = scene;
  oscene.request = fsq::oracle_request(scene.request);
  const fsq::Oracle oracle(oscene);
  const fsq::ParticleSummation sums(
      fsq::ParticleField{near.x, near.y, near.volume, near.p, near.u, near.v}, scene.kernel);
  for (std::size_t i = 0; i < near.size(); ++i) {
    const auto r = oracle.evaluate({near.x[i], near.y[i]});
    const auto pv = sums.at_particle(i, fsq::particle_request(scene.request));
    for (const auto& col : c.columns) {
      SCOPED_TRACE(col.spec.name);
      EXPECT_EQ(col.continuous[i], fsq::continuous_value(col.spec, r));  // the same computation
      EXPECT_EQ(col.exact[i], fsq::exact_value(col.spec, r));
      EXPECT_EQ(col.particle[i], fsq::particle_value(col.spec, pv, r));
      // the split: particle - exact = smoothing + discretisation, to the rounding of two sums
      const double sm = col.continuous[i] - col.exact[i], di = col.particle[i] - col.continuous[i];
      EXPECT_NEAR(col.particle[i] - col.exact[i], sm + di,
                  4e-16 * (std::abs(col.particle[i]) + std::abs(col.exact[i]) +
                           std::abs(col.continuous[i])));
    }
    // named values against the PointResult itself
    EXPECT_EQ(c.columns[0].continuous[i], r.gamma->value);
    EXPECT_EQ(c.depth[i], -near.y[i]);
  }
  // full = std (particles) + the oracle's surface term; on a flat surface with p = 0 there that
  // term vanishes, so full and std agree to the quadrature of a zero
  const auto col = [&](const std::string& n) {
    return *std::find_if(c.columns.begin(), c.columns.end(),
                         [&](const auto& cc) { return cc.spec.name == n; });
  };
  for (std::size_t i = 0; i < near.size(); ++i)
    EXPECT_NEAR(col("gradp_full_y").particle[i], col("gradp_std_y").particle[i], 1e-12);
  // the code's own value (Gamma = 0.5 in this fake snapshot) is carried through
  EXPECT_EQ(col("Gamma").code.size(), near.size());
  const auto summary = fsq::summarise(c);
  std::size_t counted = 0;
  for (const auto& band : summary[0].bands) counted += band.count;
  EXPECT_EQ(counted, near.size());         // every particle is in one band
  EXPECT_EQ(summary[0].bands.size(), 7u);  // [0, 0.5h) ... [2.5h, 3h), beyond delta = 3h
}

TEST(Crosscheck, AParticleOutsideTheFluidIsAnErrorNamingIt) {
  fsq::Snapshot s = lattice_snapshot(0.05);
  s.y[3] = 1e-3;
  try {
    fsq::crosscheck_scene(R"({"kernel": {"type": "gaussian", "h": 0.05}, "quantities": ["Gamma"]})",
                          s);
    ADD_FAILURE() << "accepted";
  } catch (const fsq::SnapshotError& e) {
    EXPECT_NE(std::string(e.what()).find("lattice:5: particle 4 at"), std::string::npos)
        << e.what();
  }
}

// ---- the convergence study ----------------------------------------------------------------------

TEST(Crosscheck, DiscretisationErrorOfTheSurfaceLayerIsSecondOrder) {
  // Theory: the lattice is a product midpoint rule whose top row lies dx/2 under the surface, so
  // the boundary costs O(dx^2) (Euler-Maclaurin: the midpoint rule's endpoint term); the kernel's
  // kink (W) or jump (grad W, the truncated Gaussian has W'(delta) != 0) on the support circle adds
  // an erratic O(dx^{3/2})-like lattice-point term of small amplitude. Measured over h/dx = 2, 4,
  // 8: 1.9 - 2.1 for Gamma, grad p (std, B, S, C, D) and div u (B, C, D) in the layer
  // (docs/crosscheck.md). The asserted window [1.6, 2.5] says "second order" and fails for first
  // order or a wrong form.
  const fsq::Scene scene =
      fsq::parse_scene_text(R"J({"kernel": {"type": "gaussian", "h": 0.05, "b": 3},
    "surface": {"type": "flat"}, "points": [[0.0185, -0.0125], [0.0185, -0.0375], [0.0185, -0.075]],
    "p": "-y*(1 + x + y)", "u": ["x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"],
    "quantities": ["Gamma", "gradp:std,B,S,C,D", "divu:B,C,D"]})J");
  const auto r = fsq::convergence_study("flat", scene, scene.points, {2, 4, 8});
  ASSERT_EQ(r.rows.size(), 3u);
  for (std::size_t c = 0; c < r.columns.size(); ++c) {
    SCOPED_TRACE(r.columns[c]);
    if (r.columns[c].ends_with("_x")) continue;  // x-components: small and erratic (the kink term)
    EXPECT_GE(r.order[c], 1.6);
    EXPECT_LE(r.order[c], 2.5);
    EXPECT_LT(r.rows[2].error[c], r.rows[0].error[c] / 10);  // and it does fall: 16x in theory
  }
  EXPECT_EQ(r.limit[0], fsq::Oracle(scene).evaluate(scene.points[0]).gamma->value);  // the limit
}

// ---- the command
// ---------------------------------------------------------------------------------

TEST(CrosscheckCli, ExitCodesOutputsAndOneLineErrors) {
  const std::string dir = (kSource / "tests/particles/bad_snapshots").string();
  const auto bad = fsq_test::run_fsq_args(
      {"crosscheck", dir + "/09_text_in_number.csv", dir + "/scene.json"}, "crosscheck_bad");
  EXPECT_EQ(bad.exit.code, 1);
  EXPECT_EQ(bad.err, "fsq crosscheck: " + dir +
                         "/09_text_in_number.csv:3:19: column 'p': '0.02abc' is not a number\n");
  EXPECT_TRUE(bad.out.empty());
  const std::string csv = fsq_test::temp_path("crosscheck_dualsphysics.csv");
  const auto ok = fsq_test::run_fsq_args(
      {"crosscheck", (kSource / "tests/particles/data/dualsphysics_paraview.csv").string(),
       (kSource / "tests/particles/data/dualsphysics_paraview.scene.json").string(), "--columns",
       "x=Points:0,y=Points:2,p=Press,rho=Rhop,mass=Mass,u=Vel:0,v=Vel:2", "--json", "-o", csv},
      "crosscheck_ok");
  EXPECT_EQ(ok.exit.code, 0) << ok.err;
  const auto j = nlohmann::json::parse(ok.out);
  EXPECT_EQ(j["particles"], 96);
  std::size_t counted = 0;
  for (const auto& band : j["columns"][0]["bands"]) counted += band["count"].get<std::size_t>();
  EXPECT_EQ(counted, 96u);
  const std::string table = fsq_test::read_text(csv);
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 97);  // header + every particle
  const auto missing = fsq_test::run_fsq_args(
      {"crosscheck", "/nonexistent.csv", dir + "/scene.json"}, "crosscheck_missing");
  EXPECT_EQ(missing.exit.code, 1);
  EXPECT_EQ(missing.err, "fsq crosscheck: /nonexistent.csv: cannot read the snapshot file\n");
}

}  // namespace
