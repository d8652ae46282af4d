#include "fsq/particles/vtp.hpp"

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace fsq {
namespace {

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
  for (const auto& a : per_particle_columns(c)) {
    out << "    <DataArray type=\"Float64\" Name=\"" << a.name << "\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < n; ++i) out << "     " << a.value(i) << '\n';
    out << "    </DataArray>\n";
  }
  out << "  </PointData>\n  </Piece>\n</PolyData>\n</VTKFile>\n";
}

}  // namespace fsq
