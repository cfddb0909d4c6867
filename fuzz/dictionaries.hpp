#pragma once
// libFuzzer dictionaries: the words a target's input is made of, so that mutations make them
// whole instead of waiting to stumble on `intersection` a byte at a time. The scene targets'
// dictionary is generated from the grammar's own tables (grammar/keyword_table.hpp: every
// keyword, statement and clause word and camera setting; the built-in functions and
// constants; the operators), so it never falls behind the language; the build writes each
// target's as fuzz/dictionaries/NAME.dict in the build directory (fuzz_tool.cpp).

#include "fuzz/fuzz_target.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace hillray::fuzz {

// The words, unquoted.
std::vector<std::string> dictionaryWords(Target target);

// In libFuzzer's format: one `"word"` per line, `\\`, `\"` and bytes outside printable ASCII
// escaped (`\xNN`).
std::string dictionaryText(Target target);

// One entry as dictionaryText writes it.
std::string dictionaryEntry(std::string_view word);

}  // namespace hillray::fuzz
