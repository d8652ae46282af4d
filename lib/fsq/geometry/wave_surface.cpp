// The wave y = level + A sin(k X + phase), fluid below. Seen from x, the centre itself is located
// in the scene's coordinates (its phase reduced from the exact k x + phase), and every other point
// x + p in x's frame: the same wave with its phase reduced at x and its level less x's height, p
// entering as it is. Its one piece is the wave over a window about x, anchored at its point
// nearest the centre.
#include "fsq/geometry/detail/surfaces.hpp"
#include "fsq/geometry/detail/wave_loci.hpp"
#include "fsq/numerics/exact_offsets.hpp"

namespace fsq {
namespace detail {
namespace {

struct WaveLocal {
  CurvePiece piece;
  double distance;  ///< to the curve (over the window)
};

/// The wave over the window |X - x0| <= reach, anchored at its point nearest x (the piece's
/// parameter is the offset from there).
WaveLocal wave_local(const WaveSurface& s, Vec2 x, double reach) {
  WavePiece w{s.amplitude, s.wavenumber, s.phase, s.level};
  w.set_anchor(x[0], x);
  const double a = -reach, b = reach;  // offsets from x0
  std::vector<WaveInterval> partition;
  std::vector<double> minima = wave_nearest_points(w, a, b, &partition);
  double best = std::hypot(w.anchor[0], w.anchor[1]), best_t = 0.0;
  for (double t : minima) {
    const CurvePoint p = w.at(t);
    const double r = std::hypot(p.v[0], p.v[1]);
    if (r < best) best = r, best_t = t;
  }
  // re-anchor at the nearest point: offsets stay exact there, where a close centre needs them
  w.set_anchor(x[0] + best_t, x);
  CurvePiece piece;
  piece.shape = w;
  piece.t0 = a - best_t;
  piece.t1 = b - best_t;
  piece.orientation = -1.0;  // fluid below: traversed in -X
  piece.anchor_distance = std::hypot(w.anchor[0], w.anchor[1]);
  for (double t : minima) piece.nearest.push_back(t == best_t ? 0.0 : t - best_t);
  for (const WaveInterval& iv : partition)
    piece.partition.push_back({iv.a - best_t, iv.b - best_t});
  return {piece, piece.anchor_distance};
}

/// The piece of a wider window cut to the offsets |X - x0| <= reach: the same anchor (the point
/// nearest x over the wider window; where it lies outside this one, every point of this one is
/// farther from x than reach, and the piece is dropped as out of the support), its nearest points
/// and partition restricted.
CurvePiece wave_window(const CurvePiece& wide, Vec2 x, double reach) {
  const double best_t = std::get<WavePiece>(wide.shape).X_anchor - x[0];
  CurvePiece piece = wide;
  piece.t0 = -reach - best_t;
  piece.t1 = reach - best_t;
  piece.nearest.clear();
  for (double t : wide.nearest)
    if (t > piece.t0 && t < piece.t1) piece.nearest.push_back(t);
  piece.partition.clear();
  for (const WaveInterval& iv : wide.partition) {
    const double a = std::max(iv.a, piece.t0), b = std::min(iv.b, piece.t1);
    if (b > a) piece.partition.push_back({a, b});
  }
  return piece;
}

Location locate_wave(const WaveSurface& w, Vec2 x, double delta) {
  const double reach = std::max(delta, 4 * std::abs(w.amplitude));
  const WaveLocal local = wave_local(w, x, reach);
  const auto& wp = std::get<WavePiece>(local.piece.shape);
  const double slope = wp.A * wp.k * wp.cos_anchor;  // y' at the nearest point
  Location loc = smooth_location(x[1] < wave_height(w, x[0]), local.distance, unit({-1.0, -slope}),
                                 snap_distance(x, length_scale(w), delta));
  // kept for the pieces at the same point (its geometry, not found again)
  loc.wave = std::make_shared<const WaveGeometry>(WaveGeometry{local.piece, x, reach});
  return loc;
}

std::vector<CurvePiece> wave_pieces(const WaveSurface& w, Vec2 x, double delta,
                                    const Location& where) {
  const bool on = where.kind == Location::Kind::boundary && !where.resolved_outside;
  const bool known = where.wave && where.wave->x == x && where.wave->reach >= delta;
  WaveLocal local =
      known ? WaveLocal{wave_window(where.wave->piece, x, delta), 0.0} : wave_local(w, x, delta);
  if (on) {
    auto& wp = std::get<WavePiece>(local.piece.shape);
    wp.anchor = {0.0, 0.0};
    local.piece.anchor_distance = 0.0;
  }
  if (local.piece.anchor_distance < delta) return {local.piece};
  return {};
}

/// The rounding of the wave's offsets from a centre, a few eps of the support: the phase reduced
/// from the exact k X + phase, the height in 64 bits (2^-63 (|A| + |level - y|),
/// |level - y| <= |A| + delta where the wave meets the support) and the rise from it, 2 A cos sin
/// to a few eps of itself (at most |A| k of the offset along the wave). A wave in a centre's frame
/// has its phase rounded to a double, half an ulp of pi moving the height by eps |A|, and its
/// level less the centre's height rounded by half an ulp of itself, at most |A| + 2 delta; both
/// are charged, so that the bound holds in either frame.
double wave_rounding(const WaveSurface& w, double delta) {
  const double A = std::abs(w.amplitude);
  const double frame = kEps * A + 0.5 * kEps * std::min(std::abs(w.level), A + 2 * delta);
  return 4 * kEps * delta * (1 + A * w.wavenumber) + 0x1p-62 * (2 * A + delta) + frame;
}

class WaveView final : public LocalSurface {
 public:
  WaveView(const WaveSurface& wave, const Surface& any, Vec2 x, double delta)
      : LocalSurface(any, x, delta),
        scene_(wave),
        frame_{wave.amplitude, wave.wavenumber, reduced_phase(wave.wavenumber, x[0], wave.phase).hi,
               wave.level - x[1]} {}

  Location locate(Vec2 p) const override {
    return is_centre(p) ? locate_wave(scene_, centre(), support())
                        : locate_wave(frame_, p, support());
  }
  std::vector<CurvePiece> pieces(Vec2 p, const Location& where) const override {
    return is_centre(p) ? wave_pieces(scene_, centre(), support(), where)
                        : wave_pieces(frame_, p, support(), where);
  }
  double rounding(Vec2 p) const override {
    return wave_rounding(is_centre(p) ? scene_ : frame_, support());
  }
  bool in_band(Vec2 p) const override {
    const WaveSurface& w = is_centre(p) ? scene_ : frame_;
    const Vec2 at = is_centre(p) ? centre() : p;
    return in_fluid(w, at, support()) && locate_wave(w, at, support()).distance < support();
  }
  BandLoci band_loci(std::span<const double> radii) const override {
    return wave_band_loci(frame_, support(), radii);
  }

 private:
  const WaveSurface& scene_;
  WaveSurface frame_;  ///< the wave in x's frame
};

}  // namespace

std::unique_ptr<const LocalSurface> seen_from(const WaveSurface& s, const Surface& any, Vec2 x,
                                              double delta) {
  return std::make_unique<const WaveView>(s, any, x, delta);
}

void pass_view(const WaveSurface& s, const Surface& any, Vec2 x, double delta,
               const ViewCallback& f) {
  f(WaveView(s, any, x, delta));
}

bool in_fluid(const WaveSurface& s, Vec2 x, double delta) {
  // the cheap test decides outside a band wider than the snapping distance and its own rounding:
  // the vertical gap bounds the distance from above and, over sqrt(1 + (A k)^2), from below
  const double band = 4 * snap_distance(x, length_scale(s), delta);
  const double gap = x[1] - wave_height(s, x[0]);
  const double slope = std::hypot(1.0, s.amplitude * s.wavenumber);
  if (gap <= -band * slope) return true;
  if (gap >= band * slope) return false;
  return locate_wave(s, x, delta).kind != Location::Kind::outside;
}

bool convex_fluid(const WaveSurface&) { return false; }

double length_scale(const WaveSurface& s) { return std::abs(s.amplitude) + std::abs(s.level); }

}  // namespace detail

double wave_height(const WaveSurface& w, double X) {
  return w.level + w.amplitude * sin_cos(reduced_phase(w.wavenumber, X, w.phase)).sin;
}

}  // namespace fsq
