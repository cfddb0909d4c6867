#include "cli/frames.hpp"

#include "cli/exit_status.hpp"

#include <charconv>
#include <cstdio>
#include <optional>
#include <string>

namespace hillray::cli {
namespace {

constexpr int kMaxFrame = 999'999'999;

std::optional<int> wholeNumber(std::string_view text) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < 0 || value > kMaxFrame) {
    return std::nullopt;
  }
  return value;
}

// One `%` conversion of a name: where it starts and ends, and its zero-padded width (0: none).
struct Conversion {
  std::size_t begin = 0, end = 0;
  int width = 0;
};

// The frame number conversion in `text`, if any; throws UsageError for a malformed `%`.
std::optional<Conversion> findConversion(const std::string& text) {
  std::optional<Conversion> found;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') continue;
    if (i + 1 < text.size() && text[i + 1] == '%') {
      ++i;
      continue;
    }
    Conversion conversion{i, i + 1, 0};
    if (i + 3 < text.size() && text[i + 1] == '0' && text[i + 2] >= '1' && text[i + 2] <= '9' &&
        text[i + 3] == 'd') {
      conversion = Conversion{i, i + 4, text[i + 2] - '0'};
    } else if (i + 1 < text.size() && text[i + 1] == 'd') {
      conversion = Conversion{i, i + 2, 0};
    } else {
      throw UsageError("-o " + text + ": a `%` in an output name is a frame number, %d or %04d "
                       "(a literal `%` is %%)");
    }
    if (found) throw UsageError("-o " + text + ": more than one frame number in the name");
    found = conversion;
    i = conversion.end - 1;
  }
  return found;
}

std::string unescapePercents(const std::string& text) {
  std::string result;
  for (std::size_t i = 0; i < text.size(); ++i) {
    result += text[i];
    if (text[i] == '%' && i + 1 < text.size() && text[i + 1] == '%') ++i;
  }
  return result;
}

std::string padded(int number, int width) {
  char text[16];
  std::snprintf(text, sizeof text, "%0*d", width, number);
  return text;
}

}  // namespace

FrameRange parseFrameRange(std::string_view text) {
  const std::size_t colon = text.find(':');
  const auto first = wholeNumber(text.substr(0, colon));
  const auto last = colon == std::string_view::npos ? std::nullopt : wholeNumber(text.substr(colon + 1));
  if (!first || !last) {
    throw UsageError("--frames " + std::string(text) + ": expected FIRST:LAST, whole numbers from 0 to " +
                     std::to_string(kMaxFrame));
  }
  if (*first > *last) {
    throw UsageError("--frames " + std::string(text) + ": the first frame is after the last");
  }
  return {*first, *last};
}

double clockAt(const FrameRange& range, int frame) {
  if (range.last == range.first) return 0.0;
  return static_cast<double>(frame - range.first) / static_cast<double>(range.last - range.first);
}

bool hasFrameNumber(const std::filesystem::path& name) {
  return findConversion(name.string()).has_value();
}

std::filesystem::path frameOutputPath(const std::filesystem::path& name, int frame,
                                      const FrameRange& range) {
  const std::string text = name.string();
  if (const auto conversion = findConversion(text)) {
    return unescapePercents(text.substr(0, conversion->begin)) + padded(frame, conversion->width) +
           unescapePercents(text.substr(conversion->end));
  }
  const int digits = static_cast<int>(std::to_string(range.last).size());
  std::filesystem::path path = withoutFramePattern(name);
  const std::string extension = path.extension().string();
  path.replace_filename(path.stem().string() + padded(frame, digits) + extension);
  return path;
}

std::filesystem::path withoutFramePattern(const std::filesystem::path& name) {
  return unescapePercents(name.string());
}

std::string frameRangesText(const std::vector<int>& frames) {
  std::string text;
  for (std::size_t i = 0; i < frames.size();) {
    std::size_t end = i + 1;  // frames[i..end) are consecutive numbers
    while (end < frames.size() && frames[end] == frames[end - 1] + 1) ++end;
    if (!text.empty()) text += ", ";
    text += std::to_string(frames[i]);
    if (end - i > 1) text += "-" + std::to_string(frames[end - 1]);
    i = end;
  }
  return text;
}

std::string skippedFramesMessage(const std::vector<int>& frames) {
  return std::string(frames.size() == 1 ? "frame " : "frames ") + frameRangesText(frames) +
         " already finished, skipped";
}

}  // namespace hillray::cli
