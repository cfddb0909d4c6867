#pragma once
// "note: did you mean `cube`?" for a misspelt word: one rule for the parser (statement words,
// clause words, camera settings) and the interpreter (definitions, variables, functions).
//
// The rule: a candidate that differs from the word only in upper/lower case is suggested
// first, with a note that case matters. Otherwise the candidate fewest edits away (byte
// insertions, deletions and substitutions), if it is at most allowedEdits(word) edits away;
// of equally close candidates, the first listed.
//
// The work is bounded for any input: a candidate whose length differs from the word's by more
// than the allowed edits is skipped without computing anything (so a word longer than every
// candidate by more than that costs one length comparison per candidate), and the distance is
// computed only on the band of cells within the allowed edits of the diagonal, stopping as
// soon as a whole row is beyond them: at most (2 * allowed + 1) cells per byte of the word.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hillray {

// At most 1 edit for a word of up to 4 bytes, 2 up to 8, 3 for longer words.
constexpr std::size_t allowedEdits(std::size_t wordLength) {
  if (wordLength <= 4) return 1;
  if (wordLength <= 8) return 2;
  return 3;
}

struct Suggestion {
  std::string_view candidate;
  bool differsOnlyInCase = false;
};

// What closestCandidate computed, for tests that check the work stays bounded.
struct SuggestionWork {
  std::size_t distancesComputed = 0;  // candidates whose edit distance was computed at all
  std::size_t cellsComputed = 0;      // cells of the distance table filled, over all of them
};

// The edit distance between `a` and `b` if it is at most `bound`, else nothing.
std::optional<std::size_t> editDistanceWithin(std::string_view a, std::string_view b,
                                              std::size_t bound, SuggestionWork* work = nullptr);

// The candidate `word` most likely misspells, by the rule above, or nothing.
std::optional<Suggestion> closestCandidate(std::string_view word,
                                           std::span<const std::string_view> candidates,
                                           SuggestionWork* work = nullptr);

// Appends "note: did you mean `x`?" to `notes` when closestCandidate finds one; for a
// difference in case only, with " (WHAT are case-sensitive)", `what` being "keywords" or
// "names".
void addDidYouMean(std::vector<std::string>& notes, std::string_view word,
                   std::span<const std::string_view> candidates, std::string_view what);
void addDidYouMean(std::vector<std::string>& notes, std::string_view word,
                   const std::vector<std::string>& candidates, std::string_view what);

// The word a "did you mean" note of addDidYouMean's suggests, if `notes` holds one (for
// `check --diagnostics json`'s suggestion).
std::optional<std::string> suggestionInNotes(const std::vector<std::string>& notes);

}  // namespace hillray
