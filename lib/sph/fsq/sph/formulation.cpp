#include "fsq/sph/formulation.hpp"

#include <algorithm>
#include <stdexcept>

namespace fsq::sph {
namespace {

std::string trim(std::string s) {
  s.erase(std::remove(s.begin(), s.end(), ' '), s.end());
  return s;
}

const char* kAvailable = "available: div B, C, D; grad std, B, S, C, D (e.g. \"B,C\")";

DivForm parse_div(const std::string& s) {
  if (s == "B") return DivB{};
  if (s == "C") return DivC{};
  if (s == "D") return DivD{};
  if (s == "S" || s == "full" || s == "raw")
    throw std::invalid_argument("formulation: div " + s +
                                " needs the free-surface integral (eqs. 21, 23, 38), which a "
                                "particle code cannot evaluate; " +
                                kAvailable);
  throw std::invalid_argument("formulation: unknown div form '" + s + "'; " + kAvailable);
}

GradForm parse_grad(const std::string& s) {
  if (s == "std") return GradStd{};
  if (s == "B") return GradB{};
  if (s == "S") return GradS{};
  if (s == "C") return GradC{};
  if (s == "D") return GradD{};
  if (s == "full")
    throw std::invalid_argument(
        "formulation: grad full needs the free-surface integral (eq. 15); use grad std for the "
        "same volume integral without it; " +
        std::string(kAvailable));
  throw std::invalid_argument("formulation: unknown grad form '" + s + "'; " + kAvailable);
}

}  // namespace

Formulation parse_formulation(const std::string& text) {
  const std::string t = trim(text);
  const auto comma = t.find(',');
  if (comma == std::string::npos)
    throw std::invalid_argument("formulation: expected \"div,grad\" such as \"B,C\", got '" + text +
                                "'");
  return {parse_div(t.substr(0, comma)), parse_grad(t.substr(comma + 1))};
}

std::string Formulation::name() const {
  const auto dn = std::visit([](const auto& f) { return std::string(f.name); }, div);
  const auto gn = std::visit([](const auto& f) { return std::string(f.name); }, grad);
  return dn + "," + gn;
}

bool Formulation::conserves_momenta() const {
  return std::holds_alternative<GradB>(grad) || std::holds_alternative<GradC>(grad) ||
         std::holds_alternative<GradD>(grad);
}

bool Formulation::is_adjoint() const {
  const std::string n = name();
  return n == "B,B" || n == "C,C" || n == "D,D";
}

int Formulation::table_row() const {
  // Rows 1 (full,full) and 2 (S,S) need surface terms and cannot be formed.
  static const char* rows[] = {"", "", "B,std", "B,S", "B,D", "C,C", "D,D", "B,B", "B,C"};
  const std::string n = name();
  for (int r = 2; r < 9; ++r)
    if (n == rows[r]) return r + 1;
  return 0;
}

}  // namespace fsq::sph
