#pragma once
// Numbers as both mesh readers spell them.
//
// A coordinate is a decimal number as std::from_chars reads one (optionally with a leading
// '+'), finite, parsed in double and rounded to float, as POV-Ray stores mesh vertices. "inf"
// and "nan" are not numbers; a value beyond double's range (1e400, 1e2147483648) or float's
// (1e39) is an error, not infinity. The message for a bad token is the same in both formats.
//
// Most coordinates in mesh files are short decimals (0.123456), which a fast path reads
// exactly: when the digits make an integer d < 2^53 and the decimal exponent k has |k| <= 22,
// d and 10^|k| are exact doubles, so the one multiplication or division d * 10^k rounds
// correctly, which is the double std::from_chars returns (Clinger, "How to read floating
// point numbers accurately", 1990). Everything else goes to std::from_chars.
//
// An index (a face corner, a count) is a whole number, read digit by digit: only whether it is
// a whole number and its value up to a bound matter.

#include "grammar/diagnostic.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>

namespace hillray::mesh_numbers {

enum class Parsed { number, notANumber, outOfRange, outOfFloatRange };

inline std::string_view withoutPlus(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  return token;
}

// The fast path: the end of the short decimal at p (as above) with `out` set, or null when
// std::from_chars must decide (the caller then checks what follows the number).
inline const char* readShortDecimal(const char* p, const char* end, double& out) {
  static constexpr double powersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                           1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                           1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const auto digit = [](char c) { return static_cast<unsigned>(c - '0'); };
  const bool negative = p < end && *p == '-';
  if (negative) ++p;
  const char* const first = p;
  while (p < end && *p == '0') ++p;  // leading zeros
  std::uint64_t digits = 0;
  const char* const significantStart = p;
  for (; p < end && digit(*p) < 10; ++p) digits = digits * 10 + digit(*p);
  std::ptrdiff_t significant = p - significantStart;
  int exponent = 0;
  bool any = p != first;
  if (p < end && *p == '.') {
    const char* const fraction = ++p;
    if (digits == 0)
      while (p < end && *p == '0') ++p;  // zeros after the point that lead
    const char* const fractionDigits = p;
    for (; p < end && digit(*p) < 10; ++p) digits = digits * 10 + digit(*p);
    significant += p - fractionDigits;
    exponent = -static_cast<int>(p - fraction);
    any = any || p != fraction;
  }
  if (!any || significant > 19) return nullptr;
  if (p < end && (*p == 'e' || *p == 'E')) {
    ++p;
    const bool negativeExponent = p < end && *p == '-';
    if (p < end && (*p == '-' || *p == '+')) ++p;
    const char* const exponentStart = p;
    int written = 0;
    for (; p < end && digit(*p) < 10; ++p) {
      if (p - exponentStart >= 4) return nullptr;
      written = written * 10 + static_cast<int>(digit(*p));
    }
    if (p == exponentStart) return nullptr;
    exponent += negativeExponent ? -written : written;
  }
  if (digits > (std::uint64_t{1} << 53)) return nullptr;
  double value = static_cast<double>(digits);
  if (digits != 0) {
    if (exponent < -22 || exponent > 22) return nullptr;
    value = exponent < 0 ? value / powersOfTen[-exponent] : value * powersOfTen[exponent];
  }
  out = negative ? -value : value;
  return p;
}

inline Parsed parseCoordinate(std::string_view token, float& out) {
  const std::string_view digits = withoutPlus(token);
  double value = 0.0;
  if (readShortDecimal(digits.data(), digits.data() + digits.size(), value) != digits.data() + digits.size()) {
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range) return Parsed::outOfRange;
    if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty() || !std::isfinite(value))
      return Parsed::notANumber;
  }
  out = static_cast<float>(value);
  return std::isfinite(out) ? Parsed::number : Parsed::outOfFloatRange;
}

// A whole number's digits at p (advanced past them), its value saturated at `cap` + 1 (so a
// value above `cap`, however many digits it has, reads as cap + 1; cap < 10^18). False if
// there is no digit.
inline bool readDigits(const char*& p, const char* end, std::uint64_t cap, std::uint64_t& value) {
  const char* const start = p;
  while (p < end && *p == '0') ++p;
  const char* const significant = p;
  value = 0;
  for (; p < end && static_cast<unsigned>(*p - '0') < 10; ++p) value = value * 10 + static_cast<unsigned>(*p - '0');
  if (p - significant > 18 || value > cap) value = cap + 1;  // 18 digits cannot overflow
  return p != start;
}

// A token as messages show it: quoted, cut after 40 bytes, bytes other than printable ASCII
// as \xNN (shownText), so that no control byte of a mesh file reaches the terminal.
inline std::string quoted(std::string_view token) { return "'" + shownText(token) + "'"; }

// What is wrong with a token that did not parse as `how`.
inline std::string coordinateError(std::string_view token, Parsed how) {
  switch (how) {
    case Parsed::outOfRange: return "the number " + quoted(token) + " is out of range";
    case Parsed::outOfFloatRange: return "the number " + quoted(token) + " is out of single-precision range";
    default: return "expected a number, found " + quoted(token);
  }
}

}  // namespace hillray::mesh_numbers
