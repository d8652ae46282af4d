// Bad input raises ValueError with the one-line message the command line prints for it (less
// "fsq: "): a scene's from SceneError, a particle field's from SnapshotError. The conversions'
// own faults (an array of the wrong shape) are thrown as std::invalid_argument, ValueError too.
#include <stdexcept>

#include "fsq/oracle/scene.hpp"
#include "fsq/particles/snapshot.hpp"
#include "module.hpp"

namespace fsq::python {

void add_errors(pybind11::module_&) {
  pybind11::register_exception_translator([](std::exception_ptr e) {
    try {
      if (e) std::rethrow_exception(e);
    } catch (const SceneError& error) {
      PyErr_SetString(PyExc_ValueError, error.what());
    } catch (const SnapshotError& error) {
      PyErr_SetString(PyExc_ValueError, error.what());
    }
  });
}

}  // namespace fsq::python
