# GoogleTest suite, mirroring lib/fsq/. Each test names its reference and its tolerance.
add_executable(fsq_tests
  kernel.test.cpp
  chord_bounds.test.cpp
  polynomial.test.cpp
  expression.test.cpp
  flat_oracle.test.cpp
  flat_reference.test.cpp
  flat_gamma_cap.test.cpp
  figures.test.cpp
  claims.test.cpp
  cli.test.cpp
  curved.test.cpp
  curved_reference.test.cpp
  curved_cd_reference.test.cpp
  curved_gamma.test.cpp
  disc_inverse_gamma.test.cpp
  polygon_inverse_gamma.test.cpp
  wave_inverse_gamma.test.cpp
  sweep.test.cpp
  bench.test.cpp
  baselines.test.cpp
  bad_inputs.test.cpp
  long_runs.test.cpp
  table1.test.cpp
  table2.test.cpp
  invariance.test.cpp
  radial_rounding.test.cpp
  ordinary_scenes.test.cpp
)
target_link_libraries(fsq_tests PRIVATE fsq fsq_baselines fsq_warnings GTest::gtest_main
                      quadmath)  # float128 Owen's T (polygon_inverse_gamma.test.cpp)
target_compile_definitions(fsq_tests PRIVATE FSQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                            FSQ_BINARY="$<TARGET_FILE:fsq-cli>")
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
# fsq crosscheck (issue 8): its own binary, since it links the solver library (fsq_sph)
if(TARGET fsq_crosscheck)
  add_executable(fsq_crosscheck_tests crosscheck.test.cpp)
  target_link_libraries(fsq_crosscheck_tests PRIVATE fsq_crosscheck fsq_warnings GTest::gtest_main)
  target_compile_definitions(fsq_crosscheck_tests PRIVATE FSQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                        FSQ_BINARY="$<TARGET_FILE:fsq-cli>")
  add_dependencies(fsq_crosscheck_tests fsq-cli)
  gtest_discover_tests(fsq_crosscheck_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sph/CMakeLists.txt)
  add_subdirectory(sph)
endif()
