#include "grammar/did_you_mean.hpp"

#include "grammar/diagnostic.hpp"

#include <algorithm>

namespace hillray {

namespace {

char lowered(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

bool equalIgnoringCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(),
                    [](char x, char y) { return lowered(x) == lowered(y); });
}

}  // namespace

std::optional<std::size_t> editDistanceWithin(std::string_view a, std::string_view b,
                                              std::size_t bound, SuggestionWork* work) {
  const std::size_t rows = a.size();
  const std::size_t columns = b.size();
  if ((rows > columns ? rows - columns : columns - rows) > bound) return std::nullopt;
  if (work != nullptr) ++work->distancesComputed;
  // Row i holds the distances from a's first i bytes to each prefix of b. Only the cells with
  // |i - j| <= bound can be within the bound; any other cell stands for "beyond", the value
  // bound + 1 (every cell is clamped to it, so the sums below cannot overflow).
  const std::size_t beyond = bound + 1;
  std::vector<std::size_t> previous(columns + 1, beyond);
  std::vector<std::size_t> current(columns + 1, beyond);
  for (std::size_t j = 0; j <= std::min(columns, bound); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= rows; ++i) {
    const std::size_t first = i > bound ? i - bound : 0;
    const std::size_t last = std::min(columns, i + bound);
    // The cell left of the band still holds a value from two rows up. (The cell right of the
    // previous row's band was never written: the band only moves right.)
    if (first > 0) current[first - 1] = beyond;
    std::size_t rowMinimum = beyond;
    if (first == 0) {
      current[0] = i;
      rowMinimum = i;
    }
    for (std::size_t j = std::max<std::size_t>(first, 1); j <= last; ++j) {
      const std::size_t substitute = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      const std::size_t cell =
          std::min({substitute, previous[j] + 1, current[j - 1] + 1, beyond});
      current[j] = cell;
      rowMinimum = std::min(rowMinimum, cell);
    }
    if (work != nullptr) work->cellsComputed += last + 1 - first;
    // A row's smallest value never decreases in the rows below it (each cell is at least its
    // upper-left neighbour), so a row wholly beyond the bound ends the search.
    if (rowMinimum > bound) return std::nullopt;
    std::swap(previous, current);
  }
  if (previous[columns] > bound) return std::nullopt;
  return previous[columns];
}

std::optional<Suggestion> closestCandidate(std::string_view word,
                                           std::span<const std::string_view> candidates,
                                           SuggestionWork* work) {
  for (const std::string_view candidate : candidates) {
    if (equalIgnoringCase(word, candidate)) return Suggestion{candidate, true};
  }
  std::optional<Suggestion> best;
  std::size_t bestDistance = allowedEdits(word.size()) + 1;
  for (const std::string_view candidate : candidates) {
    // Only a strictly closer candidate can replace the best so far.
    const auto distance = editDistanceWithin(word, candidate, bestDistance - 1, work);
    if (distance && *distance < bestDistance) {
      bestDistance = *distance;
      best = Suggestion{candidate, false};
    }
  }
  return best;
}

namespace {

constexpr std::string_view kDidYouMean = "note: did you mean `";
constexpr std::string_view kDidYouMeanEnd = "`?";

}  // namespace

void addDidYouMean(std::vector<std::string>& notes, std::string_view word,
                   std::span<const std::string_view> candidates, std::string_view what) {
  const auto suggestion = closestCandidate(word, candidates);
  if (!suggestion) return;
  // Candidates are keywords and names: quotedText leaves them as they are.
  std::string note = std::string(kDidYouMean) + shownText(suggestion->candidate) +
                     std::string(kDidYouMeanEnd);
  if (suggestion->differsOnlyInCase) note += " (" + std::string(what) + " are case-sensitive)";
  notes.push_back(std::move(note));
}

void addDidYouMean(std::vector<std::string>& notes, std::string_view word,
                   const std::vector<std::string>& candidates, std::string_view what) {
  const std::vector<std::string_view> views(candidates.begin(), candidates.end());
  addDidYouMean(notes, word, views, what);
}

std::optional<std::string> suggestionInNotes(const std::vector<std::string>& notes) {
  for (const std::string& note : notes) {
    if (note.compare(0, kDidYouMean.size(), kDidYouMean) != 0) continue;
    const std::size_t end = note.find(kDidYouMeanEnd, kDidYouMean.size());
    if (end != std::string::npos) return note.substr(kDidYouMean.size(), end - kDidYouMean.size());
  }
  return std::nullopt;
}

}  // namespace hillray
