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
    if (note.rfind("note: looked for ", 0) == 0) {
      EXPECT_NE(note.find("mesh\\x01\\xE9.sdl"), std::string::npos) << note;
    }
  }
}

TEST(PrintableMessages, TheParenthesesNoteShowsTheArgumentEscaped) {
  const auto error = errorOf("translate 1 2 0*spher\xff\xff" "e\n");
  EXPECT_TRUE(printable(error.message)) << error.message;
  ASSERT_FALSE(error.notes.empty());
  for (const std::string& note : error.notes) EXPECT_TRUE(printable(note)) << note;
  EXPECT_NE(error.formatted.find("(0*spher\\xFF\\xFFe)"), std::string::npos) << error.formatted;
}

// The source line is echoed with its control bytes as '?' (the caret still under its column):
// a NUL in it cut the whole diagnostic short, caret and notes, where it was printed as a C
// string (SourceError::what()).
TEST(PrintableMessages, TheEchoedSourceLineHoldsNoControlByte) {
  const auto error = errorOf(std::string("translate 1 2 cube\x01\0\0\x1b=\n", 24));
  EXPECT_EQ(error.formatted.find('\0'), std::string::npos);
  EXPECT_NE(error.formatted.find("\ntranslate 1 2 cube???\?=\n              ^\n"), std::string::npos) << error.formatted;
  for (const char c : error.formatted) {
    EXPECT_TRUE(static_cast<unsigned char>(c) >= 0x20 || c == '\n') << static_cast<int>(c);
  }
}

}  // namespace
}  // namespace hillray
