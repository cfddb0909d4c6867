// Choosing and drawing pictures in the terminal.
#include "cli/terminal_pictures.hpp"

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>
#include <string>

namespace hillray::cli {
namespace {

using Format = PreviewChoice::Format;

std::optional<PictureProtocol> fromEnvironment(const std::map<std::string, std::string>& variables) {
  return protocolFromEnvironment([&](const char* name) -> const char* {
           const auto found = variables.find(name);
           return found == variables.end() ? nullptr : found->second.c_str();
         }).protocol;
}

Image8 gradient(int width, int height) {
  Image8 image;
  image.width = width;
  image.height = height;
  image.channels = 3;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.values.push_back(static_cast<std::uint8_t>(x * 255 / width));
      image.values.push_back(static_cast<std::uint8_t>(y * 255 / height));
      image.values.push_back(128);
    }
  }
  return image;
}

TEST(TerminalPicturesTest, PreviewChoicesParse) {
  EXPECT_EQ(parsePreviewChoice("auto").format, Format::automatic);
  EXPECT_FALSE(parsePreviewChoice("auto").live);
  EXPECT_EQ(parsePreviewChoice("sixel").format, Format::sixel);
  EXPECT_EQ(parsePreviewChoice("none").format, Format::none);
  const PreviewChoice live = parsePreviewChoice("live");
  EXPECT_TRUE(live.live);
  EXPECT_EQ(live.format, Format::automatic);
  const PreviewChoice liveKitty = parsePreviewChoice("live,kitty");
  EXPECT_TRUE(liveKitty.live);
  EXPECT_EQ(liveKitty.format, Format::kitty);
  EXPECT_EQ(parsePreviewChoice("symbols,live").format, Format::symbols);
  EXPECT_THROW(parsePreviewChoice("kitty,sixel"), std::invalid_argument);
  EXPECT_THROW(parsePreviewChoice("live,none"), std::invalid_argument);
  EXPECT_THROW(parsePreviewChoice("ascii"), std::invalid_argument);
  EXPECT_THROW(parsePreviewChoice(""), std::invalid_argument);
}

TEST(TerminalPicturesTest, TheEnvironmentNamesTheProtocol) {
  EXPECT_EQ(fromEnvironment({{"TERM", "xterm-kitty"}}), PictureProtocol::kitty);
  EXPECT_EQ(fromEnvironment({{"TERM", "xterm-256color"}, {"KITTY_WINDOW_ID", "1"}}), PictureProtocol::kitty);
  EXPECT_EQ(fromEnvironment({{"TERM", "xterm-256color"}, {"TERM_PROGRAM", "iTerm.app"}}), PictureProtocol::iterm);
  EXPECT_EQ(fromEnvironment({{"TERM", "xterm-256color"}, {"LC_TERMINAL", "iTerm2"}}), PictureProtocol::iterm);
  EXPECT_EQ(fromEnvironment({{"TERM", "foot"}}), PictureProtocol::sixel);
  EXPECT_EQ(fromEnvironment({{"TERM", "mlterm"}}), PictureProtocol::sixel);
  // Inside tmux the outer terminal's variables are inherited, but no picture gets through.
  EXPECT_EQ(fromEnvironment({{"TERM", "tmux-256color"}, {"KITTY_WINDOW_ID", "1"}, {"TMUX", "/tmp/t,1,0"}}),
            PictureProtocol::symbols);
  EXPECT_EQ(fromEnvironment({{"TERM", "screen"}}), PictureProtocol::symbols);
  EXPECT_EQ(fromEnvironment({{"TERM", "xterm-256color"}}), std::nullopt);  // ask the terminal
  EXPECT_EQ(fromEnvironment({{"TERM", "xterm-256color"}, {"TMUX", ""}, {"KITTY_WINDOW_ID", ""}}),
            std::nullopt);  // empty says nothing
  EXPECT_TRUE(protocolFromEnvironment([](const char* name) -> const char* {
                return std::string(name) == "TERM" ? "dumb" : nullptr;
              }).dumb);
}

TEST(TerminalPicturesTest, DeviceAttributesWithFourMeanSixel) {
  EXPECT_TRUE(deviceAttributesSaySixel("\033[?62;4;6;22c"));
  EXPECT_TRUE(deviceAttributesSaySixel("\033[?63;1;2;4c"));
  EXPECT_TRUE(deviceAttributesSaySixel("\033[?4c"));
  EXPECT_FALSE(deviceAttributesSaySixel("\033[?62;22c"));
  EXPECT_FALSE(deviceAttributesSaySixel("\033[?64;1;2;6;9;15;44c"));  // 44 is not 4
  EXPECT_FALSE(deviceAttributesSaySixel(""));
  EXPECT_FALSE(deviceAttributesSaySixel("\033[?62;4;"));  // cut short
}

TEST(TerminalPicturesTest, AnExplicitFormatIsHonouredAndAutoIsNothingOffATerminal) {
  const int notATerminal = -1;
  EXPECT_EQ(choosePictureProtocol(Format::kitty, notATerminal), PictureProtocol::kitty);
  EXPECT_EQ(choosePictureProtocol(Format::none, notATerminal), std::nullopt);
  EXPECT_EQ(choosePictureProtocol(Format::automatic, notATerminal), std::nullopt);
  EXPECT_EQ(choosePictureProtocol(Format::automatic, notATerminal, true), PictureProtocol::symbols);
}

TEST(TerminalPicturesTest, APictureFitsTheTerminalInItsProportions) {
  platform::TerminalSize terminal{80, 24, 800, 480};  // 10 x 20 pixel cells
  const PictureGeometry wide = fitPicture(640, 240, terminal, 2);
  EXPECT_EQ(wide.columns, 80);  // 640 x 240 in 10 x 20 cells: 80 x 15
  EXPECT_EQ(wide.rows, 15);
  EXPECT_EQ(wide.cellWidth, 10);
  EXPECT_EQ(wide.cellHeight, 20);
  const PictureGeometry tall = fitPicture(100, 400, terminal, 2);
  EXPECT_EQ(tall.rows, 22);  // 24 less the 2 kept free
  EXPECT_LE(tall.columns, 12);
  EXPECT_GE(tall.columns, 10);
  // A small image is enlarged to the terminal's size.
  EXPECT_EQ(fitPicture(32, 12, terminal, 2).columns, 80);
}

TEST(TerminalPicturesTest, EachProtocolWritesItsOwnSequences) {
  const Image8 image = gradient(40, 20);
  const PictureGeometry geometry{8, 2, 10, 20};
  const std::string kitty = encodePicture(image, PictureProtocol::kitty, geometry, true);
  EXPECT_EQ(kitty.rfind("\033_G", 0), 0u);
  EXPECT_NE(kitty.find("c=8,r=2"), std::string::npos);
  const std::string sixel = encodePicture(image, PictureProtocol::sixel, geometry, true);
  EXPECT_EQ(sixel.rfind("\033P", 0), 0u);
  EXPECT_EQ(sixel.substr(sixel.size() - 2), "\033\\");
  const std::string iterm = encodePicture(image, PictureProtocol::iterm, geometry, true);
  EXPECT_EQ(iterm.rfind("\033]1337;File=", 0), 0u);
  const std::string symbols = encodePicture(image, PictureProtocol::symbols, geometry, true);
  EXPECT_NE(symbols.find("\033[38;2;"), std::string::npos);  // 24-bit foreground colours
  EXPECT_EQ(std::count(symbols.begin(), symbols.end(), '\n'), 1);  // two rows, no newline at the end
  const std::string indexed = encodePicture(image, PictureProtocol::symbols, geometry, false);
  EXPECT_EQ(indexed.find("\033[38;2;"), std::string::npos);
  EXPECT_NE(indexed.find("\033[38;5;"), std::string::npos);
}

}  // namespace
}  // namespace hillray::cli
