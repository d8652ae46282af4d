// The cross-check's per-particle table as a VTK XML PolyData file (.vtp), which ParaView and
// VisIt open directly: the particles as vertices at (x, y, 0) and every column of the CSV
// (per_particle_columns) as a Float64 point-data array of the same name.
#pragma once

#include <iosfwd>

#include "fsq/particles/crosscheck.hpp"

namespace fsq {

/// Writes c as a .vtp (ASCII, every value to 17 significant digits: it reads back as the same
/// doubles).
void write_crosscheck_vtp(std::ostream& out, const Crosscheck& c);

}  // namespace fsq
