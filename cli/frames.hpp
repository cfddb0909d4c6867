#pragma once
// Animation: `render --frames A:B` renders frames A to B, each with the predefined name
// `clock` going from 0 at frame A to 1 at frame B, as POV-Ray's clock does by default
// (+KFI A +KFF B, +KI0 +KF1): clock = (frame - A) / (B - A), and 0 for a single frame.
//
// Frame f is written to the -o name with its `%d` or `%0Nd` (N from 1 to 9) replaced by f
// (`%%` is a `%`); a name without one gets f before its extension, zero-padded to as many
// digits as B has (anim.png, --frames 1:12: anim01.png ... anim12.png), as POV-Ray names
// its frames.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hillray::cli {

struct FrameRange {
  int first = 0;
  int last = 0;
};

// "A:B" with whole numbers 0 <= A <= B <= 999999999; throws UsageError.
FrameRange parseFrameRange(std::string_view text);

// clock at `frame`: (frame - first) / (last - first), 0 when first == last.
double clockAt(const FrameRange& range, int frame);

// Whether `name` holds a frame number conversion (%d, %0Nd); throws UsageError for any other
// use of `%` than those and `%%`, or for more than one conversion.
bool hasFrameNumber(const std::filesystem::path& name);

// The file frame `frame` of `range` is written to, from the -o name (see above).
std::filesystem::path frameOutputPath(const std::filesystem::path& name, int frame,
                                      const FrameRange& range);

// `name` with `%%` read as `%` (the name of a single image).
std::filesystem::path withoutFramePattern(const std::filesystem::path& name);

// Frame numbers in ascending order as ranges: {1, 2, 3, 7, 9, 10} -> "1-3, 7, 9-10".
std::string frameRangesText(const std::vector<int>& frames);

// The one line `render --frames A:B --continue` prints for the frames it skips because they
// were written whole: "frames 1-3, 7 already finished, skipped" ("frame 4 ..." for one).
std::string skippedFramesMessage(const std::vector<int>& frames);

}  // namespace hillray::cli
