// numpy arrays in and out. In: any array-like numpy can convert to float64 (ints, a strided or
// Fortran-ordered view), copied into C order; a wrong shape or length is std::invalid_argument
// (ValueError) naming the argument. Out: a std::vector handed to numpy without a copy, the array
// owning it.
#pragma once

#include <pybind11/numpy.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fsq::python {

using InArray = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;

/// An (N, 2) array of points.
std::vector<std::array<double, 2>> points_of(const InArray& a, const std::string& name);
/// A 1-D array of n values (n = its own length when n is npos).
std::vector<double> values_of(const InArray& a, const std::string& name,
                              std::size_t n = std::string::npos);

/// shape (n) when components is 1, else (n, components).
pybind11::array numpy_of(std::vector<double>&& v, std::size_t components = 1);
pybind11::array numpy_of(std::vector<int>&& v);
pybind11::array numpy_of_bool(const std::vector<std::uint8_t>& v);

}  // namespace fsq::python
