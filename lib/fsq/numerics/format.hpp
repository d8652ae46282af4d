// Numbers as text in printf's formats: the one place fsq turns a double into the digits its
// files, tables and messages show.
#pragma once

#include <cstdio>
#include <string>

namespace fsq {

/// v written by a printf conversion for one double ("%.17g", "%.1e", "%.6g", ...).
inline std::string format_number(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

/// v with the 17 significant digits that read back as the same double.
inline std::string g17(double v) { return format_number("%.17g", v); }

}  // namespace fsq
