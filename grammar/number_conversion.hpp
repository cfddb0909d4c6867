#pragma once
// Turning the text of a number token into a double, independent of the C locale.

#include <optional>
#include <string_view>

namespace hillray::grammar {

// `text` matches the grammar's `number` rule (optional sign, digits with an optional point,
// optional exponent). Returns nullopt if the value is too large for a double; a value too
// small to represent becomes (signed) zero.
std::optional<double> convertNumber(std::string_view text);

}  // namespace hillray::grammar
