#include "fsq/fields/polynomial.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

#include "fsq/numerics/exact_offsets.hpp"

namespace fsq {
namespace {

// Rows of total degree s = i + j are stored one after the other, each by increasing j.
// The position does not depend on the degree of the polynomial, so sums are elementwise.
std::size_t index(int i, int j) {
  const auto s = static_cast<std::size_t>(i) + static_cast<std::size_t>(j);
  return s * (s + 1) / 2 + static_cast<std::size_t>(j);
}

std::size_t storage_size(int degree) { return degree < 0 ? 0 : index(0, degree) + 1; }

std::string format_number(double value) {
  char buffer[32];  // the shortest round-trip form of a double has at most 24 characters
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string monomial(int i, int j) {
  std::string out;
  const auto factor = [&out](const char* variable, int power) {
    if (power == 0) return;
    if (!out.empty()) out += '*';
    out += variable;
    if (power > 1) out += '^' + std::to_string(power);
  };
  factor("x", i);
  factor("y", j);
  return out;
}

}  // namespace

Polynomial2 Polynomial2::constant(double c) {
  Polynomial2 p;
  p.set_coeff(0, 0, c);
  return p;
}

Polynomial2 Polynomial2::x() {
  Polynomial2 p;
  p.set_coeff(1, 0, 1.0);
  return p;
}

Polynomial2 Polynomial2::y() {
  Polynomial2 p;
  p.set_coeff(0, 1, 1.0);
  return p;
}

Polynomial2 Polynomial2::with_degree(int degree) {
  Polynomial2 p;
  p.degree_ = std::max(degree, -1);
  p.coeffs_.assign(storage_size(p.degree_), 0.0);
  return p;
}

void Polynomial2::trim() {
  const auto row_is_zero = [this](int s) {
    const auto first = coeffs_.begin() + static_cast<std::ptrdiff_t>(index(s, 0));
    return std::all_of(first, first + s + 1, [](double c) { return c == 0.0; });
  };
  while (degree_ >= 0 && row_is_zero(degree_)) --degree_;
  coeffs_.resize(storage_size(degree_));
}

double Polynomial2::coeff(int i, int j) const {
  if (i < 0 || j < 0 || static_cast<long long>(i) + j > degree_) return 0.0;
  return coeffs_[index(i, j)];
}

void Polynomial2::set_coeff(int i, int j, double c) {
  if (i < 0 || j < 0) throw std::out_of_range("Polynomial2::set_coeff: negative power");
  const long long s = static_cast<long long>(i) + j;
  if (s > degree_) {
    if (c == 0.0) return;
    if (s > std::numeric_limits<int>::max()) {
      throw std::length_error("Polynomial2::set_coeff: degree too large");
    }
    degree_ = static_cast<int>(s);
    coeffs_.resize(storage_size(degree_), 0.0);
  }
  coeffs_[index(i, j)] = c;
  if (c == 0.0) trim();
}

bool Polynomial2::is_finite() const {
  return std::all_of(coeffs_.begin(), coeffs_.end(), [](double c) { return std::isfinite(c); });
}

double Polynomial2::operator()(double x, double y) const {
  double result = 0.0;
  for (int i = degree_; i >= 0; --i) {
    double row = 0.0;  // sum_j c_ij y^j
    for (int j = degree_ - i; j >= 0; --j) row = row * y + coeffs_[index(i, j)];
    result = result * x + row;
  }
  return result;
}

Polynomial2 Polynomial2::dx() const {
  Polynomial2 r = with_degree(degree_ - 1);
  for (int i = 1; i <= degree_; ++i) {
    for (int j = 0; i + j <= degree_; ++j) r.coeffs_[index(i - 1, j)] = i * coeffs_[index(i, j)];
  }
  r.trim();
  return r;
}

Polynomial2 Polynomial2::dy() const {
  Polynomial2 r = with_degree(degree_ - 1);
  for (int i = 0; i < degree_; ++i) {
    for (int j = 1; i + j <= degree_; ++j) r.coeffs_[index(i, j - 1)] = j * coeffs_[index(i, j)];
  }
  r.trim();
  return r;
}

// In double-double (exact_offsets.hpp), rounded once at the end: a field given far from the
// origin (a tank's p = rho g (H - y) with H = 1e3) has local coefficients that are small
// differences of large terms, which a double shift would leave with the rounding of the terms.
Polynomial2 Polynomial2::shifted(double x0, double y0) const {
  Polynomial2 q = *this;
  std::vector<DoubleDouble> c(coeffs_.size());
  for (std::size_t k = 0; k < c.size(); ++k) c[k] = {coeffs_[k], 0.0};
  // repeated synthetic division by (u - t) of the line of coefficients at the given indices
  std::vector<std::size_t> line;
  auto shift = [&](double t) {
    const std::size_t n = line.size();
    for (std::size_t k = 1; k < n; ++k)
      for (std::size_t m = n - 1; m >= k; --m) {
        const DoubleDouble& a = c[line[m]];
        c[line[m - 1]] = c[line[m - 1]] + (two_product(a.hi, t) + DoubleDouble{a.lo * t, 0.0});
      }
  };
  for (int j = 0; j <= degree_; ++j) {  // p(x0 + xi, y): shift the polynomial in x at each y^j
    line.clear();
    for (int i = 0; i + j <= degree_; ++i) line.push_back(index(i, j));
    shift(x0);
  }
  for (int i = 0; i <= degree_; ++i) {  // then y -> y0 + eta at each xi^i
    line.clear();
    for (int j = 0; i + j <= degree_; ++j) line.push_back(index(i, j));
    shift(y0);
  }
  for (std::size_t k = 0; k < c.size(); ++k) q.coeffs_[k] = c[k].value();
  q.trim();
  return q;
}

Polynomial2 Polynomial2::restricted_y(double y0) const {
  Polynomial2 r = with_degree(degree_);
  for (int i = 0; i <= degree_; ++i) {
    double value = 0.0;  // sum_j c_ij y0^j
    for (int j = degree_ - i; j >= 0; --j) value = value * y0 + coeffs_[index(i, j)];
    r.coeffs_[index(i, 0)] = value;
  }
  r.trim();
  return r;
}

double Polynomial2::abs_bound(double radius) const {
  if (!(radius >= 0.0)) throw std::invalid_argument("Polynomial2::abs_bound: negative radius");
  double result = 0.0;
  for (int s = degree_; s >= 0; --s) {
    double row = 0.0;  // sum_{i+j=s} |c_ij|
    for (int j = 0; j <= s; ++j) row += std::abs(coeffs_[index(s - j, j)]);
    result = result * radius + row;
  }
  return result;
}

Polynomial2 Polynomial2::pow(int n) const {
  if (n < 0) throw std::invalid_argument("Polynomial2::pow: negative exponent");
  Polynomial2 result = constant(1.0);
  Polynomial2 base = *this;
  while (n > 0) {
    if (n % 2 == 1) result = result * base;
    n /= 2;
    if (n > 0) base = base * base;
  }
  return result;
}

Polynomial2 operator+(const Polynomial2& a, const Polynomial2& b) {
  const bool a_is_larger = a.degree_ >= b.degree_;
  Polynomial2 r = a_is_larger ? a : b;
  const Polynomial2& smaller = a_is_larger ? b : a;
  for (std::size_t k = 0; k < smaller.coeffs_.size(); ++k) r.coeffs_[k] += smaller.coeffs_[k];
  r.trim();
  return r;
}

Polynomial2 operator-(const Polynomial2& a, const Polynomial2& b) { return a + (-b); }

Polynomial2 operator*(const Polynomial2& a, const Polynomial2& b) {
  if (a.degree_ < 0 || b.degree_ < 0) return Polynomial2();
  Polynomial2 r = Polynomial2::with_degree(a.degree_ + b.degree_);
  for (int i1 = 0; i1 <= a.degree_; ++i1) {
    for (int j1 = 0; i1 + j1 <= a.degree_; ++j1) {
      const double ca = a.coeffs_[index(i1, j1)];
      for (int i2 = 0; i2 <= b.degree_; ++i2) {
        for (int j2 = 0; i2 + j2 <= b.degree_; ++j2) {
          r.coeffs_[index(i1 + i2, j1 + j2)] += ca * b.coeffs_[index(i2, j2)];
        }
      }
    }
  }
  r.trim();
  return r;
}

Polynomial2 operator-(const Polynomial2& a) { return -1.0 * a; }

Polynomial2 operator*(double s, const Polynomial2& a) {
  Polynomial2 r = a;
  for (double& c : r.coeffs_) c *= s;
  r.trim();
  return r;
}

std::string Polynomial2::to_string() const {
  std::string out;
  for (int s = 0; s <= degree_; ++s) {
    for (int j = 0; j <= s; ++j) {
      const double c = coeffs_[index(s - j, j)];
      if (c == 0.0) continue;
      if (out.empty()) {
        out += c < 0.0 ? "-" : "";
      } else {
        out += c < 0.0 ? " - " : " + ";
      }
      const std::string term = monomial(s - j, j);
      const double magnitude = std::abs(c);
      if (term.empty()) {
        out += format_number(magnitude);
      } else if (magnitude == 1.0) {
        out += term;
      } else {
        out += format_number(magnitude) + '*' + term;
      }
    }
  }
  return out.empty() ? "0" : out;
}

}  // namespace fsq
