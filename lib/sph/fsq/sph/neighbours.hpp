// Cell-linked-list neighbour search and the pair list every SPH operator sums over.
//
// Rows are the fluid particles i < n_fluid; the entries of a row are every other point j of the
// cloud (fluid or ghost) with |x_i - x_j| < support, in a fixed order (the 3 x 3 cells row by
// row, ascending index within a cell): deterministic and independent of the thread count. For each
// pair the kernel is evaluated once:
//   W_ij = W(r_ij),  F_ij = W'(r_ij) / r_ij,  so that  grad_i W_ij = F_ij (x_i - x_j).
// W_ij = W_ji and F_ij = F_ji exactly (r^2 is computed symmetrically), which makes the
// antisymmetric forms conserve momentum to round-off.
#pragma once

#include <cstdint>
#include <vector>

#include "fsq/kernels/kernel.hpp"
#include "fsq/sph/particles.hpp"

namespace fsq::sph {

/// Row loops run on OpenMP threads only above this many fluid rows: below it the fork/join
/// overhead (and spinning threads on a busy machine) costs more than the loop. Results do not
/// depend on it (every loop is a gather with a per-row sum). Tests set 0 to exercise threads.
inline int parallel_min_rows = 4096;

struct PairList {
  std::vector<std::int64_t> offset;  ///< row i spans [offset[i], offset[i+1])
  std::vector<int> j;
  std::vector<double> W, F;
  double w0 = 0;  ///< W(0), the self term of Gamma

  std::int64_t pairs() const { return offset.empty() ? 0 : offset.back(); }
};

/// Uniform grid of square cells of side >= support over the bounding box of the points.
class CellList {
 public:
  CellList(const Array& x, const Array& y, double cell_size);
  /// Calls f(j) for every point j in the 3x3 block of cells around (px, py), cell by cell.
  template <class F>
  void for_each_candidate(double px, double py, F&& f) const;

 private:
  int cell_x(double px) const;
  int cell_y(double py) const;
  double x0_, y0_, size_;
  int nx_, ny_;
  std::vector<int> start_, sorted_;
};

template <class F>
void CellList::for_each_candidate(double px, double py, F&& f) const {
  const int cx = cell_x(px), cy = cell_y(py);
  for (int iy = std::max(cy - 1, 0); iy <= std::min(cy + 1, ny_ - 1); ++iy) {
    for (int ix = std::max(cx - 1, 0); ix <= std::min(cx + 1, nx_ - 1); ++ix) {
      const int c = iy * nx_ + ix;
      for (int k = start_[c]; k < start_[c + 1]; ++k) f(sorted_[k]);
    }
  }
}

/// Builds the pair list of the cloud's fluid rows with the given kernel.
PairList build_pairs(const Cloud& cloud, const AnyKernel& kernel);
/// The same into an existing list, reusing its storage (no page faults on every step).
void build_pairs(const Cloud& cloud, const AnyKernel& kernel, PairList& out);

/// Gamma_i = sum_j W_ij V_j, self term included (the discrete eq. 10), for the fluid rows.
void shepard_gamma(const PairList& pairs, Cloud& cloud);

}  // namespace fsq::sph
