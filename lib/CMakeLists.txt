# The fsq library: one concept per header in lib/fsq/.
add_library(fsq
  fsq/kernel.cpp
  fsq/flat_moments.cpp
  fsq/chebyshev_series.cpp
  fsq/curved_gamma.cpp
  fsq/gaussian_tail_table.cpp
  fsq/chord_moments.cpp
  fsq/polynomial.cpp
  fsq/expression.cpp
  fsq/gamma_table.cpp
  fsq/inverse_gamma_moments.cpp
  fsq/disc_inverse_gamma_moments.cpp
  fsq/polygon_inverse_gamma_moments.cpp
  fsq/wave_inverse_gamma_moments.cpp
  fsq/lipschitz_roots.cpp
  fsq/operators.cpp
  fsq/scene.cpp
  fsq/oracle.cpp
  fsq/curve.cpp
  fsq/polygon_frame.cpp
  fsq/surface.cpp
  fsq/support_moments.cpp
  fsq/maps.cpp
  fsq/figures.cpp
  fsq/sweep.cpp
  fsq/table1.cpp
  fsq/domain_integral.cpp
  fsq/exchanged_forms.cpp
  fsq/table2.cpp
)
target_include_directories(fsq PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fsq PUBLIC Boost::boost GSL::gsl Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE fsq_warnings OpenMP::OpenMP_CXX)
target_compile_features(fsq PUBLIC cxx_std_20)

# The particle solver (issue 7) lives in lib/sph/ with its own target fsq_sph.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sph/CMakeLists.txt)
  add_subdirectory(sph)
endif()

# The oracle against particles (issue 8): snapshots, particle sums (reusing fsq_sph's cell list
# and pair coefficients) and the cross-check.
if(TARGET fsq_sph)
  add_library(fsq_crosscheck fsq/snapshot.cpp fsq/particle_sum.cpp fsq/crosscheck.cpp)
  target_link_libraries(fsq_crosscheck PUBLIC fsq fsq_sph PRIVATE fsq_warnings)
endif()
