#include "fsq/fields/expression.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

namespace fsq {
namespace {

const Polynomial2 X = Polynomial2::x();
const Polynomial2 Y = Polynomial2::y();
Polynomial2 C(double c) { return Polynomial2::constant(c); }

// "((...(x)...))" with `depth` pairs of parentheses. Built with append: GCC 12 at -O3 reports a
// false -Wrestrict for some std::string operator+ overloads.
std::string nested_x(std::size_t depth) {
  return std::string(depth, '(').append("x").append(depth, ')');
}

// "x" followed by spaces up to `length` characters.
std::string padded_x(std::size_t length) { return std::string("x").append(length - 1, ' '); }

TEST(ParsePolynomial, Numbers) {
  // Expected values are the C++ literals of the same spelling (both correctly rounded).
  EXPECT_EQ(parse_polynomial("1e-3"), C(1e-3));
  EXPECT_EQ(parse_polynomial("2.5E+2"), C(250.0));
  EXPECT_EQ(parse_polynomial("1.5e2"), C(150.0));
  EXPECT_EQ(parse_polynomial("0.1"), C(0.1));
  EXPECT_EQ(parse_polynomial(".5"), C(0.5));
  EXPECT_EQ(parse_polynomial("5."), C(5.0));
  EXPECT_EQ(parse_polynomial("007"), C(7.0));
  EXPECT_EQ(parse_polynomial("0"), Polynomial2());
  EXPECT_EQ(parse_polynomial("1.7976931348623157e308"), C(std::numeric_limits<double>::max()));
  EXPECT_EQ(parse_polynomial("5e-324"), C(std::numeric_limits<double>::denorm_min()));
}

TEST(ParsePolynomial, Variables) {
  // x and y are the generators of the ring; parentheses do not change a value.
  EXPECT_EQ(parse_polynomial("x"), X);
  EXPECT_EQ(parse_polynomial("y"), Y);
  EXPECT_EQ(parse_polynomial("((x))"), X);
}

TEST(ParsePolynomial, PaperFields) {
  // The four fields of the paper, expanded by hand:
  // -y(1 + x + y) = -y - xy - y^2.
  const Polynomial2 f1 = parse_polynomial("-y*(1 + x + y)");
  EXPECT_EQ(f1.degree(), 2);
  EXPECT_EQ(f1.coeff(0, 1), -1.0);
  EXPECT_EQ(f1.coeff(1, 1), -1.0);
  EXPECT_EQ(f1.coeff(0, 2), -1.0);
  EXPECT_EQ(f1, -Y - X * Y - Y * Y);
  // x^2 + xy + y^2.
  const Polynomial2 f2 = parse_polynomial("x^2 + x*y + y^2");
  EXPECT_EQ(f2.coeff(2, 0), 1.0);
  EXPECT_EQ(f2.coeff(1, 1), 1.0);
  EXPECT_EQ(f2.coeff(0, 2), 1.0);
  EXPECT_EQ(f2, X * X + X * Y + Y * Y);
  // x^2 - 2xy + y^2.
  const Polynomial2 f3 = parse_polynomial("x^2 - 2*x*y + y^2");
  EXPECT_EQ(f3.coeff(2, 0), 1.0);
  EXPECT_EQ(f3.coeff(1, 1), -2.0);
  EXPECT_EQ(f3.coeff(0, 2), 1.0);
  EXPECT_EQ(f3, X * X - 2.0 * X * Y + Y * Y);
  // -y(1 + x^2 - 2xy + y^2) = -y - x^2 y + 2 x y^2 - y^3.
  const Polynomial2 f4 = parse_polynomial("-y*(1 + x^2 - 2*x*y + y^2)");
  EXPECT_EQ(f4.degree(), 3);
  EXPECT_EQ(f4.coeff(0, 1), -1.0);
  EXPECT_EQ(f4.coeff(2, 1), -1.0);
  EXPECT_EQ(f4.coeff(1, 2), 2.0);
  EXPECT_EQ(f4.coeff(0, 3), -1.0);
  EXPECT_EQ(f4, -Y - X * X * Y + 2.0 * X * Y * Y - Y * Y * Y);
}

TEST(ParsePolynomial, PrecedenceAndAssociativity) {
  // Rules of the grammar in expression.hpp, with values worked out by hand.
  EXPECT_EQ(parse_polynomial("-x^2"), -(X * X));  // ^ binds tighter than unary minus
  EXPECT_EQ(parse_polynomial("-2^2"), C(-4));
  EXPECT_EQ(parse_polynomial("2^3^2"), C(512));  // right-associative: 2^(3^2) = 2^9
  EXPECT_EQ(parse_polynomial("x^2^2"), X.pow(4));
  EXPECT_EQ(parse_polynomial("2^0^5"), C(1));       // 2^(0^5) = 2^0
  EXPECT_EQ(parse_polynomial("1 - 2 - 3"), C(-4));  // left-associative
  EXPECT_EQ(parse_polynomial("8/2/2"), C(2));       // left-associative: (8/2)/2
  EXPECT_EQ(parse_polynomial("2*3 + 4"), C(10));
  EXPECT_EQ(parse_polynomial("2 + 3*4"), C(14));
  EXPECT_EQ(parse_polynomial("x*y^2"), X * Y * Y);
  EXPECT_EQ(parse_polynomial("(x*y)^2"), X * X * Y * Y);
  EXPECT_EQ(parse_polynomial("(x + y)^3"), (X + Y).pow(3));
  EXPECT_EQ(parse_polynomial("2*-x"), -2.0 * X);
  EXPECT_EQ(parse_polynomial("--x"), X);
  EXPECT_EQ(parse_polynomial("+x - -y"), X + Y);
  EXPECT_EQ(parse_polynomial("x^0"), C(1));
  EXPECT_EQ(parse_polynomial("0^0"), C(1));  // the convention of Polynomial2::pow
}

TEST(ParsePolynomial, DivisionByConstants) {
  // Each coefficient is divided once, so x/3 has the correctly rounded 1/3.
  EXPECT_EQ(parse_polynomial("x/2"), 0.5 * X);
  EXPECT_EQ(parse_polynomial("x/3").coeff(1, 0), 1.0 / 3.0);
  EXPECT_EQ(parse_polynomial("(x + y)/(2*2)"), 0.25 * X + 0.25 * Y);
  EXPECT_EQ(parse_polynomial("y/-0.5"), -2.0 * Y);
  EXPECT_EQ(parse_polynomial("x/(y - y + 4)"), 0.25 * X);  // constant once y - y cancels
}

TEST(ParsePolynomial, WhitespaceAnywhereBetweenTokens) {
  // Space, tab, newline and carriage return all separate tokens.
  EXPECT_EQ(parse_polynomial(" \t x\n^ 2 \r\n+ y * ( 1 ) "), X * X + Y);
}

TEST(ParsePolynomial, LongRunsOfSignsAndExponents) {
  // Signs and ^ chains are parsed in loops, not by recursion: 5001 minus signs negate.
  EXPECT_EQ(parse_polynomial(std::string(5001, '-') + "x"), -X);
  std::string ones = "x";
  for (int k = 0; k < 2000; ++k) ones += "^1";
  EXPECT_EQ(parse_polynomial(ones), X);  // x^(1^(1^...)) = x^1
}

TEST(ParsePolynomial, DegreeLimitIsInclusive) {
  // kMaxExpressionDegree = 32 is allowed, for any way of reaching it.
  EXPECT_EQ(parse_polynomial("x^32").degree(), 32);
  EXPECT_EQ(parse_polynomial("x^2^5").degree(), 32);
  EXPECT_EQ(parse_polynomial("(x + y)^16*(x - y)^16").degree(), 32);
  EXPECT_EQ(parse_polynomial("x^16*y^16").coeff(16, 16), 1.0);
}

TEST(ParsePolynomial, NestingLimitIsInclusive) {
  // 200 nested parentheses are allowed (kMaxExpressionNesting).
  EXPECT_EQ(parse_polynomial(nested_x(200)), X);
}

TEST(ParsePolynomial, LengthLimitIsInclusive) {
  // A text of exactly kMaxExpressionLength = 10000 characters is allowed.
  EXPECT_EQ(parse_polynomial(padded_x(10000)), X);
}

// An input that must be rejected, the 0-based offset of the problem (worked out by counting
// characters) and the reason the message must give.
struct ErrorCase {
  std::string text;
  std::size_t position;
  std::string reason;
};

void PrintTo(const ErrorCase& c, std::ostream* os) { *os << '"' << c.text << '"'; }

class ParseError : public testing::TestWithParam<ErrorCase> {};

TEST_P(ParseError, ReportsPositionAndReason) {
  const ErrorCase& expected = GetParam();
  try {
    const Polynomial2 p = parse_polynomial(expected.text);
    FAIL() << "accepted as " << p.to_string();
  } catch (const ExpressionError& error) {
    const std::string message = error.what();
    EXPECT_EQ(error.position(), expected.position) << message;
    EXPECT_NE(message.find(expected.reason), std::string::npos) << message;
    const std::string column = " at column " + std::to_string(expected.position + 1) + " in \"";
    EXPECT_NE(message.find(column), std::string::npos) << message;
  }
}

const std::string kAnOperand = "expected a number, 'x', 'y' or '('";
const std::string kExponent = "expected a non-negative integer exponent";
const std::string kLiteral = "the exponent must be a non-negative integer literal";
const std::string kTooLarge = "the exponent is larger than 32";
const std::string kDegree = "the total degree exceeds the limit of 32";
const std::string kRange = "the number is out of the range of double";
const std::string kOverflow = "a coefficient overflows the range of double";

// clang-format off
INSTANTIATE_TEST_SUITE_P(
    Cases, ParseError,
    testing::Values(
        ErrorCase{"", 0, "the expression is empty"},
        ErrorCase{" \t\n", 0, "the expression is empty"},
        ErrorCase{"2x", 1, "expected an operator"},  // no implicit multiplication
        ErrorCase{"x y", 2, "expected an operator"},
        ErrorCase{"x(y)", 1, "expected an operator"},
        ErrorCase{"(2x)", 2, "expected an operator"},
        ErrorCase{"3 4", 2, "expected an operator"},
        ErrorCase{"x^2 2", 4, "expected an operator"},
        ErrorCase{"1.2.3", 3, "expected an operator"},  // "1.2" then ".3"
        ErrorCase{"z", 0, "unknown variable 'z'"},
        ErrorCase{"x + foo*y", 4, "unknown variable 'foo'"},
        ErrorCase{"xy", 0, "unknown variable 'xy'"},
        ErrorCase{"sin(x)", 0, "unknown variable 'sin'"},
        ErrorCase{"X", 0, "unknown variable 'X'"},  // names are case-sensitive
        ErrorCase{"x +", 3, kAnOperand},
        ErrorCase{"*x", 0, kAnOperand},
        ErrorCase{"x*/y", 2, kAnOperand},
        ErrorCase{"()", 1, kAnOperand},
        ErrorCase{"-y*(1 + x", 9, "expected ')'"},
        ErrorCase{"x)", 1, "unexpected ')'"},
        ErrorCase{"x^-2", 2, kExponent},
        ErrorCase{"x^", 2, kExponent},
        ErrorCase{"x^(2)", 2, kExponent},
        ErrorCase{"x^y", 2, kExponent},
        ErrorCase{"x^1.5", 2, kLiteral},
        ErrorCase{"x^2e0", 2, kLiteral},
        ErrorCase{"x^33", 2, kTooLarge},
        ErrorCase{"x^99999999999999999999", 2, kTooLarge},
        ErrorCase{"x^2^6", 2, kTooLarge},  // 2^6 = 64
        ErrorCase{"2^33", 2, kTooLarge},   // the exponent limit holds for constants too
        ErrorCase{"x^20*y^13", 4, kDegree},
        ErrorCase{"(x*y)^17", 5, kDegree},
        ErrorCase{"(x+1)^16*(y+1)^16*x", 17, kDegree},
        ErrorCase{"x/y", 2, "division by a non-constant expression"},
        ErrorCase{"x/(1 + y)", 2, "division by a non-constant expression"},
        ErrorCase{"x/0", 2, "division by zero"},
        ErrorCase{"x / (2 - 2)", 4, "division by zero"},
        ErrorCase{"1e999", 0, kRange},
        ErrorCase{"x + 1e-400", 4, kRange},  // underflows to zero
        ErrorCase{"1e", 2, "expected digits in the exponent of the number"},
        ErrorCase{"2.5E+", 5, "expected digits in the exponent of the number"},
        ErrorCase{"x + 1 $", 6, "unexpected character '$'"},
        ErrorCase{".", 0, "unexpected character '.'"},
        ErrorCase{std::string("x\x01", 2), 1, "unexpected character '\\x01'"},
        ErrorCase{std::string("x\0", 2), 1, "unexpected character '\\x00'"},
        ErrorCase{"1e300*1e300", 5, kOverflow},
        ErrorCase{"1e308 + 1e308", 6, kOverflow},
        ErrorCase{"1e300/1e-300", 5, kOverflow},
        // 201 opening parentheses: the 201st, at offset 200, is one too many.
        ErrorCase{nested_x(201), 200, "parentheses nested deeper than 200"},
        ErrorCase{padded_x(10001), 10000, "the text is longer than 10000 characters"}));
// clang-format on

TEST(ParsePolynomial, MessageFormat) {
  // The format of expression.hpp's example: reason, 1-based column, quoted text.
  try {
    parse_polynomial("-y*(1 + x");
    FAIL() << "accepted";
  } catch (const ExpressionError& error) {
    EXPECT_STREQ(error.what(), "expected ')' at column 10 in \"-y*(1 + x\"");
  }
}

TEST(ParsePolynomial, LongTextIsTruncatedInTheMessage) {
  // The message quotes at most 60 characters around the problem, marked by "...".
  std::string text = "x";
  while (text.size() < 9000) text += " + x";
  const std::size_t position = text.size() - 1;
  text.back() = 'z';
  try {
    parse_polynomial(text);
    FAIL() << "accepted";
  } catch (const ExpressionError& error) {
    const std::string message = error.what();
    EXPECT_EQ(error.position(), position);
    EXPECT_LT(message.size(), 200u) << message;
    EXPECT_NE(message.find("unknown variable 'z'"), std::string::npos) << message;
    EXPECT_NE(message.find("\"..."), std::string::npos) << message;
    EXPECT_NE(message.find("+ z\""), std::string::npos) << message;
  }
}

TEST(ParsePolynomial, UnknownNamesAndOddBytesAreQuotedSafely) {
  // Long names are cut to 16 characters; bytes outside printable ASCII are escaped.
  try {
    parse_polynomial(std::string(500, 'a'));
    FAIL() << "accepted";
  } catch (const ExpressionError& error) {
    EXPECT_NE(std::string(error.what()).find("'aaaaaaaaaaaaaaaa...'"), std::string::npos);
  }
  try {
    parse_polynomial("x + \"\xff");
    FAIL() << "accepted";
  } catch (const ExpressionError& error) {
    EXPECT_EQ(error.position(), 4u);
    EXPECT_NE(std::string(error.what()).find("in \"x + \\\"\\xff\""), std::string::npos)
        << error.what();
  }
}

// A random finite double from random bits, so every exponent and mantissa pattern occurs.
double random_double(std::mt19937_64& rng) {
  for (;;) {
    const double value = std::bit_cast<double>(rng());
    if (std::isfinite(value)) return value;
  }
}

TEST(ParsePolynomial, ToStringRoundTripsExactly) {
  // to_string prints the shortest decimal that reads back to the same double, and each term
  // is a distinct monomial, so parsing its output must give the same coefficients exactly.
  std::mt19937_64 rng(12345);
  std::uniform_int_distribution<int> small(-3, 3);
  for (int trial = 0; trial < 300; ++trial) {
    const int degree = trial % 9;
    Polynomial2 p;
    for (int i = 0; i <= degree; ++i) {
      for (int j = 0; i + j <= degree; ++j) {
        p.set_coeff(i, j, trial % 2 == 0 ? random_double(rng) : small(rng));
      }
    }
    EXPECT_EQ(parse_polynomial(p.to_string()), p) << p.to_string();
  }
  const double extremes[] = {std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::min(),
                             std::numeric_limits<double>::denorm_min(),
                             1.0,
                             0.1,
                             1e22};
  for (const double c : extremes) {
    const Polynomial2 p = C(c) - c * X * Y.pow(31);
    EXPECT_EQ(parse_polynomial(p.to_string()), p) << p.to_string();
  }
}

TEST(ParsePolynomial, RandomTextNeverEscapesAsAnythingButExpressionError) {
  // A cheap in-process fuzz over the grammar's alphabet: every text is either accepted (and
  // then round-trips) or rejected with an ExpressionError positioned inside or just after it.
  std::mt19937_64 rng(99);
  const std::string alphabet = "xy0123456789.eE+-*/^()  z#";
  std::uniform_int_distribution<std::size_t> letter(0, alphabet.size() - 1);
  std::uniform_int_distribution<int> length(0, 24);
  int accepted = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::string text;
    for (int k = length(rng); k > 0; --k) text += alphabet[letter(rng)];
    try {
      const Polynomial2 p = parse_polynomial(text);
      ++accepted;
      EXPECT_EQ(parse_polynomial(p.to_string()), p) << text;
    } catch (const ExpressionError& error) {
      EXPECT_LE(error.position(), text.size()) << text;
    }
  }
  EXPECT_GT(accepted, 0);  // the alphabet does produce valid texts
}

}  // namespace
}  // namespace fsq
