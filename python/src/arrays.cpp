#include "arrays.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace fsq::python {
namespace py = pybind11;
namespace {

std::string shape_text(const InArray& a) {
  std::string s = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k)
    s += (k ? ", " : "") + std::to_string(a.shape(k)) + (a.ndim() == 1 ? "," : "");
  return s + ")";
}

/// A numpy array over the vector's storage: the vector moves to the heap, a capsule deletes it.
template <class T>
py::array adopt(std::vector<T>&& v, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<T>(std::move(v));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(shape, owned->data(), free_when_done);
}

}  // namespace

std::vector<std::array<double, 2>> points_of(const InArray& a, const std::string& name) {
  if (a.ndim() != 2 || a.shape(1) != 2)
    throw std::invalid_argument(name + ": expected an array of shape (N, 2), got shape " +
                                shape_text(a));
  std::vector<std::array<double, 2>> out(static_cast<std::size_t>(a.shape(0)));
  const double* d = a.data();
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {d[2 * i], d[2 * i + 1]};
  return out;
}

std::vector<double> values_of(const InArray& a, const std::string& name, std::size_t n) {
  if (a.ndim() != 1)
    throw std::invalid_argument(name + ": expected a 1-D array, got shape " + shape_text(a));
  const auto size = static_cast<std::size_t>(a.shape(0));
  if (n != std::string::npos && size != n)
    throw std::invalid_argument(name + ": has " + std::to_string(size) + " values, x has " +
                                std::to_string(n));
  return {a.data(), a.data() + size};
}

py::array numpy_of(std::vector<double>&& v, std::size_t components) {
  const auto n = static_cast<py::ssize_t>(v.size() / components);
  if (components == 1) return adopt(std::move(v), {n});
  return adopt(std::move(v), {n, static_cast<py::ssize_t>(components)});
}

py::array numpy_of(std::vector<int>&& v) {
  const auto n = static_cast<py::ssize_t>(v.size());
  return adopt(std::move(v), {n});
}

py::array numpy_of_bool(const std::vector<std::uint8_t>& v) {
  py::array_t<bool> out(static_cast<py::ssize_t>(v.size()));
  std::transform(v.begin(), v.end(), out.mutable_data(), [](std::uint8_t r) { return r != 0; });
  return out;
}

}  // namespace fsq::python
