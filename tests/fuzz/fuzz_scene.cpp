// libFuzzer target for the scene reader, parse_scene_text (built and run by .ci/fuzz).
// Any text must either give a valid scene or throw SceneError with one line of printable ASCII:
// any other exception, a crash, a hang or a sanitizer report is a bug. An accepted scene must
// satisfy what parse_scene promises (scene.hpp): h and b within their limits, every point finite
// and in the fluid (not outside it, by locate()), a tolerance in [kMinTolerance, 1), something to
// compute, finite fields.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>

#include "fsq/geometry/surface.hpp"
#include "fsq/oracle/scene.hpp"

namespace {

void check(bool ok) {
  if (!ok) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  fsq::Scene s;
  try {
    s = fsq::parse_scene_text(text);
  } catch (const fsq::SceneError& e) {
    const std::string what = e.what();
    check(!what.empty());
    for (const char c : what) check(c >= 0x20 && c < 0x7f);  // one line of printable text
    return 0;
  }
  check(s.h >= fsq::kMinH && s.h <= fsq::kMaxH);
  check(s.kernel_type != "gaussian" || (s.b >= fsq::kMinB && s.b <= fsq::kMaxB));
  check(s.tolerance >= fsq::kMinTolerance && s.tolerance < 1);
  check(s.point_count() > 0 && s.point_count() <= std::size_t(fsq::kMaxSweepPoints));
  // the first and last points (a sweep's range) and every listed point
  const std::size_t n = s.point_count();
  const double delta = std::visit([](const auto& k) { return k.support(); }, s.kernel);
  auto in_fluid = [&](const fsq::Vec2& x) {
    return std::isfinite(x[0]) && std::isfinite(x[1]) &&
           fsq::locate(s.surface, x, delta).kind != fsq::Location::Kind::outside;
  };
  for (std::size_t i : {std::size_t{0}, n - 1}) check(in_fluid(s.point(i)));
  for (const auto& x : s.points) check(in_fluid(x));
  const auto& r = s.request;
  check(r.gamma || r.grad_gamma || r.grad_gamma_surface || r.p_mean || !r.gradp.empty() ||
        !r.divu.empty());
  check(s.p.is_finite() && s.u.is_finite() && s.v.is_finite());
  return 0;
}
