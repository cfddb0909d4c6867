#pragma once
// How often a piece of text occurs in a longer one, for the tests that check that something
// was written once (or N times) in a file or an output.

#include <string>

namespace hillray::testing_support {

// The places `what` starts in `text`, overlapping ones counted ("aa" occurs twice in "aaa").
inline int occurrences(const std::string& text, const std::string& what) {
  int count = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++count;
  return count;
}

}  // namespace hillray::testing_support
