// A Python value as the JSON a scene is read from: dict, list or tuple, str, bool, int, float
// (numpy's scalars and arrays too), None. A float NaN stays a NaN, so that the scene reader
// names the field ("scene: surface.radius: must be finite") as it does for a file.
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>

namespace fsq::python {

/// Throws std::invalid_argument (ValueError) for a value JSON has no form for, naming `where`.
nlohmann::json json_of(const pybind11::handle& value, const std::string& where);

}  // namespace fsq::python
