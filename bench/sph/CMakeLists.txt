add_executable(fsq_sph_bench sph.bench.cpp)
target_link_libraries(fsq_sph_bench PRIVATE fsq_sph fsq_warnings benchmark::benchmark)
add_custom_target(bench_sph DEPENDS fsq_sph_bench)
