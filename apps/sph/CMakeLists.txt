add_executable(fsq-sph main.cpp)
target_link_libraries(fsq-sph PRIVATE fsq_sph fsq_warnings CLI11::CLI11)
