# The float128 reference generators (README.md). Works both as a subdirectory of fsq (top-level
# CMakeLists.txt) and stand-alone:
#   cmake -S tools/reference -B /tmp/refbuild -DCMAKE_BUILD_TYPE=Release && cmake --build /tmp/refbuild
# It deliberately uses no fsq header and no fsq library (independence is the point); the three
# programs share float128_common.hpp among themselves only.
cmake_minimum_required(VERSION 3.25)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(fsq_flat_reference LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS ON)  # GNU extensions: __float128
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  find_package(Boost 1.74 REQUIRED)
  find_package(OpenMP REQUIRED)
endif()

# fsq_flat_reference: the flat free surface (SPEC.md).
add_executable(fsq_flat_reference flat_reference.cpp)
target_link_libraries(fsq_flat_reference PRIVATE Boost::boost OpenMP::OpenMP_CXX quadmath)
target_compile_options(fsq_flat_reference PRIVATE -Wall -Wextra)
set_target_properties(fsq_flat_reference PROPERTIES CXX_EXTENSIONS ON)

# fsq_curved_reference: the same for disc / polygon / wave free surfaces (CURVED_SPEC.md).
add_executable(fsq_curved_reference curved_reference.cpp)
target_link_libraries(fsq_curved_reference PRIVATE Boost::boost OpenMP::OpenMP_CXX quadmath)
target_compile_options(fsq_curved_reference PRIVATE -Wall -Wextra)
set_target_properties(fsq_curved_reference PROPERTIES CXX_EXTENSIONS ON)

# fsq_bench_reference: the same at the work-precision study's depths (BENCH.md).
add_executable(fsq_bench_reference bench_reference.cpp)
target_link_libraries(fsq_bench_reference PRIVATE Boost::boost OpenMP::OpenMP_CXX quadmath)
target_compile_options(fsq_bench_reference PRIVATE -Wall -Wextra)
set_target_properties(fsq_bench_reference PROPERTIES CXX_EXTENSIONS ON)
