# A program outside fsq's tree that uses the installed fsq, as a particle code's test would:
#   cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH=<fsq's install prefix>
#   cmake --build build/consumer && build/consumer/fsq_consumer
cmake_minimum_required(VERSION 3.25)
project(fsq_consumer LANGUAGES CXX)

find_package(fsq 0.1 REQUIRED CONFIG)

add_executable(fsq_consumer main.cpp)
target_link_libraries(fsq_consumer PRIVATE fsq::fsq)
