# Command-line front ends: thin over lib/.
add_executable(fsq-cli fsq.cpp fsq_figures.cpp fsq_maps.cpp fsq_bench.cpp fsq_bench_report.cpp fsq_table1.cpp
                       fsq_table2.cpp fsq_crosscheck.cpp)
set_target_properties(fsq-cli PROPERTIES OUTPUT_NAME fsq)
target_link_libraries(fsq-cli PRIVATE fsq fsq_baselines fsq_crosscheck fsq_warnings CLI11::CLI11)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sph/CMakeLists.txt)
  add_subdirectory(sph)
endif()
