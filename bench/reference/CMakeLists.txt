# fsq_bench_reference: float128 reference values at the work-precision study's depths (issue 6).
# Like tests/reference it uses no fsq header and no fsq library (independence is the point).
add_executable(fsq_bench_reference bench_reference.cpp)
target_link_libraries(fsq_bench_reference PRIVATE Boost::boost OpenMP::OpenMP_CXX quadmath)
target_compile_options(fsq_bench_reference PRIVATE -Wall -Wextra)
