add_executable(fsq_sph_tests
  operators.test.cpp
  scene.test.cpp
  flows.test.cpp
  linear_sloshing.test.cpp
  output.test.cpp
  app.test.cpp
)
target_include_directories(fsq_sph_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fsq_sph_tests PRIVATE fsq_sph fsq_warnings GTest::gtest_main)
target_compile_definitions(fsq_sph_tests PRIVATE FSQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                FSQ_BINARY="$<TARGET_FILE:fsq-sph>")
add_dependencies(fsq_sph_tests fsq-sph)
include(GoogleTest)
gtest_discover_tests(fsq_sph_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
