#include "grammar/curly_quotes.hpp"

#include <array>

namespace hillray {
namespace {

struct CurlyQuote {
  std::string_view utf8;
  bool isDouble;
};

constexpr std::array<CurlyQuote, 4> kCurlyQuotes{{
    {"\xE2\x80\x9C", true},   // “ U+201C
    {"\xE2\x80\x9D", true},   // ” U+201D
    {"\xE2\x80\x98", false},  // ‘ U+2018
    {"\xE2\x80\x99", false},  // ’ U+2019
}};

}  // namespace

std::optional<std::string> curlyQuoteNote(std::string_view text) {
  std::size_t first = std::string_view::npos;
  const CurlyQuote* found = nullptr;
  for (const CurlyQuote& quote : kCurlyQuotes) {
    const std::size_t at = text.find(quote.utf8);
    if (at < first) {
      first = at;
      found = &quote;
    }
  }
  if (found == nullptr) return std::nullopt;
  std::string note = "note: `" + std::string(found->utf8) +
                     "` is a curly (typographic) quote: use straight quotes, \"like this\"";
  if (!found->isDouble) note += " (file names are quoted with the double quote `\"`)";
  return note;
}

std::size_t curlyQuoteLengthAt(std::string_view text) {
  for (const CurlyQuote& quote : kCurlyQuotes)
    if (text.substr(0, quote.utf8.size()) == quote.utf8) return quote.utf8.size();
  return 0;
}

}  // namespace hillray
