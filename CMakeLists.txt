cmake_minimum_required(VERSION 3.25)
project(fsq VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Exact quadrature of continuous SPH integrals near a free surface")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS ON)  # GNU extensions: __float128 for the high-precision references
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(FSQ_WERROR "Treat warnings as errors (CI)" OFF)
option(FSQ_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FSQ_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FSQ_BUILD_BENCH "Build the Google Benchmark binaries" ON)
option(FSQ_PYTHON "Build the Python module fsq (python/, docs/python.md)" ON)

add_library(fsq_warnings INTERFACE)
target_compile_options(fsq_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${FSQ_WERROR}>:-Werror>)
if(FSQ_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
option(FSQ_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; run by .ci/fuzz)" OFF)
if(FSQ_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(GSL REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)

add_subdirectory(lib)
add_subdirectory(bench/baselines)  # the work-precision baselines, linked into `fsq bench`
add_subdirectory(apps)
if(FSQ_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
  option(FSQ_BUILD_TOOLS "Build the high-precision reference generator tools/reference" ON)
  if(FSQ_BUILD_TOOLS)
    add_subdirectory(tools/reference)
  endif()
endif()
if(FSQ_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(FSQ_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(FSQ_PYTHON)
  add_subdirectory(python)  # after the tests: its pytest suite is one of them
endif()
