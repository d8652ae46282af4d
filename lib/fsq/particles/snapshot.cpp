#include "fsq/particles/snapshot.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "fsq/numerics/format.hpp"

namespace fsq {
namespace {

constexpr std::size_t kNameLength = 1000;  ///< of a file name in a message

/// A field of the snapshot: its name and the header names read for it by default.
struct Field {
  const char* name;
  std::vector<std::string> aliases;
  bool required;
};

const std::vector<Field>& fields() {
  static const std::vector<Field> f = {
      {"x", {"x"}, true},
      {"y", {"y"}, true},
      {"volume", {"volume", "V"}, false},
      {"mass", {"mass", "m"}, false},
      {"rho", {"rho", "density"}, false},
      {"p", {"p", "pressure"}, true},
      {"u", {"u"}, true},
      {"v", {"v"}, true},
      {"gradp_x", {"gradp_x"}, false},
      {"gradp_y", {"gradp_y"}, false},
      {"divu", {"divu"}, false},
      {"gamma", {"gamma", "Gamma"}, false},
  };
  return f;
}

/// 'text', made printable (appends: GCC 12 warns falsely on "literal" + std::string)
std::string quote(const std::string& text) {
  std::string q = "'";
  q.append(printable(text)).append("'");
  return q;
}

std::string field_list() {
  std::string out;
  for (const auto& f : fields()) out.append(out.empty() ? "" : ", ").append(f.name);
  return out;
}

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  std::string m = where;
  m.append(": ").append(what);
  throw SnapshotError(m);
}

std::string at(const std::string& source, std::size_t line, std::size_t column = 0) {
  std::string w = printable(source, kNameLength);
  w.append(":").append(std::to_string(line));
  if (column > 0) w.append(":").append(std::to_string(column));
  return w;
}

struct Cell {
  std::string text;
  std::size_t column;  ///< 1-based character position
};

/// Splits one CSV line at commas outside double quotes; a quoted field loses its quotes ("" is
/// a quote); surrounding spaces are trimmed.
std::vector<Cell> split(const std::string& line, const std::string& where_line) {
  std::vector<Cell> cells;
  std::size_t i = 0;
  while (true) {
    Cell c{"", i + 1};
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i < line.size() && line[i] == '"') {
      const std::size_t open = i++;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            c.text.push_back('"');
            i += 2;
            continue;
          }
          closed = true;
          ++i;
          break;
        }
        c.text.push_back(line[i++]);
      }
      if (!closed) fail(where_line + ":" + std::to_string(open + 1), "unterminated quote");
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      if (i < line.size() && line[i] != ',')
        fail(where_line + ":" + std::to_string(i + 1), "text after a closing quote");
    } else {
      const std::size_t start = i;
      while (i < line.size() && line[i] != ',') ++i;
      std::size_t end = i;
      while (end > start && (line[end - 1] == ' ' || line[end - 1] == '\t')) --end;
      c.text = line.substr(start, end - start);
    }
    cells.push_back(std::move(c));
    if (i >= line.size()) break;
    ++i;  // the comma
  }
  return cells;
}

double number(const Cell& c, const std::string& where, const std::string& header) {
  const std::string ctx = where + ":" + std::to_string(c.column);
  const std::string col = "column '" + printable(header) + "'";
  if (c.text.empty()) fail(ctx, col + ": empty field, expected a number");
  const char* first = c.text.data();
  const char* last = first + c.text.size();
  if (*first == '+') ++first;
  double value = 0;
  const auto r = std::from_chars(first, last, value);
  if (r.ec == std::errc::result_out_of_range)
    fail(ctx, col + ": '" + printable(c.text) + "' is out of the range of a double");
  if (r.ec != std::errc() || r.ptr != last || first == last)
    fail(ctx, col + ": '" + printable(c.text) + "' is not a number");
  if (!std::isfinite(value)) fail(ctx, col + ": '" + printable(c.text) + "' is not finite");
  return value;
}

}  // namespace

ColumnMap parse_column_map(const std::string& text) {
  ColumnMap map;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(start, end - start);
    start = end + 1;
    if (item.empty()) {
      if (end == text.size()) break;
      fail("--columns", "empty item (expected field=header)");
    }
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      fail("--columns", quote(item) + " is not field=header");
    const std::string field = item.substr(0, eq), header = item.substr(eq + 1);
    bool known = false;
    for (const auto& f : fields()) known = known || field == f.name;
    if (!known)
      fail("--columns",
           "unknown field '" + printable(field) + "' (expected one of " + field_list() + ")");
    if (!map.emplace(field, header).second)
      fail("--columns", "field '" + printable(field) + "' given twice");
  }
  return map;
}

namespace {

/// The lines of the text, without their '\r'; trailing blank lines are the end of the file.
std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string l = text.substr(start, end - start);
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(std::move(l));
    start = end + 1;
  }
  while (!lines.empty() && lines.back().find_first_not_of(" \t") == std::string::npos)
    lines.pop_back();
  return lines;
}

/// The header's names: none empty, none twice.
void check_header(const std::vector<Cell>& header, const std::string& source) {
  for (std::size_t a = 0; a < header.size(); ++a) {
    if (header[a].text.empty())
      fail(at(source, 1, header[a].column),
           "empty column name (column " + std::to_string(a + 1) + ")");
    for (std::size_t b = 0; b < a; ++b)
      if (header[a].text == header[b].text)
        fail(at(source, 1, header[a].column), "duplicate column '" + printable(header[a].text) +
                                                  "' (also column " + std::to_string(b + 1) + ")");
  }
}

/// Which column each field reads, and which columns are read.
struct ColumnIndex {
  std::map<std::string, int> of;  // field -> column
  std::vector<bool> used;
};

/// Each field's column: the one --columns maps to it, else the one of its aliases that the header
/// has; a required field without one is an error, as are two columns for one field.
ColumnIndex index_columns(const std::vector<Cell>& header, const ColumnMap& columns,
                          const std::string& source, const std::string& header_line) {
  auto find = [&](const std::string& name) -> int {
    for (std::size_t a = 0; a < header.size(); ++a)
      if (header[a].text == name) return static_cast<int>(a);
    return -1;
  };
  ColumnIndex index{{}, std::vector<bool>(header.size(), false)};
  for (const auto& f : fields()) {
    int col = -1;
    if (auto m = columns.find(f.name); m != columns.end()) {
      col = find(m->second);
      if (col < 0)
        fail(at(source, 1), "missing column '" + printable(m->second) + "' (mapped to " + f.name +
                                " by --columns)");
    } else {
      for (const auto& alias : f.aliases) {
        const int c = find(alias);
        if (c < 0) continue;
        if (col >= 0)
          fail(at(source, 1, header[c].column),
               "columns '" + header[col].text + "' and '" + alias + "' both give " + f.name);
        col = c;
      }
    }
    if (col >= 0) {
      if (index.used[col])
        fail(at(source, 1, header[col].column),
             "column '" + printable(header[col].text) + "' mapped to two fields");
      index.of[f.name] = col;
      index.used[col] = true;
    } else if (f.required) {
      fail(at(source, 1),
           std::string("missing column '") + f.name + "' (header: " + printable(header_line) + ")");
    }
  }
  return index;
}

/// The values of every indexed field, row by row (each row's file line into `line`).
std::map<std::string, std::vector<double>> read_rows(const std::vector<std::string>& lines,
                                                     const std::vector<Cell>& header,
                                                     const std::map<std::string, int>& index,
                                                     const std::string& source,
                                                     std::vector<std::size_t>& line) {
  std::map<std::string, std::vector<double>> values;
  for (std::size_t l = 1; l < lines.size(); ++l) {
    const std::string where = at(source, l + 1);
    if (lines[l].find_first_not_of(" \t") == std::string::npos)
      fail(where, "blank line among the particles");
    const std::vector<Cell> row = split(lines[l], where);
    if (row.size() != header.size())
      fail(where,
           std::to_string(row.size()) + " fields, the header has " + std::to_string(header.size()));
    for (const auto& [name, col] : index)
      values[name].push_back(number(row[col], where, header[col].text));
    line.push_back(l + 1);
    auto positive = [&](const char* f) {
      if (!index.count(f)) return;
      const int col = index.at(f);
      if (!(values[f].back() > 0))
        fail(where + ":" + std::to_string(row[col].column),
             "column '" + printable(header[col].text) + "': " + f + " must be positive");
    };
    for (const char* f : {"volume", "mass", "rho"}) positive(f);
  }
  return values;
}

/// The fields' values into the snapshot: the volume given, or m / rho.
void assign_values(Snapshot& s, std::map<std::string, std::vector<double>>& values,
                   const std::map<std::string, int>& index, bool has_volume) {
  s.x = std::move(values["x"]);
  s.y = std::move(values["y"]);
  s.p = std::move(values["p"]);
  s.u = std::move(values["u"]);
  s.v = std::move(values["v"]);
  if (has_volume) {
    s.volume = std::move(values["volume"]);
  } else {
    const auto& m = values["mass"];
    const auto& rho = values["rho"];
    for (std::size_t i = 0; i < m.size(); ++i) {
      s.volume.push_back(m[i] / rho[i]);
      if (!(s.volume.back() > 0 && std::isfinite(s.volume.back())))  // m / rho under- or overflows
        fail(at(s.source, s.line[i]), "mass / rho = " + std::to_string(s.volume.back()) +
                                          " is not a positive finite volume");
    }
  }
  for (auto [name, target] :
       std::array<std::pair<const char*, std::vector<double>*>, 4>{{{"gradp_x", &s.gradp_x},
                                                                    {"gradp_y", &s.gradp_y},
                                                                    {"divu", &s.divu},
                                                                    {"gamma", &s.gamma}}})
    if (index.count(name)) *target = std::move(values[name]);
}

}  // namespace

Snapshot parse_snapshot_text(const std::string& text, const std::string& source,
                             const ColumnMap& columns) {
  Snapshot s;
  s.source = source;
  const std::vector<std::string> lines = split_lines(text);
  if (lines.empty())
    fail(at(source, 1), "empty file: expected a header line (" + field_list() + ")");
  const std::vector<Cell> header = split(lines[0], at(source, 1));
  check_header(header, source);
  ColumnIndex index = index_columns(header, columns, source, lines[0]);
  const bool has_volume = index.of.count("volume") > 0;
  if (!has_volume && (!index.of.count("mass") || !index.of.count("rho")))
    fail(at(source, 1), "missing column 'volume' (or both 'mass' and 'rho')");
  if (index.of.count("gradp_x") != index.of.count("gradp_y"))
    fail(at(source, 1), "gradp_x and gradp_y go together: only one is given");
  s.volume_from_mass = !has_volume;
  if (has_volume) {  // mass and density are then not read: say so
    for (const char* f : {"mass", "rho"})
      if (auto it = index.of.find(f); it != index.of.end())
        index.used[it->second] = false, index.of.erase(it);
  }
  for (std::size_t a = 0; a < header.size(); ++a)
    if (!index.used[a]) s.ignored.push_back(header[a].text);
  if (lines.size() == 1) fail(at(source, 1), "no particles: the file has a header only");
  auto values = read_rows(lines, header, index.of, source, s.line);
  assign_values(s, values, index.of, has_volume);
  return s;
}

Snapshot read_snapshot(const std::string& path, const ColumnMap& columns) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SnapshotError(printable(path, kNameLength) + ": cannot read the snapshot file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_snapshot_text(ss.str(), path, columns);
}

void check_in_fluid(const Snapshot& s, const Surface& surface, double delta) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (in_fluid(surface, {s.x[i], s.y[i]}, delta)) continue;
    const Location loc = locate(surface, {s.x[i], s.y[i]}, delta);
    fail(at(s.source, s.line[i]),
         "particle " + std::to_string(i + 1) + " at (" + g17(s.x[i]) + ", " + g17(s.y[i]) +
             ") is outside the fluid of the scene's " + surface_name(surface) +
             " surface (distance " + format_number("%.3g", loc.distance) + " from it)");
  }
}

}  // namespace fsq
