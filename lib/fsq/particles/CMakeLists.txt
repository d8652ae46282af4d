# fsq_particles: the oracle against particles: snapshots of particle codes, the particle sums of
# each form (with fsq_sph's cell list and pair coefficients) and the cross-check (docs/crosscheck.md).
add_library(fsq_particles snapshot.cpp particle_sum.cpp crosscheck.cpp vtp.cpp)
target_link_libraries(fsq_particles PUBLIC fsq fsq_sph PRIVATE fsq_warnings)
