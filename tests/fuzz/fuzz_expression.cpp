// libFuzzer target for parse_polynomial, built (preset fuzz) and run by .ci/fuzz; by hand:
//   cmake --preset fuzz && cmake --build --preset fuzz
//   build/fuzz/tests/fuzz/fuzz_expression -max_total_time=60 -dict=tests/fuzz/expression.dict \
//     build/fuzz/corpus/fuzz_expression tests/fuzz/corpus/fuzz_expression
// Any text must either parse or throw ExpressionError positioned within it; an accepted
// polynomial must respect the limits and read back exactly from its to_string().
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fsq/fields/expression.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  fsq::Polynomial2 p;
  try {
    p = fsq::parse_polynomial(text);
  } catch (const fsq::ExpressionError& error) {
    if (error.position() > size) __builtin_trap();
    return 0;
  }
  if (p.degree() > fsq::kMaxExpressionDegree || !p.is_finite()) __builtin_trap();
  const std::string printed = p.to_string();
  if (printed.size() <= fsq::kMaxExpressionLength && !(fsq::parse_polynomial(printed) == p)) {
    __builtin_trap();
  }
  return 0;
}
