#include "baselines.hpp"

namespace fsq::bench {

std::vector<MethodInfo> all_baselines() {
  return {hcubature_box_method(), hcubature_split_method(),     hcubature_split_nested_method(),
          gsl_cquad_method(),     boost_gauss_kronrod_method(), boost_tanh_sinh_method(),
          gsl_vegas_method(),     particle_lattice_method()};
}

}  // namespace fsq::bench
