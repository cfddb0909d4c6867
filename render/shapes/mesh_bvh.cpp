#include "render/shapes/mesh_bvh.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace hillray {

namespace {

// The build works on references: a primitive's box, its centroid and its index, partitioned
// in place (one contiguous array, so each level of the build streams through memory).
struct Reference {
  float lower[3];
  float upper[3];
  float centroid[3];
  std::uint32_t index;
};

struct Box {
  float lower[3] = {std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
                    std::numeric_limits<float>::infinity()};
  float upper[3] = {-std::numeric_limits<float>::infinity(),
                    -std::numeric_limits<float>::infinity(),
                    -std::numeric_limits<float>::infinity()};

  void include(const float* lo, const float* hi) {
    for (int a = 0; a < 3; ++a) {
      lower[a] = std::min(lower[a], lo[a]);
      upper[a] = std::max(upper[a], hi[a]);
    }
  }
  void include(const Box& b) { include(b.lower, b.upper); }
  bool empty() const { return lower[0] > upper[0]; }
  // Half the surface area, in double (the SAH only compares ratios).
  double halfArea() const {
    if (empty()) return 0.0;
    const double x = double(upper[0]) - lower[0];
    const double y = double(upper[1]) - lower[1];
    const double z = double(upper[2]) - lower[2];
    return x * y + y * z + z * x;
  }
};

constexpr int binCount = 12;       // pbrt-v4's choice: enough for a good split, cheap to sweep
constexpr double traversalCost = 0.5;  // relative to one ray-triangle test (pbrt-v4)
constexpr int medianDepth = 64;    // past this depth, split at the median: bounded depth

class Builder {
 public:
  Builder(std::vector<Reference>& refs, std::vector<MeshBvhNode>& nodes) : refs_(refs), nodes_(nodes) {}

  void build(std::size_t begin, std::size_t end, int depth) {
    const std::uint32_t nodeIndex = static_cast<std::uint32_t>(nodes_.size());
    nodes_.emplace_back();
    Box bounds, centroids;
    for (std::size_t i = begin; i < end; ++i) {
      bounds.include(refs_[i].lower, refs_[i].upper);
      centroids.include(refs_[i].centroid, refs_[i].centroid);
    }
    const std::size_t count = end - begin;

    auto makeLeaf = [&] {
      MeshBvhNode& node = nodes_[nodeIndex];
      setBounds(node, bounds);
      node.offset = static_cast<std::uint32_t>(begin);
      node.count = static_cast<std::uint16_t>(count);
      node.axis = 0;
    };
    if (count == 1) return makeLeaf();

    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (double(centroids.upper[a]) - centroids.lower[a] >
          double(centroids.upper[axis]) - centroids.lower[axis])
        axis = a;

    std::size_t middle = begin;
    if (centroids.upper[axis] == centroids.lower[axis]) {
      // Every centroid at one point: no spatial split separates them.
      if (count <= static_cast<std::size_t>(MeshBvh::maxLeafSize)) return makeLeaf();
      middle = begin + count / 2;
    } else if (depth >= medianDepth) {
      middle = medianSplit(begin, end, axis);
    } else {
      // Binned SAH along the axis of largest centroid extent.
      Box binBounds[binCount];
      std::size_t binCounts[binCount] = {};
      const double lo = centroids.lower[axis];
      const double scale = binCount / (double(centroids.upper[axis]) - lo);
      auto binOf = [&](const Reference& r) {
        const int b = static_cast<int>((double(r.centroid[axis]) - lo) * scale);
        return std::clamp(b, 0, binCount - 1);
      };
      for (std::size_t i = begin; i < end; ++i) {
        const int b = binOf(refs_[i]);
        ++binCounts[b];
        binBounds[b].include(refs_[i].lower, refs_[i].upper);
      }
      // Sweep from both ends: cost of splitting after bin s.
      double belowArea[binCount - 1], aboveArea[binCount - 1];
      std::size_t belowCount[binCount - 1], aboveCount[binCount - 1];
      Box running;
      std::size_t runningCount = 0;
      for (int s = 0; s < binCount - 1; ++s) {
        running.include(binBounds[s]);
        runningCount += binCounts[s];
        belowArea[s] = running.halfArea();
        belowCount[s] = runningCount;
      }
      running = Box();
      runningCount = 0;
      for (int s = binCount - 1; s >= 1; --s) {
        running.include(binBounds[s]);
        runningCount += binCounts[s];
        aboveArea[s - 1] = running.halfArea();
        aboveCount[s - 1] = runningCount;
      }
      int bestSplit = -1;
      double bestCost = std::numeric_limits<double>::infinity();
      for (int s = 0; s < binCount - 1; ++s) {
        if (belowCount[s] == 0 || aboveCount[s] == 0) continue;
        const double cost = belowCount[s] * belowArea[s] + aboveCount[s] * aboveArea[s];
        if (cost < bestCost) {
          bestCost = cost;
          bestSplit = s;
        }
      }
      const double parentArea = bounds.halfArea();
      const double splitCost =
          parentArea > 0.0 ? traversalCost + bestCost / parentArea
                           : std::numeric_limits<double>::infinity();
      const double leafCost = static_cast<double>(count);
      if (count <= static_cast<std::size_t>(MeshBvh::maxLeafSize) && leafCost <= splitCost)
        return makeLeaf();
      if (bestSplit < 0) {
        middle = medianSplit(begin, end, axis);
      } else {
        middle = static_cast<std::size_t>(
            std::partition(refs_.begin() + begin, refs_.begin() + end,
                           [&](const Reference& r) { return binOf(r) <= bestSplit; }) -
            refs_.begin());
        if (middle == begin || middle == end) middle = medianSplit(begin, end, axis);
      }
    }

    build(begin, middle, depth + 1);
    const std::uint32_t second = static_cast<std::uint32_t>(nodes_.size());
    build(middle, end, depth + 1);
    MeshBvhNode& node = nodes_[nodeIndex];
    setBounds(node, bounds);
    node.offset = second;
    node.count = 0;
    node.axis = static_cast<std::uint8_t>(axis);
  }

 private:
  std::size_t medianSplit(std::size_t begin, std::size_t end, int axis) {
    const std::size_t middle = begin + (end - begin) / 2;
    std::nth_element(refs_.begin() + begin, refs_.begin() + middle, refs_.begin() + end,
                     [axis](const Reference& a, const Reference& b) {
                       return a.centroid[axis] < b.centroid[axis];
                     });
    return middle;
  }

  static void setBounds(MeshBvhNode& node, const Box& b) {
    for (int a = 0; a < 3; ++a) {
      node.lower[a] = b.lower[a];
      node.upper[a] = b.upper[a];
    }
  }

  std::vector<Reference>& refs_;
  std::vector<MeshBvhNode>& nodes_;
};

}  // namespace

MeshBvh::MeshBvh(const std::vector<MeshBvhPrimitive>& primitives, std::vector<std::uint32_t>& order) {
  order.clear();
  if (primitives.empty()) return;
  if (primitives.size() > std::numeric_limits<std::uint32_t>::max() / 2)
    throw std::length_error("MeshBvh: too many primitives");
  std::vector<Reference> refs(primitives.size());
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    Reference& r = refs[i];
    for (int a = 0; a < 3; ++a) {
      r.lower[a] = primitives[i].lower[a];
      r.upper[a] = primitives[i].upper[a];
      r.centroid[a] = 0.5f * r.lower[a] + 0.5f * r.upper[a];
    }
    r.index = static_cast<std::uint32_t>(i);
  }
  // A binary tree with leaves of at least one primitive has fewer than 2n nodes; SAH leaves
  // average a few primitives, so n nodes is a generous first reservation.
  nodes_.reserve(primitives.size());
  Builder(refs, nodes_).build(0, refs.size(), 0);
  nodes_.shrink_to_fit();
  order.resize(refs.size());
  for (std::size_t i = 0; i < refs.size(); ++i) order[i] = refs[i].index;
}

Bounds3 MeshBvh::bounds() const {
  Bounds3 b;
  if (nodes_.empty()) return b;
  const MeshBvhNode& root = nodes_[0];
  b.lower = Point3(root.lower[0], root.lower[1], root.lower[2]);
  b.upper = Point3(root.upper[0], root.upper[1], root.upper[2]);
  return b;
}

}  // namespace hillray
