// A particle snapshot: the particles of an SPH code at one instant, read from CSV.
//
// Header (first line; names are case-sensitive, order free, quotes around a name allowed):
//   x, y                  position
//   volume  (alias V)     particle volume V_j; or, when absent,
//   mass (m) and rho (density)   V_j = m_j / rho_j
//   p (pressure), u, v    pressure and velocity
// optional, the code's own values (compared with the oracle when present):
//   gradp_x, gradp_y      the code's pressure gradient (both or neither)
//   divu                  the code's velocity divergence
//   gamma (Gamma)         the code's Shepard sum
// fsq-sph's snapshots (x,y,u,v,rho,p,m,gamma) read as they are. Other columns are ignored and
// listed in Snapshot::ignored. A column mapping reads other codes' files:
//   "x=Points:0,y=Points:2,p=Pressure,rho=Rhop,mass=Mass,u=Vel:0,v=Vel:2"
// (a ParaView export of DualSPHysics 2-D data, whose plane is x-z): field=header, the header
// then read for that field instead of its default names.
//
// Every problem is a SnapshotError with one line "FILE:LINE:COLUMN: what" (COLUMN the 1-based
// character position of the field): a missing or duplicate column, text or NaN/inf in a number,
// a row with too few or too many fields, an empty file, a file without particles, a volume,
// mass or density that is not positive. No row is ever skipped.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fsq/geometry/surface.hpp"
#include "fsq/numerics/format.hpp"  // printable: callers quote snapshot text with it

namespace fsq {

class SnapshotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// field -> header name, from "--columns field=header,..." (fields as in the header comment).
using ColumnMap = std::map<std::string, std::string>;

/// Parses "x=Points:0,y=Points:2,...". Throws SnapshotError for an unknown field, a field given
/// twice or an item without '='.
ColumnMap parse_column_map(const std::string& text);

struct Snapshot {
  std::string source;  ///< file name, for messages
  std::vector<double> x, y, volume, p, u, v;
  /// The code's own values, empty when the snapshot has no such column.
  std::vector<double> gradp_x, gradp_y, divu, gamma;
  std::vector<std::size_t> line;     ///< the file line of each particle
  bool volume_from_mass = false;     ///< V = m / rho (no volume column)
  std::vector<std::string> ignored;  ///< header names not read
  std::size_t size() const { return x.size(); }
};

/// Reads a snapshot from CSV text; `source` names it in messages.
Snapshot parse_snapshot_text(const std::string& text, const std::string& source,
                             const ColumnMap& columns = {});
Snapshot read_snapshot(const std::string& path, const ColumnMap& columns = {});

/// Throws SnapshotError "FILE:LINE: particle K at (x, y) is outside the fluid ..." for the first
/// particle that is not in the fluid (in_fluid of surface.hpp; delta the kernel support).
void check_in_fluid(const Snapshot& s, const Surface& surface, double delta);

}  // namespace fsq
