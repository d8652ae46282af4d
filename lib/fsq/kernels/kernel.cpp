#include "fsq/kernels/kernel.hpp"

#include <stdexcept>

namespace fsq {

// The polynomial kernels' pieces, in ascending powers of q, each scaled to dyadic rational
// coefficients (the last argument: the factor over the literature's shape, which the derived
// normalisation absorbs): their re-expansions about the breaks are then exact, and the edge's
// zeros exactly zero.

WendlandC2Kernel::WendlandC2Kernel(double h)
    // (1 - q/2)^4 (2q + 1) = 1 - 5/2 q^2 + 5/2 q^3 - 15/16 q^4 + 1/8 q^5
    : PiecewisePolynomialKernel("wendland_c2", h, 1, {0.0, 2.0, 2.0, 2.0},
                                {{{1.0, 0.0, -2.5, 2.5, -15.0 / 16.0, 0.125}, {}, {}}}) {}

WendlandC4Kernel::WendlandC4Kernel(double h)
    // 12 (1 - q/2)^6 (35/12 q^2 + 3q + 1)
    //   = 12 - 28 q^2 + 105/2 q^4 - 56 q^5 + 105/4 q^6 - 6 q^7 + 35/64 q^8
    : PiecewisePolynomialKernel(
          "wendland_c4", h, 1, {0.0, 2.0, 2.0, 2.0},
          {{{12.0, 0.0, -28.0, 0.0, 52.5, -56.0, 26.25, -6.0, 35.0 / 64.0}, {}, {}}}, 12.0) {}

WendlandC6Kernel::WendlandC6Kernel(double h)
    // 4 (1 - q/2)^8 (4q^3 + 25/4 q^2 + 4q + 1) = 4 - 11 q^2 + 33/2 q^4 - 231/8 q^6 + 33 q^7
    //   - 1155/64 q^8 + 11/2 q^9 - 231/256 q^10 + 1/16 q^11
    : PiecewisePolynomialKernel("wendland_c6", h, 1, {0.0, 2.0, 2.0, 2.0},
                                {{{4.0, 0.0, -11.0, 0.0, 16.5, 0.0, -231.0 / 8.0, 33.0,
                                   -1155.0 / 64.0, 5.5, -231.0 / 256.0, 1.0 / 16.0},
                                  {},
                                  {}}},
                                4.0) {}

CubicSplineKernel::CubicSplineKernel(double h)
    // (2 - q)^3 / 4 = 2 - 3 q + 3/2 q^2 - 1/4 q^3
    : PiecewisePolynomialKernel("cubic_spline", h, 2, {0.0, 1.0, 2.0, 2.0},
                                {{{1.0, 0.0, -1.5, 0.75}, {2.0, -3.0, 1.5, -0.25}, {}}}) {}

QuinticSplineKernel::QuinticSplineKernel(double h)
    // (3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5 on [0, 1), (3-q)^5 - 6 (2-q)^5 on [1, 2), (3-q)^5 on [2, 3)
    : PiecewisePolynomialKernel("quintic_spline", h, 3, {0.0, 1.0, 2.0, 3.0},
                                {{{66.0, 0.0, -60.0, 0.0, 30.0, -10.0},
                                  {51.0, 75.0, -210.0, 150.0, -45.0, 5.0},
                                  {243.0, -405.0, 270.0, -90.0, 15.0, -1.0}}}) {}

LucyKernel::LucyKernel(double h)
    // (1 + 3q) (1 - q)^3 = 1 - 6 q^2 + 8 q^3 - 3 q^4
    : PiecewisePolynomialKernel("lucy", h, 1, {0.0, 1.0, 1.0, 1.0},
                                {{{1.0, 0.0, -6.0, 8.0, -3.0}, {}, {}}}) {}

const std::vector<std::string>& kernel_names() {
  static const std::vector<std::string> names{"gaussian",    "wendland_c2",  "wendland_c4",
                                              "wendland_c6", "cubic_spline", "quintic_spline",
                                              "lucy"};
  return names;
}

AnyKernel make_kernel(const std::string& type, double h, double b) {
  if (type == "gaussian") return GaussianKernel(h, b);
  if (type == "wendland_c2") return WendlandC2Kernel(h);
  if (type == "wendland_c4") return WendlandC4Kernel(h);
  if (type == "wendland_c6") return WendlandC6Kernel(h);
  if (type == "cubic_spline") return CubicSplineKernel(h);
  if (type == "quintic_spline") return QuinticSplineKernel(h);
  if (type == "lucy") return LucyKernel(h);
  std::string expected;
  for (const auto& n : kernel_names()) expected += (expected.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown kernel type '" + type + "' (expected one of " + expected +
                              ")");
}

}  // namespace fsq
