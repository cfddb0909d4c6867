#include "render/accel/bvh_builder.hpp"

#include <algorithm>
#include <limits>

namespace hillray {
namespace {

using Parameters = BvhBuildParameters;

double surfaceArea(const Bounds3& b) {
  if (b.empty()) return 0.0;
  const Vec3 e = b.upper - b.lower;
  return 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x);
}

struct Builder {
  const std::vector<Bounds3>& boxes;
  std::vector<Point3> centres;  // by primitive index
  std::vector<std::uint32_t>& order;
  std::vector<BvhNode>& nodes;
  int depth = 0;

  std::uint32_t makeLeaf(std::uint32_t first, std::uint32_t count, const Bounds3& bounds) {
    const auto index = std::uint32_t(nodes.size());
    BvhNode node;
    node.bounds = bounds;
    node.offset = first;
    node.count = std::uint16_t(count);
    nodes.push_back(node);
    return index;
  }

  // Builds the node for order[first, first + count).
  std::uint32_t build(std::uint32_t first, std::uint32_t count, int level) {
    depth = std::max(depth, level + 1);
    Bounds3 bounds, centreBounds;
    for (std::uint32_t i = first; i < first + count; ++i) {
      bounds.include(boxes[order[i]]);
      centreBounds.include(centres[order[i]]);
    }
    const bool lastLevel = level + 1 >= Parameters::maxDepth;
    if (count == 1 || (lastLevel && count <= std::numeric_limits<std::uint16_t>::max())) {
      return makeLeaf(first, count, bounds);
    }

    // The axis of the widest spread of centres; binned SAH over it.
    const Vec3 extent = centreBounds.upper - centreBounds.lower;
    int axis = 0;
    if (extent.y > extent[axis]) axis = 1;
    if (extent.z > extent[axis]) axis = 2;
    std::uint32_t mid = first + count / 2;
    auto begin = order.begin() + first;
    auto end = order.begin() + first + count;
    if (extent[axis] > 0.0) {
      constexpr int binCount = Parameters::binCount;
      struct Bin {
        Bounds3 bounds;
        std::uint32_t count = 0;
      } bins[binCount];
      const double lo = centreBounds.lower[axis];
      const double scale = binCount / extent[axis];
      auto binOf = [&](std::uint32_t primitive) {
        const int b = int((centres[primitive][axis] - lo) * scale);
        return std::clamp(b, 0, binCount - 1);
      };
      for (std::uint32_t i = first; i < first + count; ++i) {
        Bin& bin = bins[binOf(order[i])];
        bin.bounds.include(boxes[order[i]]);
        ++bin.count;
      }
      // Sweep from the right for suffix areas, then from the left for the costs.
      double rightArea[binCount];
      std::uint32_t rightCount[binCount];
      Bounds3 accumulated;
      std::uint32_t n = 0;
      for (int b = binCount - 1; b > 0; --b) {
        accumulated.include(bins[b].bounds);
        n += bins[b].count;
        rightArea[b] = surfaceArea(accumulated);
        rightCount[b] = n;
      }
      accumulated = Bounds3{};
      n = 0;
      double bestCost = infinity;
      int bestSplit = -1;
      for (int b = 1; b < binCount; ++b) {
        accumulated.include(bins[b - 1].bounds);
        n += bins[b - 1].count;
        if (n == 0 || rightCount[b] == 0) continue;
        const double cost = surfaceArea(accumulated) * n + rightArea[b] * rightCount[b];
        if (cost < bestCost) {
          bestCost = cost;
          bestSplit = b;
        }
      }
      const double parentArea = surfaceArea(bounds);
      const double splitCost =
          parentArea > 0.0 ? Parameters::traversalCost + bestCost / parentArea : infinity;
      if (count <= Parameters::maxLeafSize && !(splitCost < double(count))) {
        return makeLeaf(first, count, bounds);
      }
      if (bestSplit > 0) {
        auto middle = std::partition(begin, end, [&](std::uint32_t p) { return binOf(p) < bestSplit; });
        mid = std::uint32_t(middle - order.begin());
      }
    } else if (count <= Parameters::maxLeafSize) {
      return makeLeaf(first, count, bounds);
    }
    if (mid == first || mid == first + count) {
      // All centres in one bin (or coincident): split at the median along the axis.
      mid = first + count / 2;
      std::nth_element(begin, order.begin() + mid, end, [&](std::uint32_t a, std::uint32_t b) {
        return centres[a][axis] < centres[b][axis];
      });
    }
    const auto index = std::uint32_t(nodes.size());
    nodes.emplace_back();
    nodes[index].bounds = bounds;
    nodes[index].axis = std::uint8_t(axis);
    build(first, mid - first, level + 1);
    const std::uint32_t right = build(mid, first + count - mid, level + 1);
    nodes[index].offset = right;
    return index;
  }
};

}  // namespace

Bvh buildBvh(const std::vector<Bounds3>& boxes, std::vector<std::uint32_t> primitives) {
  Bvh bvh;
  bvh.order = std::move(primitives);
  if (bvh.order.empty()) return bvh;
  std::vector<Point3> centres(boxes.size());
  for (std::uint32_t p : bvh.order) centres[p] = boxes[p].centre();
  bvh.nodes.reserve(2 * bvh.order.size());
  Builder builder{boxes, std::move(centres), bvh.order, bvh.nodes};
  builder.build(0, std::uint32_t(bvh.order.size()), 0);
  bvh.depth = builder.depth;
  bvh.nodes.shrink_to_fit();
  return bvh;
}

}  // namespace hillray
