#include "render/accel/object_bvh.hpp"

#include <cmath>

namespace hillray {
namespace {

bool finiteBox(const Bounds3& b) {
  for (int axis = 0; axis < 3; ++axis) {
    if (!std::isfinite(b.lower[axis]) || !std::isfinite(b.upper[axis])) return false;
  }
  return true;
}

}  // namespace

ObjectBvh::ObjectBvh(const std::vector<Bounds3>& boxes) {
  std::vector<std::uint32_t> bounded;
  for (std::uint32_t i = 0; i < boxes.size(); ++i) {
    const Bounds3& box = boxes[i];
    if (box.empty()) continue;  // nothing to meet
    if (!finiteBox(box)) {
      unbounded_.push_back(i);
      continue;
    }
    bounded.push_back(i);
  }
  const std::size_t boundedCount = bounded.size();
  bvh_ = buildBvh(boxes, std::move(bounded));
  if (boundedCount == 0 || boundedCount > std::size_t(flatListLimit)) return;
  // Each octant's order: the walk with every box met, the near child first by its signs.
  for (int octant = 0; octant < 8; ++octant) {
    std::vector<FlatEntry>& order = flatOrder_[octant];
    std::size_t skipped = 0;
    walkNodes([](const Bounds3&) { return true; }, [octant](int axis) { return ((octant >> axis) & 1) != 0; },
              [&](std::uint32_t index, bool) {
                if (skipped < unbounded_.size()) {
                  ++skipped;  // the unbounded ones come first, tested before the tree
                } else {
                  order.push_back(FlatEntry{index, boxes[index]});
                }
                return true;
              });
  }
}

}  // namespace hillray
