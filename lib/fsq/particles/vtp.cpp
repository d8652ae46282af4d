#include "fsq/particles/vtp.hpp"

#include <cstddef>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace fsq {
namespace {

/// One point-data array: name and the value at particle i.
struct VtpArray {
  std::string name;
  std::function<double(std::size_t)> value;
};

std::vector<VtpArray> point_arrays(const Crosscheck& c) {
  std::vector<VtpArray> a{{"depth_h", [&c](std::size_t i) { return c.depth[i] / c.h; }}};
  for (const auto& col : c.columns) {
    const std::string& n = col.spec.name;
    a.push_back({n + "_continuous", [&col](std::size_t i) { return col.continuous[i]; }});
    a.push_back({n + "_particle", [&col](std::size_t i) { return col.particle[i]; }});
    a.push_back({n + "_exact", [&col](std::size_t i) { return col.exact[i]; }});
    a.push_back(
        {n + "_smoothing", [&col](std::size_t i) { return col.continuous[i] - col.exact[i]; }});
    a.push_back({n + "_discretisation",
                 [&col](std::size_t i) { return col.particle[i] - col.continuous[i]; }});
    if (!col.code.empty())
      a.push_back({n + "_code", [&col](std::size_t i) { return col.code[i]; }});
  }
  return a;
}

void write_indices(std::ostream& out, const char* name, std::size_t n, std::size_t first) {
  out << "    <DataArray type=\"Int64\" Name=\"" << name << "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i)
    out << (i % 16 ? " " : "     ") << i + first << (i % 16 == 15 || i + 1 == n ? "\n" : "");
  out << "    </DataArray>\n";
}

}  // namespace

void write_crosscheck_vtp(std::ostream& out, const Crosscheck& c) {
  const std::size_t n = c.x.size();
  out.precision(17);
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n<PolyData>\n"
      << "  <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
      << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  out << "  <Points>\n    <DataArray type=\"Float64\" NumberOfComponents=\"3\" "
         "format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) out << "     " << c.x[i] << ' ' << c.y[i] << " 0\n";
  out << "    </DataArray>\n  </Points>\n  <Verts>\n";
  write_indices(out, "connectivity", n, 0);
  write_indices(out, "offsets", n, 1);
  out << "  </Verts>\n  <PointData>\n";
  for (const auto& a : point_arrays(c)) {
    out << "    <DataArray type=\"Float64\" Name=\"" << a.name << "\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) out << "     " << a.value(i) << '\n';
    out << "    </DataArray>\n";
  }
  out << "  </PointData>\n  </Piece>\n</PolyData>\n</VTKFile>\n";
}

}  // namespace fsq
