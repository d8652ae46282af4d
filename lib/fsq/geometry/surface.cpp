// The public functions of surface.hpp and local_surface.hpp: one visit of the variant each, to
// the overloads each geometry's file defines (detail/surfaces.hpp).
#include "fsq/geometry/surface.hpp"

#include <stdexcept>

#include "fsq/geometry/detail/surfaces.hpp"

namespace fsq {

double LocalSurface::rounding(Vec2 p) const { return 4 * detail::kEps * (delta_ + norm(p)); }

bool LocalSurface::in_band(Vec2 p) const {
  const Location where = locate(p);
  return where.kind != Location::Kind::outside && where.distance < delta_;
}

BandLoci LocalSurface::band_loci(std::span<const double>) const {
  throw std::logic_error("the " + surface_name(surface_) +
                         " surface integrates its C and D band by its depth, not by loci");
}

std::unique_ptr<const LocalSurface> seen_from(const Surface& surface, Vec2 x, double delta) {
  return std::visit([&](const auto& s) { return detail::seen_from(s, surface, x, delta); },
                    surface);
}

void pass_view(const Surface& surface, Vec2 x, double delta, const ViewCallback& f) {
  std::visit([&](const auto& s) { detail::pass_view(s, surface, x, delta, f); }, surface);
}

Location locate(const Surface& s, Vec2 x, double delta) {
  return with_view(s, x, delta, [](const LocalSurface& view) { return view.locate({0.0, 0.0}); });
}

bool in_fluid(const Surface& s, Vec2 x, double delta) {
  return std::visit([&](const auto& g) { return detail::in_fluid(g, x, delta); }, s);
}

bool convex_fluid(const Surface& s) {
  return std::visit([](const auto& g) { return detail::convex_fluid(g); }, s);
}

double length_scale(const Surface& s) {
  return std::visit([](const auto& g) { return detail::length_scale(g); }, s);
}

std::string surface_name(const Surface& s) {
  static const char* names[] = {"flat", "disc", "polygon", "wave"};
  return names[s.index()];
}

}  // namespace fsq
