// fsq_sharpness: how close fsq's error estimates are to its true errors, against every
// independent reference file of reference_data/ (flat_*.csv, curved_*.csv with curved_cases.json,
// bench_*.csv; made in float128 by the generators of tools/reference/, sharing no code with lib/).
//
// For every row: true error = |fsq - reference|, scale = max(|reference|, the natural scale of
// the quantity, reference_rows.hpp). An estimate is honest when it is at least the true error
// less the reference's own error estimate, and sharp when it is at most 100 times the true error
// wherever that is above 1e-16 of the scale (below, rounding alone decides the true error and
// estimate / max(true error, 1e-16 scale) and estimate / scale say how tight the bound is).
// The report groups the rows by geometry (derived from the surface and the point) and quantity.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "fsq/numerics/format.hpp"
#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"
#include "support/reference_rows.hpp"

namespace {

namespace fs = std::filesystem;
using fsq::reference::Row;
using nlohmann::json;

constexpr double kFloor = 1e-16;  // of the scale: below it rounding alone sets the true error
constexpr double kSharp = 100.0;  // the sharpness goal: estimate <= 100 x the true error

struct Options {
  fs::path data = fs::path(FSQ_SOURCE_DIR) / "reference_data";
  fs::path out;  // default: docs/accuracy/sharpness[_tol<t>].md in the source tree
  double tolerance = fsq::kDefaultTolerance;
  std::string tolerance_text;  // as given, for the default file name
  bool quick = false;  // leave out the rows that cost seconds a point (the wave's C and D forms)
  std::vector<std::string> only;  // development aid: these files only
  int worst = 20;                 // rows listed with the largest estimate / true error
};

/// One reference value with fsq's value and estimate.
struct Sample {
  std::string file, geometry, quantity, where;
  double estimate = 0, true_error = 0, reference_error = 0, scale = 1;
  bool honest() const { return estimate + 1e-300 >= true_error - reference_error; }
  bool above_floor() const { return true_error > kFloor * scale; }
  double ratio() const { return estimate / std::max(true_error, kFloor * scale); }
};

std::vector<std::string> reference_files(const Options& opt) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(opt.data)) {
    const std::string name = e.path().filename().string();
    const bool wanted =
        name.starts_with("flat_") || name.starts_with("curved_") || name.starts_with("bench_");
    if (!wanted || e.path().extension() != ".csv") continue;
    if (opt.only.empty() || std::find(opt.only.begin(), opt.only.end(), name) != opt.only.end())
      files.push_back(name);
  }
  std::sort(files.begin(), files.end());
  return files;
}

double segment_distance(double px, double py, const json& a, const json& b) {
  const double ax = a[0], ay = a[1], dx = double(b[0]) - ax, dy = double(b[1]) - ay;
  const double t = std::clamp(((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(px - ax - t * dx, py - ay - t * dy);
}

/// A polygon point's geometry: a vertex inside the support (corner), two or more sides in it
/// (slab), or one side.
std::string polygon_geometry(const Row& r, const json& vertices, double delta) {
  int sides = 0;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const json& a = vertices[i];
    if (std::hypot(r.x - double(a[0]), r.y - double(a[1])) < delta) return "polygon corner";
    if (segment_distance(r.x, r.y, a, vertices[(i + 1) % vertices.size()]) < delta) ++sides;
  }
  return sides >= 2 ? "polygon slab" : "polygon side";
}

std::string geometry(const Row& r, const json& surface, double delta) {
  const std::string type = surface.at("type");
  if (type == "flat") return "flat";
  if (type == "wave") return "wave";
  if (type == "polygon") return polygon_geometry(r, surface.at("vertices"), delta);
  if (surface.value("fluid", "inside") == "outside") return "cavity";
  return double(surface.at("radius")) < delta ? "drop, R < delta" : "drop";
}

bool slow_row(const std::string& geometry, const Row& r) {
  const bool cd = r.quantity.ends_with("_C") || r.quantity.ends_with("_D");
  return geometry == "wave" && cd && r.quantity != "divu_D";
}

std::string point_key(const Row& r) {
  char key[200];
  std::snprintf(key, sizeof key, "%s|%s|%s|%a|%a|%a|%a", r.case_name.c_str(), r.kernel.c_str(),
                r.fields.c_str(), r.h, r.b, r.x, r.y);
  return key;
}

std::string where(const std::string& file, const Row& r) {
  char text[300];
  std::snprintf(text, sizeof text, "%s %s %s h=%g b=%g %s (%.17g, %.17g) %s.%s", file.c_str(),
                r.case_name.c_str(), r.kernel.c_str(), r.h, r.b, r.fields.c_str(), r.x, r.y,
                r.quantity.c_str(), r.component.c_str());
  return text;
}

/// The rows of one file that the run keeps, grouped by point (one oracle evaluation each).
std::map<std::string, std::vector<Row>> rows_by_point(const fs::path& path,
                                                      const std::map<std::string, json>& cases,
                                                      const Options& opt) {
  std::map<std::string, std::vector<Row>> out;
  for (const Row& r : fsq::reference::read_rows(path)) {
    const json surface = r.case_name.empty() ? json{{"type", "flat"}} : cases.at(r.case_name);
    const fsq::Scene s = fsq::parse_scene(fsq::reference::scene_json(r, surface, nullptr));
    const double delta = std::visit([](const auto& k) { return k.support(); }, s.kernel);
    if (opt.quick && slow_row(geometry(r, surface, delta), r)) continue;
    out[point_key(r)].push_back(r);
  }
  return out;
}

/// Evaluates one point with every quantity its rows name, and turns the rows into samples.
void evaluate_point(const std::string& file, const std::vector<Row>& rows, const json& surface,
                    const Options& opt, std::vector<Sample>& out) {
  std::vector<std::string> names;
  for (const Row& r : rows) names.push_back(r.quantity);
  const json quantities = fsq::reference::quantities_for(names);
  const fsq::Scene scene =
      fsq::parse_scene(fsq::reference::scene_json(rows[0], surface, quantities, opt.tolerance));
  const json point = fsq::to_json(fsq::Oracle(scene).evaluate(scene.points[0]));
  const double delta = std::visit([](const auto& k) { return k.support(); }, scene.kernel);
  for (const Row& r : rows) {
    const auto [value, estimate] = fsq::reference::fast_value(point, r);
    Sample s{file, geometry(r, surface, delta), r.quantity, where(file, r)};
    s.estimate = estimate;
    s.true_error = std::abs(value - r.value);
    s.reference_error = r.error;
    s.scale = std::max(std::abs(r.value), fsq::reference::natural_scale(r, scene));
    out.push_back(s);
  }
}

std::vector<Sample> evaluate_all(const Options& opt) {
  const auto cases = fsq::reference::curved_surfaces(opt.data);
  std::vector<Sample> samples;
  for (const std::string& file : reference_files(opt)) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto points = rows_by_point(opt.data / file, cases, opt);
    for (const auto& [key, rows] : points) {
      const Row& r = rows[0];
      const json surface = r.case_name.empty() ? json{{"type", "flat"}} : cases.at(r.case_name);
      evaluate_point(file, rows, surface, opt, samples);
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "fsq_sharpness: %s: %zu points, %.1f s\n", file.c_str(), points.size(), s);
  }
  return samples;
}

// ---------------------------------------------------------------------------------------------
// The report

struct Distribution {
  std::size_t n = 0;
  double median = 0, p90 = 0, worst = 0;
};

Distribution distribution(std::vector<double> v) {
  Distribution d;
  d.n = v.size();
  if (v.empty()) return d;
  std::sort(v.begin(), v.end());
  d.median = v[(v.size() - 1) / 2];
  d.p90 = v[std::size_t(std::ceil(0.9 * double(v.size()))) - 1];
  d.worst = v.back();
  return d;
}

std::string cells(const Distribution& d) {
  if (d.n == 0) return "– | – | –";
  constexpr const char* kCell = "%.2g";  // a ratio of the report: two significant digits
  return fsq::format_number(kCell, d.median) + " | " + fsq::format_number(kCell, d.p90) + " | " +
         fsq::format_number(kCell, d.worst);
}

/// One table line: the values of a group and their three distributions.
std::string table_line(const std::string& label, const std::vector<const Sample*>& group) {
  std::vector<double> sharp, ratio, relative;
  std::size_t violations = 0, over = 0;
  for (const Sample* s : group) {
    violations += s->honest() ? 0 : 1;
    if (s->above_floor()) {
      sharp.push_back(s->estimate / s->true_error);
      over += s->estimate > kSharp * s->true_error ? 1 : 0;
    }
    ratio.push_back(s->ratio());
    relative.push_back(s->estimate / s->scale);
  }
  const Distribution a = distribution(sharp);
  return "| " + label + " | " + std::to_string(group.size()) + " | " + std::to_string(violations) +
         " | " + std::to_string(a.n) + " | " + cells(a) + " | " + std::to_string(over) + " | " +
         cells(distribution(ratio)) + " | " + cells(distribution(relative)) + " |\n";
}

std::string table(const std::vector<Sample>& samples) {
  std::map<std::string, std::map<std::string, std::vector<const Sample*>>> groups;
  std::map<std::string, std::vector<const Sample*>> by_geometry;
  for (const Sample& s : samples) {
    groups[s.geometry][s.quantity].push_back(&s);
    by_geometry[s.geometry].push_back(&s);
  }
  std::string t =
      "| geometry, quantity | values | est < true | true > 1e-16 s | est/true median | p90 | "
      "worst | > 100x | est/max(true, 1e-16 s) median | p90 | worst | est/s median | p90 | "
      "worst |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [geometry, quantities] : groups) {
    t += table_line("**" + geometry + "**, all", by_geometry[geometry]);
    for (const auto& [quantity, group] : quantities)
      t += table_line(geometry + ", " + quantity, group);
  }
  std::vector<const Sample*> all;
  for (const Sample& s : samples) all.push_back(&s);
  return t + table_line("**every geometry**", all);
}

std::string listing(const std::vector<const Sample*>& rows) {
  std::string t;
  for (const Sample* s : rows) {
    char line[600];
    std::snprintf(line, sizeof line,
                  "- %s: estimate %.2g, true error %.2g (reference's %.1g), scale %.3g\n",
                  s->where.c_str(), s->estimate, s->true_error, s->reference_error, s->scale);
    t += line;
  }
  return t.empty() ? "none\n" : t;
}

std::string violations(const std::vector<Sample>& samples) {
  std::vector<const Sample*> rows;
  for (const Sample& s : samples)
    if (!s.honest()) rows.push_back(&s);
  return listing(rows);
}

std::string least_sharp(const std::vector<Sample>& samples, int count) {
  std::vector<const Sample*> rows;
  for (const Sample& s : samples)
    if (s.above_floor()) rows.push_back(&s);
  std::sort(rows.begin(), rows.end(), [](const Sample* a, const Sample* b) {
    return a->estimate / a->true_error > b->estimate / b->true_error;
  });
  rows.resize(std::min(rows.size(), std::size_t(std::max(count, 0))));
  return listing(rows);
}

/// The output of a git command in the source tree (empty when git is not there).
std::string git_output(const std::string& arguments) {
  const std::string cmd =
      "git -C '" + std::string(FSQ_SOURCE_DIR) + "' " + arguments + " 2>/dev/null";
  std::string text;
  if (FILE* pipe = popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, pipe) != nullptr) text += buf;
    pclose(pipe);
  }
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

/// The commit the report is made at, and whether the tree differs from it outside the reports
/// themselves (the other tolerances' reports of the same run are no change to the code).
std::string git_commit() {
  const std::string commit = git_output("rev-parse --short HEAD");
  if (commit.empty()) return "unknown";
  const std::string changes =
      git_output("status --porcelain --untracked-files=no -- . ':(exclude)docs/accuracy'");
  return changes.empty() ? commit : commit + " (with uncommitted changes)";
}

std::string report(const std::vector<Sample>& samples, const Options& opt,
                   const std::string& command, double seconds) {
  char head[1200];
  std::snprintf(head, sizeof head,
                "Generated by `%s` at commit %s (%.0f s). Tolerance %g. Every row of "
                "reference_data/{flat,curved,bench}_*.csv%s against fsq; s = max(|reference|, "
                "natural scale); true = |fsq - reference|; est < true: estimates below the true "
                "error less the reference's own error; est/true over the values whose true error "
                "is above 1e-16 s (the goal: <= 100x).\n\n",
                command.c_str(), git_commit().c_str(), seconds, opt.tolerance,
                opt.quick ? " except the wave's C and D forms (--quick)" : "");
  return std::string("# Sharpness of fsq's error estimates\n\n") + head + table(samples) +
         "\n## Estimates below the true error\n\n" + violations(samples) + "\n## The " +
         std::to_string(opt.worst) + " largest est/true (true error above 1e-16 s)\n\n" +
         least_sharp(samples, opt.worst);
}

fs::path default_out(const Options& opt) {
  const std::string name = opt.tolerance == fsq::kDefaultTolerance
                               ? "sharpness.md"
                               : "sharpness_tol" + opt.tolerance_text + ".md";
  return fs::path(FSQ_SOURCE_DIR) / "docs" / "accuracy" / name;
}

void usage() {
  std::fprintf(
      stderr,
      "usage: fsq_sharpness [--tolerance T] [--quick] [--out FILE] [--data DIR]\n"
      "                     [--only FILE.csv]... [--worst N]\n"
      "Compares fsq's values and error estimates with every reference file of DIR\n"
      "(default reference_data/), writes the markdown report to FILE (default\n"
      "docs/accuracy/sharpness.md, sharpness_tolT.md for another tolerance) and prints it.\n"
      "--quick leaves out the wave's C and D forms (seconds a point).\n"
      "Exit 0: every estimate at least its true error; 3: some estimate below it;\n"
      "1: bad arguments.\n");
}

bool parse(int argc, char** argv, Options& opt, std::string& command) {
  command = "fsq_sharpness";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--quick")
      opt.quick = true;
    else if (a == "--tolerance" && has_value)
      opt.tolerance = std::stod(opt.tolerance_text = argv[++i]);
    else if (a == "--out" && has_value)
      opt.out = argv[++i];
    else if (a == "--data" && has_value)
      opt.data = argv[++i];
    else if (a == "--only" && has_value)
      opt.only.push_back(argv[++i]);
    else if (a == "--worst" && has_value)
      opt.worst = std::stoi(argv[++i]);
    else
      return false;
    if (a != "--out") command += " " + a + (a == "--quick" ? "" : " " + std::string(argv[i]));
  }
  if (opt.out.empty()) opt.out = default_out(opt);
  return opt.tolerance > 0 && opt.tolerance < 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  std::string command;
  try {
    if (!parse(argc, argv, opt, command)) {
      usage();
      return 1;
    }
  } catch (const std::exception&) {
    usage();
    return 1;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Sample> samples = evaluate_all(opt);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string text = report(samples, opt, command, seconds);
  if (opt.out.has_parent_path()) fs::create_directories(opt.out.parent_path());
  std::ofstream(opt.out) << text;
  std::fputs(text.c_str(), stdout);
  const bool honest =
      std::all_of(samples.begin(), samples.end(), [](const Sample& s) { return s.honest(); });
  return honest ? 0 : 3;
}
