// Output and stopping of fsq-sph: the snapshot CSV and VTK files hold the cloud's values (read
// back and compared bitwise: they are written with 17 digits), the series CSV has one field per
// header column, and a state with a NaN or a density far from rho0 is reported with the reason.
#include "fsq/sph/output.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "fsq/sph/validation.hpp"

namespace fsq::sph {
namespace {

/// A small standing wave (Delta x = 0.1: 50 particles and their wall ghosts) after two steps, so
/// that u, v, rho and p vary.
Solver small_tank() {
  Solver s(
      scene_file(std::string(FSQ_SOURCE_DIR) + "/scenes/sph/standing_wave.json", {{"dx", 0.1}}));
  s.step(1.0);
  s.step(1.0);
  return s;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, sep);) out.push_back(f);
  return out;
}

std::filesystem::path temp_dir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   std::string("fsq_sph_")
                       .append(::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(Output, SnapshotCsvHoldsTheCloud) {
  const Solver s = small_tank();
  const Cloud c = s.cloud_now();
  const auto path = temp_dir() / "snapshot.csv";
  write_snapshot_csv(path.string(), c);
  std::ifstream in(path);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "x,y,u,v,rho,p,m,gamma");
  const Array* cols[] = {&c.x, &c.y, &c.u, &c.v, &c.rho, &c.p, &c.m, &c.gamma};
  Eigen::Index i = 0;
  for (; std::getline(in, line); ++i) {
    ASSERT_LT(i, c.n_fluid);
    const auto f = split(line, ',');
    ASSERT_EQ(f.size(), 8u) << line;
    for (int k = 0; k < 8; ++k) EXPECT_EQ(std::stod(f[k]), (*cols[k])[i]) << "row " << i;
  }
  EXPECT_EQ(i, c.n_fluid);         // fluid rows only, no ghosts
  EXPECT_GT(c.size(), c.n_fluid);  // there were ghosts to leave out
}

TEST(Output, SnapshotVtpHoldsTheCloud) {
  const Solver s = small_tank();
  const Cloud c = s.cloud_now();
  const auto path = temp_dir() / "snapshot.vtp";
  write_snapshot_vtp(path.string(), c, s.time());
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("NumberOfPoints=\"" + std::to_string(c.n_fluid) + "\""), std::string::npos);
  EXPECT_NE(text.rfind("</VTKFile>"), std::string::npos);
  // Each named array: the numbers between its opening tag and </DataArray>.
  auto array = [&](const std::string& name) {
    const auto tag = text.find("Name=\"" + name + "\"");
    EXPECT_NE(tag, std::string::npos) << name;
    const auto begin = text.find('>', tag) + 1, end = text.find("</DataArray>", begin);
    std::stringstream ss(text.substr(begin, end - begin));
    std::vector<double> v;
    for (double d; ss >> d;) v.push_back(d);
    return v;
  };
  const std::vector<double> p = array("p"), rho = array("rho"), vel = array("velocity");
  ASSERT_EQ(p.size(), std::size_t(c.n_fluid));
  ASSERT_EQ(rho.size(), std::size_t(c.n_fluid));
  ASSERT_EQ(vel.size(), 3 * std::size_t(c.n_fluid));
  for (Eigen::Index i = 0; i < c.n_fluid; ++i) {
    EXPECT_EQ(p[i], c.p[i]);
    EXPECT_EQ(rho[i], c.rho[i]);
    EXPECT_EQ(vel[3 * i], c.u[i]);
    EXPECT_EQ(vel[3 * i + 1], c.v[i]);
  }
}

TEST(Output, SeriesRowsMatchTheHeader) {
  Solver s = small_tank();
  const auto path = temp_dir() / "series.csv";
  {
    SeriesWriter w(path.string(), 2);
    Diagnostics d = s.diagnostics();
    d.probe_p = {1.0, 2.0};
    w.write(d);
  }
  std::ifstream in(path);
  std::string header, row;
  ASSERT_TRUE(std::getline(in, header));
  ASSERT_TRUE(std::getline(in, row));
  const auto h = split(header, ','), r = split(row, ',');
  ASSERT_EQ(h.size(), 18u);
  ASSERT_EQ(r.size(), h.size());
  EXPECT_EQ(h[9], "energy");
  const Diagnostics d = s.diagnostics();
  EXPECT_EQ(std::stod(r[0]), d.t);
  EXPECT_EQ(std::stod(r[2]), d.mass);
  EXPECT_DOUBLE_EQ(std::stod(r[9]), d.energy());
  EXPECT_EQ(std::stod(r[17]), 2.0);
}

// The stop reasons: a NaN anywhere in the state, and |rho/rho0 - 1| > 0.5.
TEST(Stop, NaNAndDensityBlowUpAreReported) {
  const Solver ok = small_tank();
  EXPECT_FALSE(ok.failure());

  State nan_state = ok.state();
  nan_state.v[7] = std::numeric_limits<double>::quiet_NaN();
  const Solver nan(ok.scene(), nan_state, ok.mass());
  ASSERT_TRUE(nan.failure());
  EXPECT_NE(nan.failure()->find("NaN"), std::string::npos) << *nan.failure();
  EXPECT_NE(nan.failure()->find("particle 7"), std::string::npos) << *nan.failure();

  State dense = ok.state();
  dense.rho[3] = 1.6 * ok.scene().eos.rho0;
  const Solver blow(ok.scene(), dense, ok.mass());
  ASSERT_TRUE(blow.failure());
  EXPECT_NE(blow.failure()->find("density blow-up: particle 3"), std::string::npos)
      << *blow.failure();

  // A NaN met inside a step (here: a NaN velocity moves the particle to a NaN position in the
  // first RK4 stage) stops a recorded run with the reason instead of an exception.
  Solver stepping(ok.scene(), nan_state, ok.mass());
  const Recording r = run_recorded(stepping, 1e-3);
  ASSERT_TRUE(r.failure);
  EXPECT_NE(r.failure->find("non-finite"), std::string::npos) << *r.failure;
}

}  // namespace
}  // namespace fsq::sph
