# The GoogleTest suite, one folder per kind (docs/testing.md): unit/<layer>/ holds the unit tests
# of a layer of lib/fsq/ (api for fsq.hpp, kernels, fields, geometry, moments, oracle; numerics
# and operators are tested through moments/ and oracle/); reference/ compares with the float128
# files of tools/reference; cli/ runs the fsq binary; paper/ the paper's figures, claims and tables
# and the work-precision study; particles/ the cross-check against particle snapshots; sph/ the
# solver. support/ holds their shared helpers.
# Each test names its reference and its tolerance.
add_executable(fsq_tests
  unit/api/fsq.test.cpp
  unit/kernels/kernel.test.cpp
  unit/kernels/radial_rounding.test.cpp
  unit/fields/polynomial.test.cpp
  unit/fields/expression.test.cpp
  unit/geometry/local_surface.test.cpp
  unit/moments/chord_bounds.test.cpp
  unit/moments/flat_gamma_cap.test.cpp
  unit/moments/curved_gamma.test.cpp
  unit/moments/disc_inverse_gamma.test.cpp
  unit/moments/polygon_inverse_gamma.test.cpp
  unit/moments/wave_inverse_gamma.test.cpp
  unit/oracle/flat_surface_oracle.test.cpp
  unit/oracle/curved.test.cpp
  unit/oracle/invariance.test.cpp
  unit/oracle/every_kernel.test.cpp
  unit/oracle/sweep.test.cpp
  reference/flat_reference.test.cpp
  reference/curved_reference.test.cpp
  reference/curved_cd_reference.test.cpp
  cli/cli.test.cpp
  cli/bad_inputs.test.cpp
  cli/ordinary_scenes.test.cpp
  cli/long_runs.test.cpp
  paper/figures.test.cpp
  paper/claims.test.cpp
  paper/table1.test.cpp
  paper/table2.test.cpp
  paper/baselines.test.cpp
  paper/bench.test.cpp
)
target_link_libraries(fsq_tests PRIVATE fsq fsq_paper fsq_baselines fsq_warnings GTest::gtest_main
                      quadmath)  # float128 Owen's T (unit/moments/polygon_inverse_gamma.test.cpp)
target_include_directories(fsq_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fsq_tests PRIVATE FSQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                            FSQ_BINARY="$<TARGET_FILE:fsq-cli>"
                                            FSQ_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(fsq_tests fsq-cli)
include(GoogleTest)
gtest_discover_tests(fsq_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
# Every estimate at least its true error against every reference file (apps/fsq_sharpness.cpp;
# --quick leaves out the wave's C and D forms, seconds a point). Sharpness is reported, not asserted.
add_test(NAME SharpnessReport.EveryEstimateAtLeastItsTrueError
         COMMAND fsq_sharpness --quick --out ${CMAKE_CURRENT_BINARY_DIR}/sharpness_quick.md)
set_tests_properties(SharpnessReport.EveryEstimateAtLeastItsTrueError PROPERTIES TIMEOUT 600)
# the same at a loose tolerance, where the adaptive rules stop early and other nodes are met
add_test(NAME SharpnessReport.EveryEstimateAtLeastItsTrueErrorAtTolerance1e-7
         COMMAND fsq_sharpness --quick --tolerance 1e-7
                 --out ${CMAKE_CURRENT_BINARY_DIR}/sharpness_quick_tol1e-7.md)
set_tests_properties(SharpnessReport.EveryEstimateAtLeastItsTrueErrorAtTolerance1e-7 PROPERTIES TIMEOUT 600)
# fsq crosscheck: its own binary, since it links the solver library (fsq_sph)
if(TARGET fsq_particles)
  add_executable(fsq_crosscheck_tests particles/crosscheck.test.cpp)
  target_link_libraries(fsq_crosscheck_tests PRIVATE fsq_particles fsq_warnings GTest::gtest_main)
  target_include_directories(fsq_crosscheck_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(fsq_crosscheck_tests PRIVATE FSQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                        FSQ_BINARY="$<TARGET_FILE:fsq-cli>")
  add_dependencies(fsq_crosscheck_tests fsq-cli)
  gtest_discover_tests(fsq_crosscheck_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sph/CMakeLists.txt)
  add_subdirectory(sph)
endif()
