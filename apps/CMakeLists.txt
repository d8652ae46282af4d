# Command-line front ends: thin over lib/.
add_executable(fsq-cli fsq.cpp fsq_figures.cpp fsq_maps.cpp fsq_bench.cpp fsq_bench_report.cpp fsq_table1.cpp
                       fsq_table2.cpp fsq_crosscheck.cpp)
set_target_properties(fsq-cli PROPERTIES OUTPUT_NAME fsq)
target_link_libraries(fsq-cli PRIVATE fsq fsq_paper fsq_baselines fsq_particles fsq_warnings CLI11::CLI11)
install(TARGETS fsq-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The sharpness report: fsq's estimates against their true errors over every reference file
# (reads them with the reference tests' tests/support/reference_rows.hpp).
add_executable(fsq_sharpness fsq_sharpness.cpp)
target_include_directories(fsq_sharpness PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fsq_sharpness PRIVATE fsq fsq_warnings)
target_compile_definitions(fsq_sharpness PRIVATE FSQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sph/CMakeLists.txt)
  add_subdirectory(sph)
endif()
