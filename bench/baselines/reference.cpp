#include "reference.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fsq::bench {

Reference::Reference(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw std::invalid_argument("cannot read the reference '" + path + "' (run from the repository root, or --reference)");
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {  // kernel,h,b,fields,x,y,d_over_delta,quantity,component,value,error
      header = true;
      continue;
    }
    std::stringstream ss(line);
    std::string f[11];
    for (auto& s : f) std::getline(ss, s, ',');
    auto& v = values_[{std::stod(f[5]), f[7]}];
    v[f[8] == "y" ? 1 : 0] = std::stod(f[9]);
  }
  if (values_.empty()) throw std::invalid_argument("no values in the reference '" + path + "'");
}

std::array<double, 2> Reference::at(double y, Quantity q) const {
  const auto it = values_.find({y, quantity_name(q)});
  if (it == values_.end())
    throw std::invalid_argument("no reference value for " + quantity_name(q) + " at y = " + std::to_string(y));
  return it->second;
}

double true_error(const std::array<double, 2>& value, const std::array<double, 2>& ref, int components, double scale) {
  double err = 0, size = scale;
  for (int c = 0; c < components; ++c) {
    err = std::max(err, std::abs(value[c] - ref[c]));
    size = std::max(size, std::abs(ref[c]));
  }
  return std::isfinite(err) ? err / size : 1e300;
}

}  // namespace fsq::bench
