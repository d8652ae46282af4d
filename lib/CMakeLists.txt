# The fsq libraries, one folder per layer under lib/fsq/ (docs/architecture.md), included as
# "fsq/<layer>/<header>.hpp"; each layer's single-consumer internals sit in its detail/.
#
#   fsq            the oracle core: kernels -> numerics -> fields -> geometry -> moments ->
#                  operators -> oracle
#   fsq_paper      the paper's studies (figures, maps, Tables I and II) over the core
#   fsq_sph        the particle solver (lib/sph/)
#   fsq_particles  the oracle against particles: snapshots, particle sums, the cross-check
add_library(fsq
  fsq/kernels/kernel.cpp
  fsq/kernels/detail/gaussian_tail_table.cpp
  fsq/numerics/chebyshev_series.cpp
  fsq/numerics/lipschitz_roots.cpp
  fsq/fields/polynomial.cpp
  fsq/fields/expression.cpp
  fsq/geometry/curve.cpp
  fsq/geometry/polygon_frame.cpp
  fsq/geometry/surface.cpp
  fsq/geometry/flat_surface.cpp
  fsq/geometry/disc_surface.cpp
  fsq/geometry/polygon_surface.cpp
  fsq/geometry/wave_surface.cpp
  fsq/geometry/detail/wave_loci.cpp
  fsq/moments/flat_moments.cpp
  fsq/moments/chord_moments.cpp
  fsq/moments/support_moments.cpp
  fsq/moments/gamma_table.cpp
  fsq/moments/inverse_gamma_moments.cpp
  fsq/moments/inverse_gamma_band.cpp
  fsq/moments/flat_inverse_gamma_moments.cpp
  fsq/moments/disc_inverse_gamma_moments.cpp
  fsq/moments/polygon_inverse_gamma_moments.cpp
  fsq/moments/wave_inverse_gamma_moments.cpp
  fsq/moments/detail/curved_gamma.cpp
  fsq/operators/operators.cpp
  fsq/oracle/scene.cpp
  fsq/oracle/oracle.cpp
  fsq/oracle/sweep.cpp
)
target_include_directories(fsq PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fsq PUBLIC Boost::boost GSL::gsl Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE fsq_warnings OpenMP::OpenMP_CXX)
target_compile_features(fsq PUBLIC cxx_std_20)

add_subdirectory(fsq/paper)
add_subdirectory(sph)
add_subdirectory(fsq/particles)
