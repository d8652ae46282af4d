// The integrals of the work-precision study, stated once for every generic baseline.
//
// A Problem is one quantity at one point: a (vector) integrand over Omega* = B_delta(x) ∩ fluid,
// plus, for div u full, an integrand over the free-surface piece of dOmega* (eq. 23). The
// baselines see only what a generic quadrature code would: the integrand at a point x*, an
// indicator of Omega*, its bounding box, and two descriptions of Omega* they may exploit:
//   strips   Omega* = {y in [y_0, y_n], x in [x_lo(y), x_hi(y)]}, smooth between the y breaks;
//   patches  smooth maps of the unit square whose images tile Omega* (the best smooth split).
// The geometry is an interface: the flat surface (FlatGeometry), a drop (DiscGeometry, fluid
// inside a disc) and a wave (WaveGeometry, fluid below y = A sin(k x + phi)); the baselines see
// only the interface. Strips run along either axis (Geometry::strip_axis): the wave is cut into
// vertical strips, on which its fluid part is one interval.
//
// Quantities (tools/reference/SPEC.md, Colagrossi et al. 2009):
//   Gamma      int W                                          (eq. 10)
//   gradGamma  int grad W                                     (eq. 16, volume)
//   gradp_B    int (p* + p) grad W                            (eq. 31)
//   gradp_C    int [p*/Gamma(x) + p/Gamma(x*)] grad W         (eq. 39)
//   divu_full  int (u* - u).grad W + int_fs (u* - u).n* W     (eq. 23)
//   divu_C     int (u* - u).grad W / Gamma(x*)                (eq. 43)
// grad W = W'(r) (x - x*)/r. The C forms need Gamma at every node x*: a Problem carries it as a
// function (fsq's table, or a baseline's own nested integral; see GammaStar below).
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fsq/fields/polynomial.hpp"
#include "fsq/kernels/kernel.hpp"

namespace fsq::bench {

enum class Quantity { Gamma, gradGamma, gradp_B, gradp_C, divu_full, divu_C };
inline constexpr std::array<Quantity, 6> kQuantities = {Quantity::Gamma,     Quantity::gradGamma,
                                                        Quantity::gradp_B,   Quantity::gradp_C,
                                                        Quantity::divu_full, Quantity::divu_C};
std::string quantity_name(Quantity q);
int components(Quantity q);         ///< 1 (scalar) or 2 (vector)
bool needs_gamma_star(Quantity q);  ///< the C forms

struct Box {
  double x0, x1, y0, y1;
};

/// A smooth map of the unit square into Omega*: (u, v) -> x*, with |d x* / d(u, v)|.
struct Patch {
  std::function<void(double u, double v, double* xs, double* jacobian)> map;
};

/// The free-surface piece of dOmega*: t in [t0, t1] -> x*(t), outward normal n*(t), |dx*/dt|.
struct SurfacePiece {
  double t0, t1;
  std::function<void(double t, double* xs, double* normal, double* speed)> at;
};

class Geometry {
 public:
  virtual ~Geometry() = default;
  virtual std::array<double, 2> point() const = 0;
  virtual double support() const = 0;
  /// Indicator of the fluid (Omega* is the fluid inside the support disc).
  virtual bool fluid(double xs, double ys) const = 0;
  bool inside(double xs, double ys) const;  ///< fluid and |x* - x| < delta
  virtual Box box() const = 0;
  /// The outer coordinate of the strips: 1 (y, horizontal strips) or 0 (x, vertical strips).
  virtual int strip_axis() const { return 1; }
  /// Breaks t_0 < ... < t_n of the outer coordinate of the strip description, between which
  /// the strip ends are smooth; `kinks`: extra curves where the integrand is not smooth, given
  /// as levels y* = c (for the flat surface's Gamma(x*); curved geometries take none).
  virtual std::vector<double> strip_breaks(const std::vector<double>& kinks) const = 0;
  /// Range of the inner coordinate of Omega* at outer coordinate t (t_0 <= t <= t_n); an empty
  /// strip is returned as a zero-length range.
  virtual std::array<double, 2> strip(double t) const = 0;
  /// Smooth maps of the unit square tiling Omega* (for the C forms: split at the kinks). The
  /// default: each strip piece [t_k, t_k+1] x [lo(t), hi(t)] mapped to the square.
  virtual std::vector<Patch> patches(const std::vector<double>& kinks) const;
  virtual std::optional<SurfacePiece> surface() const = 0;
  /// The same geometry at another point (Gamma(x*) by a nested integral).
  virtual std::unique_ptr<Geometry> at(std::array<double, 2> x) const = 0;
  /// Levels where Gamma(x*) is not smooth (the flat surface: y* = -delta).
  virtual std::vector<double> gamma_star_kinks() const = 0;
  /// Origin of a square particle lattice of spacing dx filling the fluid (particle_lattice).
  virtual std::array<double, 2> lattice_origin(double dx) const = 0;
};

/// Free surface y = 0, fluid y <= 0.
class FlatGeometry final : public Geometry {
 public:
  FlatGeometry(std::array<double, 2> x, double delta) : x_(x), delta_(delta) {}
  std::array<double, 2> point() const override { return x_; }
  double support() const override { return delta_; }
  bool fluid(double, double ys) const override { return ys <= 0.0; }
  Box box() const override;
  std::vector<double> strip_breaks(const std::vector<double>& kinks) const override;
  std::array<double, 2> strip(double y) const override;
  /// Polar sectors about x: r in [0, R(theta)], R = delta or the distance to the surface d/sin,
  /// split where R changes regime and where a kink level crosses; each sector is a rectangle in
  /// (theta, r) and the integrands (W analytic in r^2) are smooth on it.
  std::vector<Patch> patches(const std::vector<double>& kinks) const override;
  std::optional<SurfacePiece> surface() const override;
  std::unique_ptr<Geometry> at(std::array<double, 2> x) const override {
    return std::make_unique<FlatGeometry>(x, delta_);
  }
  std::vector<double> gamma_star_kinks() const override { return {-delta_}; }
  /// A column through x, rows at y = -(k + 1/2) dx: the surface on a cell face.
  std::array<double, 2> lattice_origin(double dx) const override { return {x_[0], -dx / 2}; }

 private:
  std::array<double, 2> x_;
  double delta_;
};

/// Fluid inside the disc |x* - c| <= R (a drop); horizontal strips (Omega* is convex).
class DiscGeometry final : public Geometry {
 public:
  DiscGeometry(std::array<double, 2> x, double delta, std::array<double, 2> centre, double radius)
      : x_(x), delta_(delta), c_(centre), R_(radius) {}
  std::array<double, 2> point() const override { return x_; }
  double support() const override { return delta_; }
  bool fluid(double xs, double ys) const override;
  Box box() const override;
  /// The support's and the disc's lowest and highest points and the heights where the circles
  /// cross.
  std::vector<double> strip_breaks(const std::vector<double>& kinks) const override;
  std::array<double, 2> strip(double y) const override;
  /// The arc of the disc inside the support, t the polar angle about the centre.
  std::optional<SurfacePiece> surface() const override;
  std::unique_ptr<Geometry> at(std::array<double, 2> x) const override {
    return std::make_unique<DiscGeometry>(x, delta_, c_, R_);
  }
  std::vector<double> gamma_star_kinks() const override { return {}; }
  /// The lattice through x (x is a particle).
  std::array<double, 2> lattice_origin(double) const override { return x_; }

 private:
  std::array<double, 2> x_;
  double delta_;
  std::array<double, 2> c_;
  double R_;
};

/// Fluid below the wave y = A sin(k x + phi); vertical strips [x - delta, x + delta] in x, each
/// [y - Y, min(y + Y, wave)] in y, broken where the wave crosses the support circle (roots found
/// by sampling and bracketing; a tangency is not resolved, which the study's points avoid).
class WaveGeometry final : public Geometry {
 public:
  WaveGeometry(std::array<double, 2> x, double delta, double amplitude, double wavenumber,
               double phase);
  std::array<double, 2> point() const override { return x_; }
  double support() const override { return delta_; }
  bool fluid(double xs, double ys) const override { return ys <= wave(xs); }
  Box box() const override;
  int strip_axis() const override { return 0; }
  std::vector<double> strip_breaks(const std::vector<double>& kinks) const override;
  std::array<double, 2> strip(double x) const override;
  /// The wave between its first and last crossing of the support circle, t = x*.
  std::optional<SurfacePiece> surface() const override;
  std::unique_ptr<Geometry> at(std::array<double, 2> x) const override {
    return std::make_unique<WaveGeometry>(x, delta_, A_, k_, phi_);
  }
  std::vector<double> gamma_star_kinks() const override { return {}; }
  std::array<double, 2> lattice_origin(double) const override { return x_; }
  double wave(double xs) const;

 private:
  std::array<double, 2> x_;
  double delta_, A_, k_, phi_;
  std::vector<double> crossings_;  ///< x* where the wave crosses the support circle, ascending
};

/// Gamma at a node x*, for the C forms.
using GammaStar = std::function<double(double xs, double ys)>;

struct Fields {
  Polynomial2 p, u, v;
};

/// One quantity at one point.
class Problem {
 public:
  Problem(Quantity q, const AnyKernel& kernel, const Fields& fields,
          std::shared_ptr<const Geometry> geometry, GammaStar gamma_star = {});
  Quantity quantity() const { return q_; }
  int components() const { return bench::components(q_); }
  const Geometry& geometry() const { return *geo_; }
  std::shared_ptr<const Geometry> geometry_ptr() const { return geo_; }
  const AnyKernel& kernel() const { return kernel_; }
  const Fields& fields() const { return fields_; }
  /// Volume integrand at x* (zero outside Omega*), components() values.
  void volume(double xs, double ys, double* out) const;
  /// The same with Gamma(x*) and Gamma(x) given (the lattice supplies its discrete Gamma_j,
  /// Gamma_i).
  void volume_with(double xs, double ys, double gamma_star, double gamma_x, double* out) const;
  /// Surface integrand at x* with normal n (only div u full has one).
  bool has_surface() const { return q_ == Quantity::divu_full && geo_->surface().has_value(); }
  void surface(const double* xs, const double* normal, double* out) const;
  /// Gamma(x) (for gradp_C) and the C-form factor, from the Gamma(x*) provider.
  double gamma_x() const { return gamma_x_; }
  /// Levels where the integrand is not smooth (Gamma(x*) kinks for the C forms).
  std::vector<double> kinks() const;
  /// Natural scale of the quantity (1, 1/h, P/h, U/h as in
  /// tests/reference/flat_reference.test.cpp).
  double scale() const;

 private:
  Quantity q_;
  AnyKernel kernel_;
  Fields fields_;
  std::shared_ptr<const Geometry> geo_;
  GammaStar gamma_star_;
  double gamma_x_ = 1.0, h_ = 1.0, delta_ = 1.0;
  double p0_ = 0.0, u0_ = 0.0, v0_ = 0.0;
};

/// What a baseline returns for one problem.
struct Estimate {
  std::array<double, 2> value{0.0, 0.0};
  double error_estimate = 0.0;  ///< the method's own estimate (0 if it has none)
  long evaluations = 0;         ///< integrand evaluations (volume + surface)
  bool converged = true;        ///< the method met its target (false: stalled or capped)
};

/// A baseline at one setting (tolerance, node count, calls, lattice spacing).
using Method = std::function<Estimate(const Problem&, double setting)>;

struct MethodInfo {
  std::string name, setting_name, description;
  std::vector<double> settings, quick_settings;  ///< loosest first
  Method run;
  /// Work done once per problem and setting before the timing (the lattice's Gamma_j of every
  /// particle, which an SPH step shares among the neighbours); empty: none.
  std::function<void(const Problem&, double setting)> prepare = nullptr;
  bool own_gamma_star = false;  ///< ignores the Problem's Gamma(x*) provider (the lattice)
  bool c_forms_only = false;    ///< differs from another method only on the C forms
};

}  // namespace fsq::bench
