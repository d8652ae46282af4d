// fsq._fsq.evaluate: fsq::evaluate (fsq.hpp) over numpy arrays. The problem goes through the
// scene reader as `fsq eval` reads a file, so bad input has its messages; the batch runs with the
// GIL released, so other Python threads run meanwhile (and may evaluate too).
#include <pybind11/stl.h>

#include <stdexcept>
#include <string>
#include <utility>

#include "arrays.hpp"
#include "fsq/fsq.hpp"
#include "json.hpp"
#include "module.hpp"

namespace fsq::python {
namespace py = pybind11;
namespace {

// OpenMP aborts the process when it cannot make the threads asked for: a typo (threads=10**6)
// is refused rather than allowed to end the interpreter.
constexpr int kMaxThreads = 1024;

py::dict result_of(Batch&& b) {
  py::dict columns, exact;
  for (auto& [name, c] : b.columns)
    columns[py::str(name)] =
        py::make_tuple(numpy_of(std::move(c.value), c.components), numpy_of(std::move(c.error)));
  for (auto& [name, v] : b.exact)
    exact[py::str(name)] = numpy_of(std::move(v), name == "gradp" ? 2 : 1);
  py::dict out;
  out["columns"] = columns;
  out["exact"] = exact;
  out["reached"] = numpy_of_bool(b.reached);
  out["worst_relative"] = numpy_of(std::move(b.worst_relative));
  out["evaluations"] = numpy_of(std::move(b.evaluations));
  return out;
}

py::dict evaluate_batch(const std::string& kernel, double h, double b, const py::object& surface,
                        const std::string& p, const std::array<std::string, 2>& u,
                        const std::vector<std::string>& quantities, double tolerance,
                        const InArray& points, int threads) {
  Problem problem;
  problem.kernel = {kernel, h, b};
  problem.surface = parse_surface(json_of(surface, "surface"));
  problem.p = p;
  problem.u = {u[0], u[1]};
  problem.quantities = quantities;
  problem.tolerance = tolerance;
  const std::vector<std::array<double, 2>> at = points_of(points, "points");
  if (threads > kMaxThreads)
    throw std::invalid_argument("threads: at most " + std::to_string(kMaxThreads) +
                                " (0: OpenMP's default), got " + std::to_string(threads));
  Batch batch;
  {
    py::gil_scoped_release release;
    batch = evaluate(problem, at, threads);
  }
  return result_of(std::move(batch));
}

}  // namespace

void add_evaluate(py::module_& m) {
  m.def("evaluate", &evaluate_batch, py::arg("kernel"), py::arg("h"), py::arg("b"),
        py::arg("surface"), py::arg("p"), py::arg("u"), py::arg("quantities"), py::arg("tolerance"),
        py::arg("points"), py::arg("threads"),
        "fsq::evaluate at an (N, 2) array of points: a dict of columns {name: (value, error)}, "
        "exact, reached, worst_relative, evaluations (fsq.evaluate wraps it)");
}

}  // namespace fsq::python
