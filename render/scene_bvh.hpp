#pragma once
// A bounding volume hierarchy over a scene's objects: binned SAH build over their world boxes,
// flattened depth-first (the left child follows its parent, the right child is named), and a
// front-to-back traversal with a conservative slab test.
//
// Unbounded objects (a plane: any box coordinate infinite) are not put in the tree, where one
// infinite box would make every box above it infinite and its SAH meaningless; they are kept in
// a list the traversal tests always, first. Objects with empty boxes (a Boolean that keeps
// nothing) are in neither: no ray can meet them.
//
// Slab test: t of the two slab planes per axis from the ray's reciprocal direction; the far t
// widened by 1 + 2 gamma(3) (pbrt-v4: the rounding of the subtraction and product), so a box
// the ray meets is never missed. A ray parallel to a slab has an infinite reciprocal: an origin
// outside the slab gives near = far = +-infinity (rejected), an origin inside it gives -infinity
// and +infinity (no clipping); an origin exactly in a slab plane gives 0 * infinity = NaN,
// which the comparisons ignore (no clipping: conservative).

#include "render/geometry.hpp"
#include "render/float_error.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace hillray {

struct SceneBvhNode {
  Bounds3 bounds;
  std::uint32_t offset = 0;  // leaf: first index into order(); inner: the right child
  std::uint16_t count = 0;   // leaf: how many primitives; 0 for an inner node
  std::uint8_t axis = 0;     // inner: the split axis (front-to-back order)
};

class SceneBvh {
 public:
  SceneBvh() = default;
  explicit SceneBvh(const std::vector<Bounds3>& boxes);

  // Calls test(index, tMax) for every primitive whose box the ray may meet in [0, tMax], the
  // unbounded ones first, then the tree front to back; test returns true when it found a hit
  // nearer than tMax, having lowered tMax to it. Returns whether any test did.
  template <typename Test>
  bool traverse(const Ray& ray, double& tMax, Test&& test) const;

  const std::vector<SceneBvhNode>& nodes() const { return nodes_; }
  const std::vector<std::uint32_t>& order() const { return order_; }
  const std::vector<std::uint32_t>& unbounded() const { return unbounded_; }
  int depth() const { return depth_; }

  static constexpr int maxDepth = 64;  // the traversal stack; the build stops splitting there

 private:
  std::vector<SceneBvhNode> nodes_;
  std::vector<std::uint32_t> order_;      // primitive indices, leaves' ranges
  std::vector<std::uint32_t> unbounded_;  // primitive indices tested always
  int depth_ = 0;
};

struct SceneBvhRay {
  Point3 origin;
  Vec3 inverse;
  int negative[3];
  explicit SceneBvhRay(const Ray& ray)
      : origin(ray.origin), inverse(1.0 / ray.direction.x, 1.0 / ray.direction.y, 1.0 / ray.direction.z) {
    for (int axis = 0; axis < 3; ++axis) negative[axis] = ray.direction[axis] < 0.0 ? 1 : 0;
  }
};

// Does the ray meet the box for some t in [0, tMax]? (Conservative; see the file comment.)
inline bool rayMeetsBounds(const Bounds3& box, const SceneBvhRay& ray, double tMax) {
  double t0 = 0.0;
  double t1 = tMax;
  for (int axis = 0; axis < 3; ++axis) {
    const double lowerT = (box.lower[axis] - ray.origin[axis]) * ray.inverse[axis];
    const double upperT = (box.upper[axis] - ray.origin[axis]) * ray.inverse[axis];
    const double tNear = ray.negative[axis] ? upperT : lowerT;
    const double tFar = (ray.negative[axis] ? lowerT : upperT) * (1.0 + 2.0 * gamma(3));
    if (tNear > t0) t0 = tNear;  // NaN compares false: no clipping
    if (tFar < t1) t1 = tFar;
    if (t0 > t1) return false;
  }
  return true;
}

template <typename Test>
bool SceneBvh::traverse(const Ray& ray, double& tMax, Test&& test) const {
  bool found = false;
  for (std::uint32_t index : unbounded_) {
    if (test(index, tMax)) found = true;
  }
  if (nodes_.empty()) return found;
  const SceneBvhRay bvhRay(ray);
  std::uint32_t stack[maxDepth + 1];
  int top = 0;
  std::uint32_t current = 0;
  for (;;) {
    const SceneBvhNode& node = nodes_[current];
    if (rayMeetsBounds(node.bounds, bvhRay, tMax)) {
      if (node.count > 0) {
        for (std::uint32_t i = node.offset; i < node.offset + node.count; ++i) {
          if (test(order_[i], tMax)) found = true;
        }
      } else if (bvhRay.negative[node.axis]) {
        stack[top++] = current + 1;
        current = node.offset;
        continue;
      } else {
        stack[top++] = node.offset;
        current = current + 1;
        continue;
      }
    }
    if (top == 0) break;
    current = stack[--top];
  }
  return found;
}

}  // namespace hillray
