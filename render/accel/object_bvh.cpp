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
  bvh_ = buildBvh(boxes, std::move(bounded));
}

}  // namespace hillray
