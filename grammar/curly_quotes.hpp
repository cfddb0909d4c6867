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

}  // namespace hillray
