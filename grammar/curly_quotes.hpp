#pragma once
// Typographic quotes (“ ” ‘ ’), which word processors and some editors put where straight
// quotes were typed: a scene file needs the straight `"`, so an error at text holding one says
// so.

#include <optional>
#include <string>
#include <string_view>

namespace hillray {

// "note: `“` is a curly quote: use the straight quote `"` (...)" when `text` holds a curly
// quote, else nothing. The quote is shown as itself (UTF-8), since a message quotes
// non-ASCII bytes as \xNN.
std::optional<std::string> curlyQuoteNote(std::string_view text);

// The length of the curly quote `text` starts with, of those the note names (the only bytes
// of a diagnostic hillray writes that are not printable ASCII); 0 if it starts with none.
std::size_t curlyQuoteLengthAt(std::string_view text);

}  // namespace hillray
