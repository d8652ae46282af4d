#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include "fsq/fields/polynomial.hpp"

namespace fsq {

// Limits of parse_polynomial; a text beyond them is rejected with an ExpressionError.
inline constexpr std::size_t kMaxExpressionLength = 10000;  // characters
inline constexpr int kMaxExpressionNesting = 200;           // depth of parentheses
inline constexpr int kMaxExpressionDegree = 32;             // total degree, and any exponent

// A syntax or range error in a field expression. what() reads e.g.
//   expected ')' at column 10 in "-y*(1 + x"
class ExpressionError : public std::runtime_error {
 public:
  ExpressionError(const std::string& message, std::size_t position)
      : std::runtime_error(message), position_(position) {}
  // 0-based character offset of the problem (the text's length if it is at the end).
  std::size_t position() const { return position_; }

 private:
  std::size_t position_;
};

// Parses a bivariate polynomial in x and y, e.g. "-y*(1 + x^2 - 2*x*y + y^2)".
//
//   sum      = product { ('+' | '-') product }
//   product  = signed { ('*' | '/') signed }     divisor: a nonzero constant expression
//   signed   = { '+' | '-' } power                so -x^2 = -(x^2)
//   power    = primary [ '^' exponent ]
//   exponent = integer [ '^' exponent ]           right-associative: x^2^3 = x^8
//   primary  = number | 'x' | 'y' | '(' sum ')'
//   number   = digits [ '.' [digits] ] [ exp ] | '.' digits [ exp ]
//   exp      = ('e' | 'E') [ '+' | '-' ] digits
//   integer  = digits, at most kMaxExpressionDegree
//
// Whitespace may appear between tokens; implicit multiplication ("2x") is an error. Numbers
// must be finite, nonzero numbers must not underflow to zero, and every intermediate result
// must have finite coefficients and total degree at most kMaxExpressionDegree.
// Throws ExpressionError; never crashes, and time and memory are bounded by the limits above.
Polynomial2 parse_polynomial(std::string_view text);

}  // namespace fsq
