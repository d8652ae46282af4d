#include "reference.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace fsq::bench {

Reference::Reference(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw std::invalid_argument("cannot read the reference '" + path +
                                "' (run from the repository root, or --reference)");
  std::string line;
  std::map<std::string, std::size_t> column;  // from the header: both CSV layouts have these names
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::vector<std::string> f;
    for (std::string item; std::getline(ss, item, ',');) f.push_back(item);
    if (column.empty()) {
      for (std::size_t i = 0; i < f.size(); ++i) column[f[i]] = i;
      for (const char* c : {"fields", "x", "y", "quantity", "component", "value"})
        if (!column.count(c))
          throw std::invalid_argument("the reference '" + path + "' has no column " + c);
      continue;
    }
    if (f.size() < column.size() || f[column["fields"]] == "linear")
      continue;  // the study's fields: quadratic
    auto& v =
        values_[{std::stod(f[column["x"]]), std::stod(f[column["y"]]), f[column["quantity"]]}];
    v[f[column["component"]] == "y" ? 1 : 0] = std::stod(f[column["value"]]);
  }
  if (values_.empty()) throw std::invalid_argument("no values in the reference '" + path + "'");
}

std::array<double, 2> Reference::at(std::array<double, 2> x, Quantity q) const {
  const auto it = values_.find({x[0], x[1], quantity_name(q)});
  if (it == values_.end())
    throw std::invalid_argument("no reference value for " + quantity_name(q) + " at (" +
                                std::to_string(x[0]) + ", " + std::to_string(x[1]) + ")");
  return it->second;
}

double true_error(const std::array<double, 2>& value, const std::array<double, 2>& ref,
                  int components, double scale) {
  double err = 0, size = scale;
  for (int c = 0; c < components; ++c) {
    err = std::max(err, std::abs(value[c] - ref[c]));
    size = std::max(size, std::abs(ref[c]));
  }
  return std::isfinite(err) ? err / size : 1e300;
}

}  // namespace fsq::bench
