# The fsq library: one concept per header in lib/fsq/.
add_library(fsq
  fsq/kernel.cpp
)
target_include_directories(fsq PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fsq PUBLIC Boost::boost GSL::gsl Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE fsq_warnings)
target_compile_features(fsq PUBLIC cxx_std_20)
