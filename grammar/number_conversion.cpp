#include "grammar/number_conversion.hpp"

#include <charconv>
#include <cstdint>
#include <system_error>

namespace hillray::grammar {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// Roughly log10 of |value| for a number that from_chars found out of range: positive means
// it overflowed, negative that it underflowed. Saturates instead of overflowing itself.
std::int64_t decimalMagnitude(std::string_view digitsAndExponent) {
  std::int64_t magnitude = 0;
  bool seenNonZero = false;
  bool afterPoint = false;
  std::size_t i = 0;
  for (; i < digitsAndExponent.size(); ++i) {
    const char c = digitsAndExponent[i];
    if (c == '.') {
      afterPoint = true;
    } else if (isDigit(c)) {
      if (!seenNonZero && c != '0') seenNonZero = true;
      if (seenNonZero && !afterPoint) ++magnitude;
      if (!seenNonZero && afterPoint) --magnitude;
    } else {
      break;  // 'e' or 'E'
    }
  }
  if (i < digitsAndExponent.size()) {
    ++i;
    bool negative = false;
    if (i < digitsAndExponent.size() &&
        (digitsAndExponent[i] == '+' || digitsAndExponent[i] == '-')) {
      negative = digitsAndExponent[i] == '-';
      ++i;
    }
    std::int64_t exponent = 0;
    for (; i < digitsAndExponent.size() && isDigit(digitsAndExponent[i]); ++i) {
      if (exponent < 1'000'000'000) exponent = exponent * 10 + (digitsAndExponent[i] - '0');
    }
    magnitude += negative ? -exponent : exponent;
  }
  return magnitude;
}

}  // namespace

std::optional<double> convertNumber(std::string_view text) {
  bool negative = false;
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) {
    negative = text.front() == '-';
    text.remove_prefix(1);  // from_chars accepts neither '+' nor a sign before '.'
  }
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  (void)end;
  if (error == std::errc::result_out_of_range) {
    if (decimalMagnitude(text) > 0) return std::nullopt;
    value = 0.0;
  } else if (error != std::errc{}) {
    return std::nullopt;  // cannot happen for text the grammar matched
  }
  return negative ? -value : value;
}

}  // namespace hillray::grammar
