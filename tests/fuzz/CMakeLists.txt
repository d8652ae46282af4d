# libFuzzer targets (configure preset "fuzz": clang, ASan + UBSan); .ci/fuzz builds and runs them.
foreach(target fuzz_expression fuzz_scene fuzz_snapshot)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE fsq fsq_warnings)
  if(target STREQUAL fuzz_snapshot)
    target_link_libraries(${target} PRIVATE fsq_particles)
  endif()
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
