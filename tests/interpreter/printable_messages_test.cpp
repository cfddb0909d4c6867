// No byte of the input reaches the terminal raw through a message or a note: names and tokens
// are shown as shownText shows them (\xNN). Found by the scene fuzzers (fuzz/regressions/).

#include "tests/interpreter/interpreter_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace hillray {
namespace {

using testing_support::errorOf;

bool printable(const std::string& text) {
  return std::all_of(text.begin(), text.end(), [](char c) {
    const auto byte = static_cast<unsigned char>(c);
    return byte >= 0x20 && byte < 0x7f;
  });
}

TEST(PrintableMessages, AFileNotFoundIsNamedEscapedInTheMessageAndTheNotes) {
  const auto error = errorOf("include \"mesh\x01\xe9.sdl\"\n");
  EXPECT_EQ(error.message, "included file `mesh\\x01\\xE9.sdl` not found");
  ASSERT_FALSE(error.notes.empty());
  for (const std::string& note : error.notes) {
    EXPECT_TRUE(printable(note)) << note;
    EXPECT_NE(note.find("mesh\\x01\\xE9.sdl"), std::string::npos) << note;
  }
}

TEST(PrintableMessages, TheParenthesesNoteShowsTheArgumentEscaped) {
  const auto error = errorOf(std::string("translate 1 2 cube\x01\x00=\n", 22));
  EXPECT_TRUE(printable(error.message)) << error.message;
  ASSERT_FALSE(error.notes.empty());
  for (const std::string& note : error.notes) EXPECT_TRUE(printable(note)) << note;
  EXPECT_NE(error.formatted.find("(cube\\x01\\x00=)"), std::string::npos) << error.formatted;
}

}  // namespace
}  // namespace hillray
