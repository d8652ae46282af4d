#include "json.hpp"

#include <stdexcept>

namespace fsq::python {
namespace py = pybind11;
namespace {

// Deeper than any scene: a list that holds itself would otherwise recurse until the stack ends.
constexpr int kMaxDepth = 32;

nlohmann::json json_at(const py::handle& value, const std::string& where, int depth) {
  if (depth > kMaxDepth)
    throw std::invalid_argument(where + ": nested more than " + std::to_string(kMaxDepth) +
                                " levels deep");
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    try {
      return value.cast<long long>();
    } catch (const py::cast_error&) {  // beyond 64 bits: as JSON's reader takes it, a double
      return value.cast<double>();
    }
  }
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, item] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key))
        throw std::invalid_argument(
            where + ": a key is not a string: " + py::repr(key).cast<std::string>());
      const auto k = key.cast<std::string>();
      out[k] = json_at(item, where + "." + k, depth + 1);
    }
    return out;
  }
  if (py::hasattr(value, "tolist"))
    return json_at(value.attr("tolist")(), where, depth + 1);  // numpy
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    nlohmann::json out = nlohmann::json::array();
    std::size_t i = 0;
    for (const auto& item : value)
      out.push_back(json_at(item, where + "[" + std::to_string(i++) + "]", depth + 1));
    return out;
  }
  throw std::invalid_argument(where + ": " + py::repr(py::type::of(value)).cast<std::string>() +
                              " has no JSON form");
}

}  // namespace

nlohmann::json json_of(const py::handle& value, const std::string& where) {
  return json_at(value, where, 0);
}

}  // namespace fsq::python
