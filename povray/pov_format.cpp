#include "povray/pov_format.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace hillray::pov {

std::string number(double value) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument("cannot write a non-finite number (" + std::to_string(value) +
                                ") in POV-Ray SDL");
  }
  if (value == 0.0) return "0";  // also for -0.0: POV-Ray needs no signed zero
  // Longest shortest-form double: sign, 17 digits, point, "e-308": well under 32 characters.
  std::array<char, 32> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (error != std::errc()) throw std::logic_error("std::to_chars failed for a double");
  return std::string(buffer.data(), end);
}

std::string vector(const glm::dvec3& value) {
  return "<" + number(value.x) + ", " + number(value.y) + ", " + number(value.z) + ">";
}

}  // namespace hillray::pov
