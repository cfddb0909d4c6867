#pragma once
// The object level: a BVH over a scene's objects' world boxes (bvh_builder.hpp) and a
// front-to-back traversal with the one ray-box test (ray_box.hpp).
//
// Unbounded objects (a plane: any box coordinate infinite) are not put in the tree, where one
// infinite box would make every box above it infinite and its SAH meaningless; they are kept
// in a list the traversal tests always, first. Objects with empty boxes (a Boolean that keeps
// nothing) are in neither: no ray can meet them.

#include "render/accel/bvh_builder.hpp"
#include "render/accel/ray_box.hpp"
#include "render/geometry.hpp"

#include <cstdint>
#include <vector>

namespace hillray {

class ObjectBvh {
 public:
  ObjectBvh() = default;
  explicit ObjectBvh(const std::vector<Bounds3>& boxes);

  // Calls test(index, tMax, boxMet) for every primitive whose box the ray may meet in
  // [0, tMax], the unbounded ones first, then the tree front to back; test returns true when
  // it found a hit nearer than tMax, having lowered tMax to it. Returns whether any test did.
  // boxMet says the ray is already known to meet the primitive's own box in [0, tMax]: it
  // is the only one in its leaf, whose box is then exactly its box, tested with this tMax.
  template <typename Test>
  bool traverse(const RayBoxTest& ray, double& tMax, Test&& test) const {
    bool found = false;
    walk(ray, tMax, [&](std::uint32_t index, double& limit, bool boxMet) {
      if (test(index, limit, boxMet)) found = true;
      return true;
    });
    return found;
  }

  // Whether test(index, tMax, boxMet) is true for some primitive whose box the ray may meet
  // in [0, tMax]; stops at the first.
  template <typename Test>
  bool any(const RayBoxTest& ray, double tMax, Test&& test) const {
    bool found = false;
    walk(ray, tMax, [&](std::uint32_t index, double& limit, bool boxMet) {
      found = test(index, limit, boxMet);
      return !found;
    });
    return found;
  }

  // The packet form of traverse: calls test(index, rays, boxMet) for each primitive whose box
  // some ray of `rays` (a bit mask, bit i: ray i) may meet within its tMax[i]; test tests
  // those rays, lowering each one's tMax[i] to a hit it finds. Each ray sees exactly the
  // calls, in the same order and with the same tMax, that traverse would make for it alone:
  // a node is tested for a ray only when its parent was met by that ray, with the ray's tMax
  // when the node is reached, and the children are visited in the one order the rays' common
  // direction signs give (RayPacketBoxTest).
  template <typename Test>
  void traversePacket(const RayPacketBoxTest& packet, double* tMax, std::uint32_t rays,
                      Test&& test) const;

  // The packet form of any: test(index, rays, boxMet) tests the rays of `rays` against the
  // primitive and returns those it blocks, which take no further part; returns every ray
  // some test blocked. Each ray sees exactly the calls, in the same order, that any would make
  // for it alone, up to and including the one that blocks it (as traversePacket).
  //
  // In a tree of at most flatListLimit primitives the nodes are not walked: the primitives'
  // own boxes are tested in the order the walk would meet them for the packet's signs
  // (flatOrder_, made once per sign octant), and test is called with boxMet true for the rays
  // that meet a box. The same calls with the same rays: a ray meets a box only if it meets
  // every box that holds it (the box test is monotone in the planes, ray_box.hpp), so the
  // nodes above a primitive let through every ray that meets the primitive's own box, and a
  // feeler's limit does not change on the way. A packet of feelers in a small scene meets
  // nothing on most of its walk: 7.2 node tests and 0.32 primitives a packet on the held-out
  // scene's 9 nodes and 5 objects, where the flat order tests at most 5 boxes.
  template <typename Test>
  std::uint32_t anyPacket(const RayPacketBoxTest& packet, const double* tMax, std::uint32_t rays,
                          Test&& test) const;

  // The region form (a region of rays, as RayRegionBoxTest: region.mayMeet(box), whether some
  // ray of it may meet the box; region.negative(axis), the sign its rays share on the axis):
  // calls visit(index, boxMet) for each primitive whose leaf the region may meet, in the order
  // traverse would for each of its rays (the unbounded ones first, then depth first, the near
  // child first by those signs); boxMet as for traverse. visit returns false to end the walk.
  template <typename Region, typename Visit>
  void traverseRegion(const Region& region, Visit&& visit) const {
    walkNodes([&](const Bounds3& box) { return region.mayMeet(box); },
              [&](int axis) { return region.negative(axis); }, visit);
  }

  const std::vector<BvhNode>& nodes() const { return bvh_.nodes; }
  const std::vector<std::uint32_t>& order() const { return bvh_.order; }
  const std::vector<std::uint32_t>& unbounded() const { return unbounded_; }
  int depth() const { return bvh_.depth; }

  static constexpr int maxDepth = BvhBuildParameters::maxDepth;
  // The most bounded primitives for which anyPacket tests their boxes in order instead of
  // walking the tree (a tree of n primitives has up to 2n - 1 nodes; a walk saves box tests
  // only where it passes by whole subtrees, which a tree this small barely has).
  static constexpr int flatListLimit = 8;

 private:
  // visit(index, tMax, boxMet) for each candidate in order; it returns false to end the walk.
  template <typename Visit>
  void walk(const RayBoxTest& ray, double& tMax, Visit&& visit) const {
    walkNodes([&](const Bounds3& box) { return ray.meets(box, 0.0, tMax); },
              [&](int axis) { return ray.negative(axis); },
              [&](std::uint32_t index, bool boxMet) { return visit(index, tMax, boxMet); });
  }

  // The one depth-first walk of walk and traverseRegion: visit(index, boxMet) for the
  // unbounded primitives, then for those of each leaf `meets` accepts, children visited
  // near first by `negative(axis)`; visit returns false to end the walk.
  template <typename Meets, typename Negative, typename Visit>
  void walkNodes(Meets&& meets, Negative&& negative, Visit&& visit) const;

  Bvh bvh_;
  std::vector<std::uint32_t> unbounded_;  // primitive indices tested always
  // Where the tree holds at most flatListLimit primitives (else empty): for each sign octant
  // (bit a set: the rays run towards -infinity along axis a), the bounded primitives in the
  // order the walk meets them, each with its box.
  struct FlatEntry {
    std::uint32_t index;
    Bounds3 box;
  };
  std::vector<FlatEntry> flatOrder_[8];
};

template <typename Meets, typename Negative, typename Visit>
void ObjectBvh::walkNodes(Meets&& meets, Negative&& negative, Visit&& visit) const {
  for (std::uint32_t index : unbounded_) {
    if (!visit(index, false)) return;
  }
  const std::vector<BvhNode>& nodes = bvh_.nodes;
  if (nodes.empty()) return;
  std::uint32_t stack[maxDepth + 1];
  int top = 0;
  std::uint32_t current = 0;
  for (;;) {
    const BvhNode& node = nodes[current];
    if (meets(node.bounds)) {
      if (node.count > 0) {
        const bool single = node.count == 1;
        for (std::uint32_t i = node.offset; i < node.offset + node.count; ++i) {
          if (!visit(bvh_.order[i], single)) return;
        }
      } else if (negative(node.axis)) {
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
}

template <typename Test>
void ObjectBvh::traversePacket(const RayPacketBoxTest& packet, double* tMax, std::uint32_t rays,
                               Test&& test) const {
  for (std::uint32_t index : unbounded_) test(index, rays, false);
  const std::vector<BvhNode>& nodes = bvh_.nodes;
  if (nodes.empty()) return;
  struct Pending {
    std::uint32_t node;
    std::uint32_t rays;  // those that met its parent
  };
  Pending stack[maxDepth + 1];
  int top = 0;
  Pending current{0, rays};
  for (;;) {
    const BvhNode& node = nodes[current.node];
    const std::uint32_t met = packet.meets(node.bounds, tMax, current.rays);
    if (met != 0) {
      if (node.count > 0) {
        const bool single = node.count == 1;
        for (std::uint32_t i = node.offset; i < node.offset + node.count; ++i) {
          test(bvh_.order[i], met, single);
        }
      } else if (packet.negative(node.axis)) {
        stack[top++] = Pending{current.node + 1, met};
        current = Pending{node.offset, met};
        continue;
      } else {
        stack[top++] = Pending{node.offset, met};
        current = Pending{current.node + 1, met};
        continue;
      }
    }
    if (top == 0) break;
    current = stack[--top];
  }
}

template <typename Test>
std::uint32_t ObjectBvh::anyPacket(const RayPacketBoxTest& packet, const double* tMax,
                                   std::uint32_t rays, Test&& test) const {
  std::uint32_t active = rays;  // not blocked yet
  for (std::uint32_t index : unbounded_) {
    if (active == 0) return rays;
    active &= ~test(index, active, false);
  }
  const std::vector<BvhNode>& nodes = bvh_.nodes;
  if (nodes.empty() || active == 0) return rays & ~active;
  const std::vector<FlatEntry>& flat =
      flatOrder_[(packet.negative(0) ? 1 : 0) | (packet.negative(1) ? 2 : 0) | (packet.negative(2) ? 4 : 0)];
  if (!flat.empty()) {
    for (const FlatEntry& entry : flat) {
      const std::uint32_t met = packet.meets(entry.box, tMax, active);
      if (met != 0) active &= ~test(entry.index, met, true);
      if (active == 0) break;
    }
    return rays & ~active;
  }
  struct Pending {
    std::uint32_t node;
    std::uint32_t rays;  // those that met its parent
  };
  Pending stack[maxDepth + 1];
  int top = 0;
  Pending current{0, active};
  for (;;) {
    const std::uint32_t live = current.rays & active;
    const BvhNode& node = nodes[current.node];
    const std::uint32_t met = live != 0 ? packet.meets(node.bounds, tMax, live) : 0;
    if (met != 0) {
      if (node.count > 0) {
        const bool single = node.count == 1;
        std::uint32_t left = met;
        for (std::uint32_t i = node.offset; i < node.offset + node.count && left != 0; ++i) {
          left &= ~test(bvh_.order[i], left, single);
        }
        active &= ~(met & ~left);
        if (active == 0) break;
      } else if (packet.negative(node.axis)) {
        stack[top++] = Pending{current.node + 1, met};
        current = Pending{node.offset, met};
        continue;
      } else {
        stack[top++] = Pending{node.offset, met};
        current = Pending{current.node + 1, met};
        continue;
      }
    }
    if (top == 0) break;
    current = stack[--top];
  }
  return rays & ~active;
}

}  // namespace hillray
