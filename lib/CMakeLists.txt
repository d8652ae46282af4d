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
  fsq/kernels/gaussian_kernel.cpp
  fsq/kernels/polynomial_kernel.cpp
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
  fsq/fsq.cpp
)
add_library(fsq::fsq ALIAS fsq)
target_include_directories(fsq PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(fsq PUBLIC Boost::boost GSL::gsl Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE $<BUILD_INTERFACE:fsq_warnings> OpenMP::OpenMP_CXX)
target_compile_features(fsq PUBLIC cxx_std_20)

# The installed package (docs/library.md): the core's public headers (each layer's detail/ stays
# behind), libfsq, the CMake package fsq::fsq and fsq.pc for pkg-config.
install(TARGETS fsq EXPORT fsqTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES fsq/fsq.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fsq)
foreach(layer kernels numerics fields geometry moments operators oracle)
  install(DIRECTORY fsq/${layer}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fsq/${layer}
          FILES_MATCHING PATTERN "*.hpp" PATTERN detail EXCLUDE)
endforeach()
install(EXPORT fsqTargets NAMESPACE fsq:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fsq)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/fsqConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/fsqConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fsq)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fsqConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fsqConfig.cmake ${PROJECT_BINARY_DIR}/fsqConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fsq)
# the prefix relative to the .pc file, so that an install into any --prefix finds its headers
file(RELATIVE_PATH FSQ_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
configure_file(${PROJECT_SOURCE_DIR}/cmake/fsq.pc.in ${PROJECT_BINARY_DIR}/fsq.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/fsq.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

add_subdirectory(fsq/paper)
add_subdirectory(sph)
add_subdirectory(fsq/particles)
