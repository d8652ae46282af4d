// fsq-sph: runs a 2-D weakly compressible SPH scene (docs/solver.md lists the scene fields).
//   fsq-sph scenes/sph/dam_break.json [--out DIR] [--t-end T] [--formulation B,C] [--dx DX]
// Writes DIR/series.csv and DIR/snapshot_NNNN.{csv,vtp}; progress on stderr.
// Exit codes: 0 done, 1 bad input, 3 the run stopped (NaN or blow-up; the reason is printed).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "fsq/sph/output.hpp"
#include "fsq/sph/solver.hpp"

namespace {

using namespace fsq::sph;

void progress(double t, double t_end, double dt, long steps, bool done) {
  const int width = 30;
  const double f = std::min(t / t_end, 1.0);
  const int filled = static_cast<int>(f * width);
  std::fprintf(stderr, "\r[%.*s%*s] %5.1f%%  t = %.4g  dt = %.3g  steps = %ld%s", filled,
               "==============================", width - filled, "", 100 * f, t, dt, steps,
               done ? "\n" : "");
  std::fflush(stderr);
}

class SnapshotWriter {
 public:
  explicit SnapshotWriter(const Scene& s) : scene_(s) {}
  void write(const Solver& solver) {
    char base[64];
    std::snprintf(base, sizeof base, "snapshot_%04d", count_++);
    const auto path = std::filesystem::path(scene_.output.dir) / base;
    const Cloud c = solver.cloud_now();
    if (scene_.output.csv) write_snapshot_csv(path.string() + ".csv", c);
    if (scene_.output.vtp) write_snapshot_vtp(path.string() + ".vtp", c, solver.time());
  }

 private:
  const Scene& scene_;
  int count_ = 0;
};

int run(const Scene& scene, bool quiet) {
  std::filesystem::create_directories(scene.output.dir);
  Solver solver(scene);
  std::fprintf(
      stderr, "fsq-sph: %s, %ld particles, formulation %s, kernel %s h = %.4g, c0 = %.4g\n",
      scene.name.c_str(), static_cast<long>(solver.state().size()),
      scene.formulation.name().c_str(), scene.kernel_type.c_str(), scene.h(), scene.eos.c0);
  SeriesWriter series((std::filesystem::path(scene.output.dir) / "series.csv").string(),
                      scene.output.probes.size());
  SnapshotWriter snaps(scene);
  const auto& o = scene.output;
  double next_series = 0, next_snap = o.snapshot_every > 0 ? 0 : scene.t_end;
  snaps.write(solver);
  auto last_print = std::chrono::steady_clock::now();
  double dt = 0;
  while (true) {
    if (solver.time() >= next_series - 1e-12 * scene.t_end) {
      Diagnostics d = solver.diagnostics();
      d.dt = dt;
      series.write(d);
      next_series = o.series_every > 0 ? next_series + o.series_every : 0;
    }
    if (auto why = solver.failure()) {
      progress(solver.time(), scene.t_end, dt, solver.steps(), true);
      std::fprintf(stderr, "fsq-sph: run stopped: %s\n", why->c_str());
      snaps.write(solver);
      return 3;
    }
    if (solver.time() >= scene.t_end * (1 - 1e-12)) break;
    if (o.snapshot_every > 0 && solver.time() >= next_snap - 1e-12 * scene.t_end) {
      if (solver.time() > 0) snaps.write(solver);
      next_snap += o.snapshot_every;
    }
    double limit = scene.t_end - solver.time();
    if (o.series_every > 0) limit = std::min(limit, next_series - solver.time());
    if (o.snapshot_every > 0) limit = std::min(limit, next_snap - solver.time());
    try {
      dt = solver.step(std::max(limit, 1e-300));
    } catch (const std::runtime_error& e) {  // e.g. a NaN position inside an RK4 stage
      std::fprintf(stderr, "\nfsq-sph: run stopped: %s at t = %g\n", e.what(), solver.time());
      snaps.write(solver);
      return 3;
    }
    const auto now = std::chrono::steady_clock::now();
    if (!quiet && now - last_print > std::chrono::milliseconds(250)) {
      progress(solver.time(), scene.t_end, dt, solver.steps(), false);
      last_print = now;
    }
  }
  if (!quiet) progress(solver.time(), scene.t_end, dt, solver.steps(), true);
  snaps.write(solver);
  std::fprintf(stderr, "fsq-sph: done, %ld steps, %.3g pair interactions, output in %s\n",
               solver.steps(), double(solver.pair_interactions()), scene.output.dir.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "fsq-sph: 2-D weakly compressible SPH with the operator pairs of Colagrossi, "
      "Antuono & Le Touze (2009), Table II"};
  std::string scene_path, out_dir, formulation;
  double t_end = 0, dx = 0;
  bool quiet = false;
  app.add_option("scene", scene_path, "scene JSON file (see docs/solver.md)")->required();
  app.add_option("--out", out_dir, "output directory (overrides output.dir)");
  app.add_option("--t-end", t_end, "end time (overrides time.end)");
  app.add_option("--dx", dx, "particle spacing (overrides dx)");
  app.add_option("--formulation", formulation,
                 "div,grad pair, e.g. B,C (overrides formulation); div B|C|D, grad std|B|S|C|D");
  app.add_flag("--quiet", quiet, "no progress bar");
  CLI11_PARSE(app, argc, argv);
  try {
    nlohmann::json j;
    {
      std::ifstream in(scene_path);
      if (!in) throw SceneError("scene: cannot open '" + scene_path + "'");
      try {
        j = nlohmann::json::parse(in, nullptr, true, true);
      } catch (const nlohmann::json::parse_error& e) {
        throw SceneError("scene: '" + scene_path + "' is not valid JSON (" + e.what() + ")");
      }
    }
    if (!formulation.empty()) j["formulation"] = formulation;
    if (dx > 0) j["dx"] = dx;
    if (t_end > 0) j["time"]["end"] = t_end;
    if (!out_dir.empty()) j["output"]["dir"] = out_dir;
    return run(parse_scene(j), quiet);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsq-sph: error: %s\n", e.what());
    return 1;
  }
}
