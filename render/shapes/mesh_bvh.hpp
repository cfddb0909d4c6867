#pragma once
// A bounding volume hierarchy over the triangles of one mesh: binned SAH build (pbrt-v4's
// BVHAggregate, "Physically Based Rendering" 7.3), flattened depth first into 32-byte nodes.
//
// Layout: nodes[0] is the root; an interior node's first child is the next node in the array
// and `offset` is the index of its second child; a leaf holds `count` (> 0) consecutive
// primitives starting at `offset` in the order build() returns. Bounds are float, which is
// exact here: the mesh's vertices are float32, so the box of a triangle is made of its own
// coordinates and contains it exactly. The ray-box test is the accel family's one
// (render/accel/ray_box.hpp).

#include "render/accel/ray_box.hpp"
#include "render/geometry.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace hillray {

struct MeshBvhNode {
  float lower[3];
  float upper[3];
  std::uint32_t offset;  // leaf: first primitive; interior: index of the second child
  std::uint16_t count;   // primitives in a leaf; 0 for an interior node
  std::uint8_t axis;     // interior: the split axis (for front-to-back order)
  std::uint8_t padding = 0;
};
static_assert(sizeof(MeshBvhNode) == 32);

// The box of one primitive for the build, in float (exact for float32 triangles).
struct MeshBvhPrimitive {
  float lower[3];
  float upper[3];
};

class MeshBvh {
 public:
  // The deepest a build goes (forced median splits keep it there); traversal needs one stack
  // entry per level.
  static constexpr int maxDepth = 96;
  static constexpr int maxLeafSize = 8;

  MeshBvh() = default;
  // Builds over `primitives`; `order` receives the primitive indices in leaf order.
  MeshBvh(const std::vector<MeshBvhPrimitive>& primitives, std::vector<std::uint32_t>& order);

  bool empty() const { return nodes_.empty(); }
  const std::vector<MeshBvhNode>& nodes() const { return nodes_; }
  std::size_t memoryBytes() const { return nodes_.capacity() * sizeof(MeshBvhNode); }
  Bounds3 bounds() const;

  // Does the ray meet the node's box for some t in [tMin, tMax]? (render/accel/ray_box.hpp)
  static bool hitsBox(const MeshBvhNode& node, const RayBoxTest& ray, double tMin, double tMax) {
    const Bounds3 box{Point3(node.lower[0], node.lower[1], node.lower[2]),
                      Point3(node.upper[0], node.upper[1], node.upper[2])};
    return ray.meets(box, tMin, tMax);
  }

  // Front-to-back traversal. `leaf(first, count, tMax)` tests a leaf's primitives and
  // returns true when it found a nearer hit, having lowered tMax to it.
  template <class LeafFunction>
  bool traverse(const Ray& ray, double tMin, double& tMax, LeafFunction&& leaf) const {
    if (nodes_.empty()) return false;
    const RayBoxTest bvhRay(ray);
    std::uint32_t stack[maxDepth + 4];
    int top = 0;
    std::uint32_t current = 0;
    bool found = false;
    for (;;) {
      const MeshBvhNode& node = nodes_[current];
      if (hitsBox(node, bvhRay, tMin, tMax)) {
        if (node.count > 0) {
          if (leaf(node.offset, node.count, tMax)) found = true;
          if (top == 0) break;
          current = stack[--top];
        } else if (bvhRay.negative(node.axis)) {
          stack[top++] = current + 1;
          current = node.offset;
        } else {
          stack[top++] = node.offset;
          current = current + 1;
        }
      } else {
        if (top == 0) break;
        current = stack[--top];
      }
    }
    return found;
  }

 private:
  std::vector<MeshBvhNode> nodes_;
};

}  // namespace hillray
