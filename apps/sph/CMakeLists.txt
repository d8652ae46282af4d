add_executable(fsq-sph main.cpp)
target_link_libraries(fsq-sph PRIVATE fsq_sph fsq_warnings CLI11::CLI11)
add_executable(fsq-sph-validate validate.cpp)
target_link_libraries(fsq-sph-validate PRIVATE fsq_sph fsq_warnings CLI11::CLI11)
