# Google Benchmark binaries (never run as timed tests).
add_executable(fsq_bench flat_bench.cpp)
target_link_libraries(fsq_bench PRIVATE fsq fsq_warnings benchmark::benchmark)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sph/CMakeLists.txt)
  add_subdirectory(sph)
endif()
add_executable(fsq_curved_bench curved_bench.cpp)
target_link_libraries(fsq_curved_bench PRIVATE fsq fsq_warnings benchmark::benchmark)


# The work-precision study as Google Benchmark cases (counters: true error, evaluations)
add_executable(fsq_work_precision_bench work_precision_bench.cpp)
target_link_libraries(fsq_work_precision_bench PRIVATE fsq_baselines fsq_warnings benchmark::benchmark)
target_compile_definitions(fsq_work_precision_bench PRIVATE FSQ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
