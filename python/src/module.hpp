// The parts of the extension fsq._fsq, one file a concept; module.cpp puts them together.
#pragma once

#include <pybind11/pybind11.h>

namespace fsq::python {

void add_errors(pybind11::module_& m);     ///< errors.cpp: fsq's exceptions as Python's
void add_evaluate(pybind11::module_& m);   ///< evaluate.cpp: fsq::evaluate over numpy arrays
void add_particles(pybind11::module_& m);  ///< particles.cpp: particle sums, the cross-check

}  // namespace fsq::python
