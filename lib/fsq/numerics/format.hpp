// Numbers as text in printf's formats: the one place fsq turns a double into the digits its
// files, tables and messages show.
#pragma once

#include <cstddef>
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

/// Text from an input as a one-line message may quote it: printable ASCII kept, every other byte
/// as \xhh, cut at `max` characters with "..." after.
inline std::string printable(const std::string& text, std::size_t max = 40) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < max; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out.push_back(static_cast<char>(c));
    } else {
      out.append("\\x").append(1, kHex[c / 16]).append(1, kHex[c % 16]);
    }
  }
  if (text.size() > max) out.append("...");
  return out;
}

}  // namespace fsq
