// libFuzzer target for the particle snapshot reader, parse_snapshot_text (built and run by
// .ci/fuzz). The first line of the input, if it starts with "#columns ", is a column mapping
// (parse_column_map); the rest is the CSV. Any text must either give a snapshot or throw
// SnapshotError with one line of printable ASCII: any other exception, a crash, a hang or a
// sanitizer report is a bug. An accepted snapshot must keep what snapshot.hpp promises: at least
// one particle, every column the same length, every value finite, every volume positive, the
// source lines increasing; and the domain check against a flat surface either passes (every
// particle has y <= 0) or names a particle with y > 0.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fsq/particles/snapshot.hpp"

namespace {

void check(bool ok) {
  if (!ok) __builtin_trap();
}

void check_message(const fsq::SnapshotError& e) {
  const std::string what = e.what();
  check(!what.empty());
  for (const char c : what) check(c >= 0x20 && c < 0x7f);  // one line of printable text
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  fsq::Snapshot s;
  try {
    fsq::ColumnMap map;
    if (text.starts_with("#columns ")) {
      const std::size_t end = text.find('\n');
      map = fsq::parse_column_map(
          text.substr(9, end == std::string::npos ? std::string::npos : end - 9));
      text = end == std::string::npos ? std::string() : text.substr(end + 1);
    }
    s = fsq::parse_snapshot_text(text, "fuzz.csv", map);
  } catch (const fsq::SnapshotError& e) {
    check_message(e);
    return 0;
  }
  const std::size_t n = s.size();
  check(n > 0);
  for (const auto* c : {&s.y, &s.volume, &s.p, &s.u, &s.v, &s.x}) check(c->size() == n);
  for (const auto* c : {&s.gradp_x, &s.gradp_y, &s.divu, &s.gamma})
    check(c->empty() || c->size() == n);
  check(s.gradp_x.size() == s.gradp_y.size());
  check(s.line.size() == n);
  for (std::size_t i = 0; i < n; ++i) {
    for (const auto* c : {&s.x, &s.y, &s.p, &s.u, &s.v}) check(std::isfinite((*c)[i]));
    check(s.volume[i] > 0);  // m / rho may underflow to 0 only if mass is denormal: then refused?
    check(i == 0 || s.line[i] > s.line[i - 1]);
  }
  bool any_above = false;
  for (std::size_t i = 0; i < n; ++i) any_above = any_above || s.y[i] > 0;
  try {
    fsq::check_in_fluid(s, fsq::FlatSurface{}, 1.0);
    check(!any_above);
  } catch (const fsq::SnapshotError& e) {
    check_message(e);
    check(any_above);
  }
  return 0;
}
