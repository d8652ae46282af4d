#include "fsq/fields/expression.hpp"

#include <algorithm>
#include <charconv>
#include <system_error>
#include <vector>

namespace fsq {
namespace {

constexpr std::size_t kQuoteWidth = 60;  // characters of the text shown in a message
constexpr std::size_t kNameWidth = 16;   // characters of an unknown name shown in a message

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }

// Printable ASCII, with quotes and backslashes escaped and other bytes as \xHH.
std::string escaped(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\' || c == '\'') {
      out += '\\';
      out += c;
    } else if (byte >= 0x20 && byte < 0x7f) {
      out += c;
    } else {
      out += "\\x";
      out += kHex[byte / 16];
      out += kHex[byte % 16];
    }
  }
  return out;
}

// The text in double quotes; a long text is cut to a window around `position`, and each
// cut is marked by "...".
std::string quoted(std::string_view text, std::size_t position) {
  std::size_t first = 0;
  std::size_t last = text.size();
  if (text.size() > kQuoteWidth) {
    first = std::min(position > kQuoteWidth / 2 ? position - kQuoteWidth / 2 : 0,
                     text.size() - kQuoteWidth);
    last = first + kQuoteWidth;
  }
  return '"' + std::string(first > 0 ? "..." : "") + escaped(text.substr(first, last - first)) +
         std::string(last < text.size() ? "..." : "") + '"';
}

[[noreturn]] void fail(std::string_view text, std::size_t position, const std::string& what) {
  throw ExpressionError(
      what + " at column " + std::to_string(position + 1) + " in " + quoted(text, position),
      position);
}

enum class Kind { kEnd, kNumber, kX, kY, kPlus, kMinus, kStar, kSlash, kCaret, kLeft, kRight };

struct Token {
  Kind kind = Kind::kEnd;
  std::size_t position = 0;
  std::string_view spelling;
  double value = 0.0;  // for kNumber
};

// Splits the text into tokens, one at a time, so errors come out in text order.
class Lexer {
 public:
  explicit Lexer(std::string_view text) : text_(text) {}
  Token next();

 private:
  Token number(std::size_t start) const;
  Token word(std::size_t start) const;
  std::size_t skip_digits(std::size_t p) const;
  bool at(std::size_t p, char c) const { return p < text_.size() && text_[p] == c; }

  std::string_view text_;
  std::size_t pos_ = 0;
};

Token Lexer::next() {
  while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
  const std::size_t start = pos_;
  if (start == text_.size()) return Token{Kind::kEnd, start, {}, 0.0};
  const char c = text_[start];
  Token token;
  if (is_digit(c) || (c == '.' && start + 1 < text_.size() && is_digit(text_[start + 1]))) {
    token = number(start);
  } else if (is_letter(c)) {
    token = word(start);
  } else {
    static constexpr std::string_view kSymbols = "+-*/^()";
    static constexpr Kind kKinds[] = {Kind::kPlus,  Kind::kMinus, Kind::kStar, Kind::kSlash,
                                      Kind::kCaret, Kind::kLeft,  Kind::kRight};
    const std::size_t symbol = kSymbols.find(c);
    if (symbol == std::string_view::npos) {
      fail(text_, start, "unexpected character '" + escaped(text_.substr(start, 1)) + "'");
    }
    token = Token{kKinds[symbol], start, text_.substr(start, 1), 0.0};
  }
  pos_ = start + token.spelling.size();
  return token;
}

std::size_t Lexer::skip_digits(std::size_t p) const {
  while (p < text_.size() && is_digit(text_[p])) ++p;
  return p;
}

Token Lexer::number(std::size_t start) const {
  std::size_t end = skip_digits(start);
  if (at(end, '.')) end = skip_digits(end + 1);
  if (at(end, 'e') || at(end, 'E')) {
    std::size_t digits = end + 1;
    if (at(digits, '+') || at(digits, '-')) ++digits;
    if (digits == text_.size() || !is_digit(text_[digits])) {
      fail(text_, digits, "expected digits in the exponent of the number");
    }
    end = skip_digits(digits);
  }
  const std::string_view spelling = text_.substr(start, end - start);
  double value = 0.0;
  const auto result = std::from_chars(spelling.data(), spelling.data() + spelling.size(), value);
  if (result.ec == std::errc::result_out_of_range) {
    fail(text_, start, "the number is out of the range of double");
  }
  if (result.ec != std::errc() || result.ptr != spelling.data() + spelling.size()) {
    fail(text_, start, "invalid number");
  }
  return Token{Kind::kNumber, start, spelling, value};
}

Token Lexer::word(std::size_t start) const {
  std::size_t end = start;
  while (end < text_.size() && (is_letter(text_[end]) || is_digit(text_[end]))) ++end;
  const std::string_view name = text_.substr(start, end - start);
  if (name == "x") return Token{Kind::kX, start, name, 0.0};
  if (name == "y") return Token{Kind::kY, start, name, 0.0};
  const bool long_name = name.size() > kNameWidth;
  fail(text_, start,
       "unknown variable '" + escaped(name.substr(0, kNameWidth)) + (long_name ? "...'" : "'") +
           " (only x and y are allowed)");
}

// min(base^exponent, cap), for base, exponent >= 0 and 0^0 = 1.
int capped_power(int base, int exponent, int cap) {
  int result = 1;
  for (int k = 0; k < exponent && result != 0 && base != 1; ++k) {
    result *= base;
    if (result >= cap) return cap;
  }
  return result;
}

// Coefficientwise division by a nonzero constant, each quotient rounded once.
Polynomial2 divided(const Polynomial2& p, double divisor) {
  Polynomial2 q;
  for (int s = p.degree(); s >= 0; --s) {
    for (int j = 0; j <= s; ++j) q.set_coeff(s - j, j, p.coeff(s - j, j) / divisor);
  }
  return q;
}

// Recursive descent over the grammar in expression.hpp; one method per rule.
class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text), lexer_(text) { advance(); }
  Polynomial2 parse();

 private:
  Polynomial2 sum();
  Polynomial2 product();
  Polynomial2 signed_power();
  Polynomial2 power();
  int exponent();
  int exponent_literal();
  Polynomial2 primary();

  void advance() { token_ = lexer_.next(); }
  bool at(Kind kind) const { return token_.kind == kind; }
  bool at_operand() const {
    return at(Kind::kNumber) || at(Kind::kX) || at(Kind::kY) || at(Kind::kLeft);
  }
  [[noreturn]] void fail_here(const std::string& what) const { fail(text_, token_.position, what); }
  void check_degree(int degree, std::size_t position) const;
  Polynomial2 checked(Polynomial2 p, std::size_t position) const;

  std::string_view text_;
  Lexer lexer_;
  Token token_;
  int depth_ = 0;  // parentheses currently open
};

Polynomial2 Parser::parse() {
  Polynomial2 result = sum();
  if (at_operand()) fail_here("expected an operator");
  if (at(Kind::kRight)) fail_here("unexpected ')'");
  if (!at(Kind::kEnd)) fail_here("expected an operator or the end of the text");
  return result;
}

Polynomial2 Parser::sum() {
  Polynomial2 result = product();
  while (at(Kind::kPlus) || at(Kind::kMinus)) {
    const Token op = token_;
    advance();
    const Polynomial2 rhs = product();
    result = checked(op.kind == Kind::kPlus ? result + rhs : result - rhs, op.position);
  }
  return result;
}

Polynomial2 Parser::product() {
  Polynomial2 result = signed_power();
  while (at(Kind::kStar) || at(Kind::kSlash)) {
    const Token op = token_;
    advance();
    const std::size_t rhs_position = token_.position;
    const Polynomial2 rhs = signed_power();
    if (op.kind == Kind::kStar) {
      check_degree(std::max(result.degree(), 0) + std::max(rhs.degree(), 0), op.position);
      result = checked(result * rhs, op.position);
    } else if (rhs.degree() > 0) {
      fail(text_, rhs_position, "division by a non-constant expression");
    } else if (rhs.degree() < 0) {
      fail(text_, rhs_position, "division by zero");
    } else {
      result = checked(divided(result, rhs.coeff(0, 0)), op.position);
    }
  }
  return result;
}

// Signs are collected in a loop, so a long run of them cannot exhaust the stack.
Polynomial2 Parser::signed_power() {
  bool negate = false;
  while (at(Kind::kPlus) || at(Kind::kMinus)) {
    negate = negate != at(Kind::kMinus);
    advance();
  }
  const Polynomial2 p = power();
  return negate ? -p : p;
}

Polynomial2 Parser::power() {
  Polynomial2 base = primary();
  if (!at(Kind::kCaret)) return base;
  const std::size_t caret = token_.position;
  advance();
  const int n = exponent();
  check_degree(std::max(base.degree(), 0) * n, caret);
  return checked(base.pow(n), caret);
}

// a^b^c = a^(b^c); the literals are collected in a loop and folded from the right.
int Parser::exponent() {
  const std::size_t first = token_.position;
  std::vector<int> literals{exponent_literal()};
  while (at(Kind::kCaret)) {
    advance();
    literals.push_back(exponent_literal());
  }
  int value = 1;
  for (auto it = literals.rbegin(); it != literals.rend(); ++it) {
    value = capped_power(*it, value, kMaxExpressionDegree + 1);
  }
  if (value > kMaxExpressionDegree) {
    fail(text_, first, "the exponent is larger than " + std::to_string(kMaxExpressionDegree));
  }
  return value;
}

int Parser::exponent_literal() {
  if (!at(Kind::kNumber)) fail_here("expected a non-negative integer exponent");
  const std::string_view digits = token_.spelling;
  if (!std::all_of(digits.begin(), digits.end(), is_digit)) {
    fail_here("the exponent must be a non-negative integer literal");
  }
  int value = 0;
  for (const char c : digits) value = std::min(value * 10 + (c - '0'), kMaxExpressionDegree + 1);
  if (value > kMaxExpressionDegree) {
    fail_here("the exponent is larger than " + std::to_string(kMaxExpressionDegree));
  }
  advance();
  return value;
}

Polynomial2 Parser::primary() {
  const Token token = token_;
  switch (token.kind) {
    case Kind::kNumber:
      advance();
      return Polynomial2::constant(token.value);
    case Kind::kX:
      advance();
      return Polynomial2::x();
    case Kind::kY:
      advance();
      return Polynomial2::y();
    case Kind::kLeft: {
      if (++depth_ > kMaxExpressionNesting) {
        fail_here("parentheses nested deeper than " + std::to_string(kMaxExpressionNesting));
      }
      advance();
      Polynomial2 inner = sum();
      if (at_operand()) fail_here("expected an operator");
      if (!at(Kind::kRight)) fail_here("expected ')'");
      advance();
      --depth_;
      return inner;
    }
    default:
      fail_here("expected a number, 'x', 'y' or '('");
  }
}

void Parser::check_degree(int degree, std::size_t position) const {
  if (degree > kMaxExpressionDegree) {
    fail(text_, position,
         "the total degree exceeds the limit of " + std::to_string(kMaxExpressionDegree));
  }
}

Polynomial2 Parser::checked(Polynomial2 p, std::size_t position) const {
  if (!p.is_finite()) fail(text_, position, "a coefficient overflows the range of double");
  return p;
}

}  // namespace

Polynomial2 parse_polynomial(std::string_view text) {
  if (text.size() > kMaxExpressionLength) {
    fail(text, kMaxExpressionLength,
         "the text is longer than " + std::to_string(kMaxExpressionLength) + " characters");
  }
  if (std::all_of(text.begin(), text.end(), is_space)) fail(text, 0, "the expression is empty");
  return Parser(text).parse();
}

}  // namespace fsq
