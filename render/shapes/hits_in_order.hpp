#pragma once

// Shape::hitsInOrder for a shape that solves every crossing of a ray at once (the tapered
// cylinder and the tapered tube): its candidates, each with its t along the ray from a
// shifted origin, become the hits intersect() would give if asked again and again from each
// hit's t. intersect() picks, among the candidates beyond its tMin, the one of least t (the
// first solved among equals), and shift + t grows with t (rounding is monotone): so the hits
// are the candidates in order of t (stably sorted), each taken when its shift + t is beyond
// the last taken one's. One solve instead of one per hit.

#include "render/shapes/shape.hpp"

#include <cstddef>
#include <span>

namespace hillray {

// `list[0..count)` the candidates (count <= maxCount); `makeHit(candidate, hit)` fills a hit.
template <int maxCount, class Candidate, class MakeHit>
std::size_t candidatesInOrder(const Candidate* list, int count, double shift, double tMin,
                              std::span<ShapeHit> hits, MakeHit makeHit) {
  const Candidate* order[maxCount];
  for (int i = 0; i < count; ++i) {
    // Insertion sort, stable: candidates of equal t keep their order.
    int j = i;
    while (j > 0 && list[i].t < order[j - 1]->t) {
      order[j] = order[j - 1];
      --j;
    }
    order[j] = &list[i];
  }
  std::size_t written = 0;
  double last = tMin;
  for (int i = 0; i < count && written < hits.size(); ++i) {
    if (!(shift + order[i]->t > last)) continue;
    makeHit(order[i], hits[written]);
    last = hits[written].t;
    ++written;
  }
  return written;
}

}  // namespace hillray
