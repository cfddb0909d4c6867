#pragma once
// The one BVH builder of the acceleration structures: binned SAH (pbrt-v4's BVHAggregate,
// "Physically Based Rendering" 7.3) over boxes, flattened depth first: an inner node's first
// child is the next node, its second child is named by `offset`; a leaf holds `count` (> 0)
// consecutive entries of `order` from `offset`. Triangles are Embree's (embree_triangles.hpp);
// what is built here are the object level (object_bvh.hpp) and whatever else holds few,
// expensive primitives.
//
// Costs are in units of one primitive test. A node's box test costs `traversalCost` (an
// eighth: a slab test against an object's quadratic, quartic, Boolean or mesh query); leaves
// hold at most `maxLeafSize` primitives, and the build splits at the median of the widest
// axis where the SAH finds no split (all centres in one bin) and stops splitting at
// `maxDepth` (the traversal's stack size).

#include "render/geometry.hpp"

#include <cstdint>
#include <vector>

namespace hillray {

struct BvhNode {
  Bounds3 bounds;
  std::uint32_t offset = 0;  // leaf: first index into order; inner: the second child
  std::uint16_t count = 0;   // leaf: how many primitives; 0 for an inner node
  std::uint8_t axis = 0;     // inner: the split axis (front-to-back order)
};

struct BvhBuildParameters {
  static constexpr int binCount = 16;
  static constexpr std::uint32_t maxLeafSize = 4;
  static constexpr double traversalCost = 0.125;
  static constexpr int maxDepth = 64;
};

struct Bvh {
  std::vector<BvhNode> nodes;        // nodes[0] is the root; empty when nothing was given
  std::vector<std::uint32_t> order;  // primitive indices in leaf order
  int depth = 0;                     // levels, at most BvhBuildParameters::maxDepth
};

// Builds over boxes[i] for i in `primitives` (each box finite and not empty).
Bvh buildBvh(const std::vector<Bounds3>& boxes, std::vector<std::uint32_t> primitives);

}  // namespace hillray
