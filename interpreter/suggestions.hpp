#pragma once
// "did you mean `x`?" notes for misspelt names.

#include <string>
#include <vector>

namespace hillray {

// A one-element note list naming the candidate closest to `name` (by edit distance, at most a
// third of the name's length), or an empty list.
std::vector<std::string> didYouMean(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace hillray
