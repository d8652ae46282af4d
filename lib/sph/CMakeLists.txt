# fsq_sph: a small 2-D weakly compressible SPH solver with the operator pairs of
# Colagrossi, Antuono & Le Touze, Phys. Rev. E 79, 056701 (2009), Table II.
add_library(fsq_sph
  fsq/sph/neighbours.cpp
  fsq/sph/formulation.cpp
  fsq/sph/walls.cpp
  fsq/sph/scene.cpp
  fsq/sph/solver.cpp
  fsq/sph/output.cpp
  fsq/sph/linear_sloshing.cpp
  fsq/sph/elliptical_drop.cpp
  fsq/sph/validation.cpp
)
target_include_directories(fsq_sph PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fsq_sph PUBLIC fsq Eigen3::Eigen nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
                      PRIVATE fsq_warnings)
target_compile_features(fsq_sph PUBLIC cxx_std_20)
