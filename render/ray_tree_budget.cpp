#include "render/ray_tree_budget.hpp"

#include <algorithm>
#include <vector>

namespace hillray {

std::int64_t rayTreeSize(double reflectivity, double transparency, int maxRecursionDepth) {
  constexpr double cutoff = 1.0 / 255.0;
  constexpr std::int64_t saturated = std::int64_t(1) << 62;
  // count[i]: paths at this level with i reflections (and level - i refractions): all have the
  // weight r^i t^(level - i), so a level is a row of Pascal's triangle, cut where the weight
  // falls below the cut-off.
  std::vector<std::int64_t> count{1};
  std::int64_t total = 1;  // the camera ray
  for (int level = 1; level <= maxRecursionDepth; ++level) {
    std::vector<std::int64_t> next(std::size_t(level) + 1, 0);
    for (std::size_t i = 0; i < count.size(); ++i) {
      if (count[i] == 0) continue;
      if (reflectivity > 0.0) next[i + 1] = std::min(saturated, next[i + 1] + count[i]);
      if (transparency > 0.0) next[i] = std::min(saturated, next[i] + count[i]);
    }
    bool any = false;
    for (std::size_t i = 0; i < next.size(); ++i) {
      double weight = 1.0;
      for (std::size_t k = 0; k < i; ++k) weight *= reflectivity;
      for (std::size_t k = i; k < std::size_t(level); ++k) weight *= transparency;
      if (weight < cutoff) next[i] = 0;
      any = any || next[i] != 0;
      total = std::min(saturated, total + next[i]);
    }
    if (!any) break;
    count = std::move(next);
  }
  return total;
}

}  // namespace hillray
