// The one "did you mean" rule (grammar/did_you_mean.hpp), the bounded edit distance behind it,
// and that a huge misspelt name costs no distance computation at all.

#include "grammar/did_you_mean.hpp"
#include "grammar_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace hillray {
namespace {

// The whole Levenshtein table, as a reference for the banded one.
std::size_t fullEditDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> table(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) table[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) table[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      table[i][j] = std::min({table[i - 1][j] + 1, table[i][j - 1] + 1,
                              table[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    }
  }
  return table[a.size()][b.size()];
}

TEST(DidYouMean, AllowedEditsGrowWithTheWordUpToThree) {
  EXPECT_EQ(allowedEdits(1), 1u);
  EXPECT_EQ(allowedEdits(4), 1u);
  EXPECT_EQ(allowedEdits(5), 2u);
  EXPECT_EQ(allowedEdits(8), 2u);
  EXPECT_EQ(allowedEdits(9), 3u);
  EXPECT_EQ(allowedEdits(300'000), 3u);
}

TEST(DidYouMean, BandedDistanceAgreesWithTheFullTable) {
  std::mt19937 random(11);
  std::uniform_int_distribution<int> length(0, 12);
  std::uniform_int_distribution<int> letter(0, 2);  // a small alphabet: many near misses
  for (int trial = 0; trial < 3000; ++trial) {
    std::string a, b;
    for (int i = length(random); i > 0; --i) a += static_cast<char>('a' + letter(random));
    for (int i = length(random); i > 0; --i) b += static_cast<char>('a' + letter(random));
    const std::size_t exact = fullEditDistance(a, b);
    for (std::size_t bound = 0; bound <= 5; ++bound) {
      const auto within = editDistanceWithin(a, b, bound);
      if (exact <= bound) {
        ASSERT_TRUE(within.has_value()) << a << " " << b << " bound " << bound;
        EXPECT_EQ(*within, exact) << a << " " << b << " bound " << bound;
      } else {
        EXPECT_FALSE(within.has_value()) << a << " " << b << " bound " << bound;
      }
    }
  }
}

TEST(DidYouMean, DistanceWorkStaysInTheBand) {
  const std::string a(300'000, 'q');
  std::string b = a;
  b[1000] = 'x';
  b.erase(200'000, 1);
  SuggestionWork work;
  EXPECT_EQ(editDistanceWithin(a, b, 3, &work), 2u);
  EXPECT_EQ(work.distancesComputed, 1u);
  EXPECT_LE(work.cellsComputed, (2 * 3 + 1) * a.size());
  // Strings that differ from the start stop after a few rows.
  SuggestionWork unlike;
  EXPECT_FALSE(editDistanceWithin(a, std::string(300'000, 'z'), 3, &unlike).has_value());
  EXPECT_LT(unlike.cellsComputed, 50u);
  // Lengths further apart than the bound: nothing is computed.
  SuggestionWork apart;
  EXPECT_FALSE(editDistanceWithin(a, "cube", 3, &apart).has_value());
  EXPECT_EQ(apart.distancesComputed, 0u);
  EXPECT_EQ(apart.cellsComputed, 0u);
}

TEST(DidYouMean, CaseOnlyComesFirstThenTheClosestThenTheFirstListed) {
  const std::vector<std::string_view> candidates{"cube", "Cube", "cone", "cubes"};
  auto found = closestCandidate("CUBE", candidates);
  ASSERT_TRUE(found);
  EXPECT_EQ(found->candidate, "cube");
  EXPECT_TRUE(found->differsOnlyInCase);
  found = closestCandidate("cubx", candidates);
  ASSERT_TRUE(found);
  EXPECT_EQ(found->candidate, "cube");  // cube and Cube are one edit away; cube is first
  EXPECT_FALSE(found->differsOnlyInCase);
  found = closestCandidate("cubesx", candidates);
  ASSERT_TRUE(found);
  EXPECT_EQ(found->candidate, "cubes");  // one edit, where cube is two
  EXPECT_FALSE(closestCandidate("cxbx", candidates));  // two edits for a 4-letter word
}

TEST(DidYouMean, TheNoteSaysWhatIsCaseSensitive) {
  std::vector<std::string> notes;
  addDidYouMean(notes, "Width", std::vector<std::string>{"width", "height"}, "names");
  addDidYouMean(notes, "heigth", std::vector<std::string>{"width", "height"}, "names");
  addDidYouMean(notes, "depth", std::vector<std::string>{"width", "height"}, "names");
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_EQ(notes[0], "note: did you mean `width`? (names are case-sensitive)");
  EXPECT_EQ(notes[1], "note: did you mean `height`?");
}

// The unified rule changes the parser's suggestions for words of 9 bytes or more, which may
// now be 3 edits away (they were allowed 2).
TEST(DidYouMean, ParserSuggestsLongKeywordsThreeEditsAway) {
  using grammar_test::errorOf;
  // A missing letter and two swapped: 3 edits.
  EXPECT_EQ(errorOf("maxRecursonDepht 3").notes.at(0), "note: did you mean `maxRecursionDepth`?");
  EXPECT_EQ(errorOf("translat 1 2 3").notes.at(0), "note: did you mean `translate`?");
  EXPECT_TRUE(errorOf("transform 1 2 3").notes.empty());  // 4 edits from translate
}

// A 300 KB unknown name: a located error with no suggestion, and no distance is computed
// (every candidate's length differs from it by more than the allowed edits).
TEST(DidYouMean, AHugeUnknownNameCostsNoDistance) {
  const std::string name(300'000, 'q');
  std::vector<std::string_view> words;
  for (const auto& info : ast::allKeywords()) words.push_back(info.spelling);
  SuggestionWork work;
  EXPECT_FALSE(closestCandidate(name, words, &work));
  EXPECT_EQ(work.distancesComputed, 0u);
  EXPECT_EQ(work.cellsComputed, 0u);

  const Diagnostic diagnostic = grammar_test::errorOf("cube\n" + name + "\n");
  EXPECT_EQ(diagnostic.location.line, 2u);
  EXPECT_EQ(diagnostic.location.column, 1u);
  EXPECT_EQ(diagnostic.message, "unknown statement `" + std::string(40, 'q') + "...`");
  EXPECT_TRUE(diagnostic.notes.empty());
}

}  // namespace
}  // namespace hillray
