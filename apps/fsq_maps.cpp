#include "fsq_maps.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "fsq/paper/maps.hpp"
#include "fsq_figures.hpp"

namespace fsq_app {
namespace {

void write_file(const std::filesystem::path& path, const std::string& text) {
  const auto tmp = std::filesystem::path(path.string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write '" + tmp.string() + "'");
    out << text;
  }
  std::filesystem::rename(tmp, path);  // no half-written file if interrupted
}

}  // namespace

int run_maps(const MapsOptions& opt) {
  namespace fs = std::filesystem;
  try {
    fs::create_directories(opt.out_dir);
    fs::create_directories(opt.data_dir);
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::string> scripts;
    for (const auto& spec : fsq::maps::standard_maps(opt.b, opt.n)) {
      const auto grid = fsq::maps::evaluate(spec);
      const fs::path csv = fs::path(opt.data_dir) / (spec.name + ".csv");
      const fs::path gp = fs::path(opt.out_dir) / (spec.name + ".gp");
      write_file(csv, fsq::maps::to_csv(spec, grid));
      const fs::path data_from_out =
          fs::relative(fs::absolute(opt.data_dir), fs::absolute(opt.out_dir));
      write_file(gp, fsq::maps::to_gnuplot(spec, data_from_out.generic_string()));
      std::fprintf(stderr, "fsq maps: %s (%d x %d points, largest estimate %.1e)\n",
                   csv.string().c_str(), spec.n, spec.n, grid.worst_error);
      scripts.push_back(gp.string());
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "fsq maps: computed in %.2f s\n", seconds);
    if (!opt.render) return 0;
    std::string vars = "datadir='";
    vars.append(opt.data_dir).append("'; outdir='").append(opt.out_dir).append("'");
    if (!run_gnuplot(vars, scripts)) {
      std::fprintf(stderr,
                   "fsq maps: gnuplot failed (is it installed?); CSV and .gp are written\n");
      return 3;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsq maps: %s\n", e.what());
    return 1;
  }
}

}  // namespace fsq_app
