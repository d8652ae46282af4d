// fsq._fsq: the C++ side of the Python module fsq (docs/python.md). The package python/fsq/
// wraps it with keyword arguments, docstrings and the AccuracyNotReached check.
#include "module.hpp"

#include <pybind11/stl.h>

#include "fsq/fsq.hpp"
#include "fsq/kernels/kernel.hpp"

PYBIND11_MODULE(_fsq, m) {
  m.doc() = "fsq's C++ core: use the package fsq, which wraps it";
  m.attr("__version__") = fsq::kVersion;
  m.attr("kernels") = pybind11::tuple(pybind11::cast(fsq::kernel_names()));
  fsq::python::add_errors(m);
  fsq::python::add_evaluate(m);
  fsq::python::add_particles(m);
}
