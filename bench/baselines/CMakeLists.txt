# The generic baselines of the work-precision study: one method per file, used by
# `fsq bench` (apps/fsq_bench.cpp). Built with the library (no Google Benchmark needed).
find_library(CUBATURE_LIBRARY cubature REQUIRED)
find_path(CUBATURE_INCLUDE_DIR cubature.h REQUIRED)
add_library(fsq_baselines STATIC
  problem.cpp
  nested_strips.cpp
  hcubature.cpp
  hcubature_box.cpp
  hcubature_split.cpp
  gsl_cquad.cpp
  boost_gauss_kronrod.cpp
  boost_tanh_sinh.cpp
  gsl_vegas.cpp
  particle_lattice.cpp
  baselines.cpp
  reference.cpp
  study.cpp
)
target_include_directories(fsq_baselines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CUBATURE_INCLUDE_DIR})
target_link_libraries(fsq_baselines PUBLIC fsq PRIVATE ${CUBATURE_LIBRARY} fsq_warnings)
