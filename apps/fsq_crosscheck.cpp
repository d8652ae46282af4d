// `fsq crosscheck`: see fsq_crosscheck.hpp and lib/fsq/particles/crosscheck.hpp.
#include "fsq_crosscheck.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "fsq/numerics/format.hpp"
#include "fsq/particles/crosscheck.hpp"
#include "fsq/particles/vtp.hpp"
#include "fsq_figures.hpp"

namespace fsq_app {
namespace {

namespace fs = std::filesystem;

/// The parts appended in turn (GCC 12 warns falsely with -Wrestrict on "literal" + std::string).
std::string cat(std::initializer_list<std::string> parts) {
  std::string out;
  for (const auto& p : parts) out.append(p);
  return out;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw fsq::SceneError(cat({"cannot read scene file '", fsq::printable(path, 1000), "'"}));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file(const fs::path& path, const std::string& text) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  if (!out) throw fsq::SceneError(cat({"cannot write '", path.string(), "'"}));
  out << text;
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  q.append(s).append("'");
  return q;
}

/// Text for gnuplot's enhanced mode inside single quotes: '_' and '^' literal.
std::string gp_text(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '_' || c == '^') out.push_back('\\');
    out.push_back(c);
  }
  return out;
}

/// The picture of both errors against depth: PNG at `png`, the data and the script beside it.
bool plot_errors(const fsq::Crosscheck& c, const std::optional<fsq::Region>& region,
                 const fs::path& png, bool render) {
  const fs::path data = fs::path(png).replace_extension(".dat"),
                 script = fs::path(png).replace_extension(".gp");
  std::ostringstream d;
  fsq::write_error_blocks(d, c, region);
  write_file(data, d.str());
  std::ostringstream gp;
  gp << "# fsq crosscheck: |smoothing| and |discretisation| error against depth (written by fsq)\n"
     << "set terminal pngcairo size 1400,560 font ',10'\nset output " << quoted(png.string())
     << "\n"
     << "set multiplot layout 1,2 title " << quoted(gp_text(cat({"fsq crosscheck: ", c.source})))
     << "\n"
     << "set logscale y\nset format y '10^{%L}'\nset xlabel 'depth / h'\nset key outside right "
        "font ',8'\n"
     << "set arrow from " << c.delta / c.h << ", graph 0 to " << c.delta / c.h
     << ", graph 1 nohead dt 2\n"
     << "names = '";
  for (const auto& col : c.columns) gp << gp_text(col.spec.name) << ' ';
  gp << "'\nset title 'smoothing error: continuous - exact'\n"
     << "plot for [k=0:" << c.columns.size() - 1 << "] " << quoted(data.string())
     << " index k using 1:($2 > 0 ? $2 : 1/0) with points pt 7 ps 0.4 title word(names, k+1)\n"
     << "set title 'discretisation error: particle - continuous'\n"
     << "plot for [k=0:" << c.columns.size() - 1 << "] " << quoted(data.string())
     << " index k using 1:($3 > 0 ? $3 : 1/0) with points pt 7 ps 0.4 title word(names, k+1)\n"
     << "unset multiplot\n";
  write_file(script, gp.str());
  return !render || run_gnuplot("", {script.string()});
}

int run_snapshot(const CrosscheckOptions& opt) {
  fsq::Snapshot snapshot = fsq::read_snapshot(
      opt.snapshot, opt.columns.empty() ? fsq::ColumnMap{} : fsq::parse_column_map(opt.columns));
  if (!opt.shift.empty() && opt.shift.size() != 2) throw fsq::SceneError("--shift: expected DX,DY");
  if (!opt.region.empty() && opt.region.size() != 4)
    throw fsq::SceneError("--region: expected X0,X1,Y0,Y1");
  if (!opt.shift.empty()) fsq::shift_snapshot(snapshot, opt.shift[0], opt.shift[1]);
  const fsq::Scene scene = fsq::crosscheck_scene(read_text(opt.scene), snapshot);
  fsq::Crosscheck c = fsq::run_crosscheck(snapshot, scene);
  std::optional<fsq::Region> region;
  if (!opt.region.empty()) {
    region = fsq::Region{opt.region[0], opt.region[1], opt.region[2], opt.region[3]};
    std::size_t n = 0;
    for (std::size_t i = 0; i < c.x.size(); ++i) n += region->contains(c.x[i], c.y[i]);
    char note[200];
    std::snprintf(
        note, sizeof note,
        "summary over the %zu of %zu particles in x in [%g, %g], y in [%g, %g] (--region; "
        "every particle enters the sums and the per-particle CSV)",
        n, c.x.size(), region->x0, region->x1, region->y0, region->y1);
    c.notes.push_back(note);
  }
  if (!opt.shift.empty()) {
    char note[120];
    std::snprintf(note, sizeof note, "positions shifted by (%g, %g) (--shift)", opt.shift[0],
                  opt.shift[1]);
    c.notes.push_back(note);
  }
  const auto summary = fsq::summarise(c, region);
  if (opt.json)
    std::cout << fsq::summary_json(c, summary).dump(1) << '\n';
  else
    std::cout << fsq::summary_markdown(c, summary);
  if (!opt.output.empty()) {
    std::ostringstream table;
    if (opt.output.ends_with(".vtp"))
      fsq::write_crosscheck_vtp(table, c);
    else
      fsq::write_crosscheck_csv(table, c);
    write_file(opt.output, table.str());
  }
  int status = c.converged ? 0 : 2;
  if (!c.converged) std::fprintf(stderr, "fsq crosscheck: an oracle value missed its tolerance\n");
  if (!opt.plot.empty() && !plot_errors(c, region, opt.plot, opt.render)) {
    std::fprintf(stderr,
                 "fsq crosscheck: gnuplot failed (is it installed?); data and .gp are written\n");
    status = 3;
  }
  return status;
}

/// The study's scenes: h = 0.05 (Gaussian, b = 3), quadratic fields that vanish (p) or are
/// divergence-free (u) nowhere special; probes at depths 0.25, 0.75, 1.5, 2.5 h (the layer) and
/// 4.5 h (beyond delta = 3h), off the lattice's symmetry lines.
std::vector<fsq::StudyResult> run_study_cases(const std::vector<double>& ratios) {
  const double h = 0.05;
  auto probes_text = [&](auto&& point) {
    std::string t = "[";
    for (double d : {0.25, 0.75, 1.5, 2.5}) {
      const auto x = point(d * h);
      t.append(t.size() > 1 ? ", " : "")
          .append(cat({"[", std::to_string(x[0]), ", ", std::to_string(x[1]), "]"}));
    }
    return t.append("]");
  };
  auto flat_point = [&](double d) { return std::array<double, 2>{0.37 * h, -d}; };
  const double angle = 0.7, R = 1.0;
  auto drop_point = [&](double d) {
    return std::array<double, 2>{(R - d) * std::cos(angle), (R - d) * std::sin(angle)};
  };
  const std::string kernel = R"("kernel": {"type": "gaussian", "h": 0.05, "b": 3}, )";
  const std::string flat_fields =
      R"J("p": "-y*(1 + x + y)", "u": ["x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"],
         "quantities": ["Gamma", "gradGamma", "p", "gradp:std,B,S,C,D,full", "divu:full,B,S,C,D"])J";
  const std::string drop_fields =
      R"("p": "1 - x^2 - y^2", "u": ["x + 0.5*y", "-y + x^2"],
         "quantities": ["Gamma", "gradGamma", "p", "gradp:std,B,S,full", "divu:full,B,S,D"])";
  struct Case {
    std::string name, scene;
  };
  const std::vector<Case> cases = {
      {"flat, surface layer (depth 0.25-2.5 h)",
       cat({"{", kernel, R"("surface": {"type": "flat"}, "points": )", probes_text(flat_point),
            ", ", flat_fields, "}"})},
      {"flat, interior (depth 4.5 h)",
       cat({"{", kernel, R"("surface": {"type": "flat"}, "points": [[)", std::to_string(0.37 * h),
            ", ", std::to_string(-4.5 * h), "]], ", flat_fields, "}"})},
      {"drop R = 1, surface layer (depth 0.25-2.5 h)",
       cat({"{", kernel,
            R"("surface": {"type": "disc", "center": [0, 0], "radius": 1, "fluid": "inside"}, "points": )",
            probes_text(drop_point), ", ", drop_fields, "}"})},
  };
  std::vector<fsq::StudyResult> out;
  for (const auto& c : cases) {
    const fsq::Scene scene = fsq::parse_scene_text(c.scene);
    std::fprintf(stderr, "fsq crosscheck --study: %s\n", c.name.c_str());
    out.push_back(fsq::convergence_study(c.name, scene, scene.points, ratios));
  }
  return out;
}

bool plot_study(const std::vector<fsq::StudyResult>& results, const fs::path& png, bool render) {
  const fs::path data = fs::path(png).replace_extension(".dat"),
                 script = fs::path(png).replace_extension(".gp");
  std::ostringstream d, gp;
  d.precision(6);
  gp << "# fsq crosscheck --study: discretisation error against dx/h (written by fsq)\n"
     << "set terminal pngcairo size 1500,520 font ',10'\nset output " << quoted(png.string())
     << "\n"
     << "set multiplot layout 1," << results.size()
     << " title 'fsq crosscheck --study: max |particle - continuous|, h fixed, dx/h -> 0 "
        "(lattice)'\n"
     << "set logscale xy\nset format y '10^{%L}'\nset xlabel 'dx / h'\nset key top left font "
        "',7'\n";
  std::size_t block = 0;
  for (const auto& r : results) {
    gp << "set title " << quoted(r.name) << "\nplot ";
    for (std::size_t c = 0; c < r.columns.size(); ++c, ++block) {
      d << "# " << r.name << ": " << r.columns[c] << "\n";
      for (const auto& row : r.rows) d << 1.0 / row.h_over_dx << ' ' << row.error[c] << '\n';
      d << "\n\n";
      gp << (c ? ", " : "") << quoted(data.string()) << " index " << block
         << " using 1:($2 > 0 ? $2 : 1/0) with linespoints title '" << gp_text(r.columns[c])
         << " (order " << fsq::format_number("%.2f", r.order[c]) << ")'";
    }
    gp << ", 0.05*x**2 dt 2 lc 'black' title 'dx^2'\n";
  }
  gp << "unset multiplot\n";
  write_file(data, d.str());
  write_file(script, gp.str());
  return !render || run_gnuplot("", {script.string()});
}

int run_study(const CrosscheckOptions& opt) {
  for (double r : opt.ratios)
    if (!(r >= 1 && r <= 64)) throw fsq::SceneError("--ratios: h/dx must be in [1, 64]");
  const auto results = run_study_cases(opt.ratios);
  if (opt.json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& r : results) j.push_back(fsq::to_json(r));
    std::cout << j.dump(1) << '\n';
  } else {
    std::cout << "fsq crosscheck --study: Gaussian h = 0.05, b = 3; square lattice, volumes dx^2; "
                 "order = least-squares slope of log error vs log dx over h/dx >= 2\n"
              << fsq::study_markdown(results);
  }
  if (!opt.plot.empty() && !plot_study(results, opt.plot, opt.render)) {
    std::fprintf(stderr,
                 "fsq crosscheck: gnuplot failed (is it installed?); data and .gp are written\n");
    return 3;
  }
  return 0;
}

}  // namespace

int run_crosscheck(const CrosscheckOptions& opt) {
  try {
    if (opt.study) return run_study(opt);
    if (opt.snapshot.empty() || opt.scene.empty())
      throw fsq::SceneError("crosscheck: give SNAPSHOT.csv SCENE.json (or --study)");
    return run_snapshot(opt);
  } catch (const fsq::SnapshotError& e) {
    std::fprintf(stderr, "fsq crosscheck: %s\n", e.what());
    return 1;
  } catch (const fsq::SceneError& e) {
    std::fprintf(stderr, "fsq crosscheck: %s\n", e.what());
    return 1;
  }
}

}  // namespace fsq_app
