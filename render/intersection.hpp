#pragma once
// Finding the nearest surface a world-space ray meets among the scene's objects.

#include "render/accel/object_bvh.hpp"
#include "render/accel/ray_region.hpp"
#include "render/csg.hpp"
#include "render/float_error.hpp"
#include "render/render_statistics.hpp"
#include "render/scene.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace hillray {

struct LaneVectors;  // render/lane_vectors.hpp

// A world-space hit, ready for shading.
struct SurfaceInteraction {
  double t = infinity;
  Point3 point{0.0};
  Vec3 pointError{0.0};  // bound on the rounding error of each coordinate of `point`
  Vec3 normal{0.0};      // unit, outward (not yet turned towards the ray): the shading normal
  // Unit, outward: the normal of the surface actually hit (a smooth mesh's `normal` is
  // interpolated, this one is its triangle's). Rays are spawned along it.
  Vec3 geometricNormal{0.0};
  // The object whose surface was hit: for a Boolean, the leaf operand (its material is the
  // one to shade with); `normal` is then the Boolean's outward normal (a subtracted
  // operand's surface has its own normal flipped).
  const SceneObject* object = nullptr;
};

// The nearest hit among the scene's objects, through a BVH over their world boxes
// (render/accel/object_bvh.hpp); Booleans are intersected as solids (render/csg.hpp). Refers to the
// scene, which must outlive it.
class SceneIntersector {
 public:
  explicit SceneIntersector(const Scene& scene);

  // The nearest hit with 0 < t < tMax.
  bool intersect(const Ray& ray, double tMax, SurfaceInteraction& interaction) const;

  // The nearest hits of a packet of rays (camera rays of neighbouring pixels), at most
  // packetCapacity: interactions[i] (and bit i of the answer) is, bit for bit, what
  // intersect(rays[i], infinity, interactions[i]) gives (and returns), the statistics
  // counted the same. Rays whose direction signs agree (RayPacketBoxTest) share one walk of
  // the BVH, its box tests two rays at a time; otherwise each is traced alone.
  static constexpr int packetCapacity = RayPacketBoxTest::capacity;
  static_assert(WorldRayLanes::capacity == packetCapacity);
  std::uint32_t intersectPacket(std::span<const Ray> rays,
                                std::span<SurfaceInteraction> interactions) const;

  // The objects a region of camera rays may meet (the rays of a tile, from one eye:
  // render/accel/ray_region.hpp), in the order the BVH's walk meets them for the region's
  // direction signs, decided once for the region: the unbounded ones, then the tree's leaves
  // front to back, those whose box (or a box above it) no ray of the region can meet left out.
  // `usable` is false where the region is not bounded or more than `capacity` objects remain;
  // the packets then walk the BVH. With each object (but a Boolean), the image of the
  // region's origin (the eye) in its space (Transform::imageOfExactOrigin), which every camera
  // packet of the region would otherwise work out again for each object it meets.
  struct CameraCandidates {
    static constexpr int capacity = 32;
    bool usable = false;
    int count = 0;
    std::uint32_t entries[capacity];
    Transform::OriginImage eyeImages[capacity];
  };
  void cameraCandidates(const RayRegionBoxTest& region, CameraCandidates& candidates) const;

  // intersectPacket for a packet of camera rays laid out by coordinate, as the camera writes
  // them (PerspectiveCamera::directionsThrough): ray i runs from the eye along directions[i]
  // and carries no error, for i below count (at most packetCapacity, interactions.size());
  // `eye` holds the eye in every lane and the lanes of both below filledLanes(count) must be
  // set. interactions[i] and bit i of the answer are what intersect(Ray{eye[i],
  // directions[i]}, infinity, interactions[i]) gives, bit for bit, the statistics counted the
  // same. The lanes go straight into the packet's box tests and its trip into object space; a
  // Ray is made only for a lane that a Boolean or a lone walk is given.
  //
  // With `candidates` (non-null), made for a region that holds every ray (its origin the eye,
  // each direction within its ranges), the objects are tested from the list instead of the
  // BVH's walk: each ray against exactly the objects, in the same order and with the same
  // limits, that the walk would test it against. The list keeps the walk's order, and a ray
  // that meets an object's box below its limit meets every box above it in the tree below the
  // (no lower) limit it had when the walk reached that box (the box test is monotone in the
  // planes and in tMax), so the interior nodes decide nothing the object's own box does not.
  // An empty list answers at once: no ray of the region meets anything. A list that is not
  // usable: the BVH's walk, as without one.
  std::uint32_t intersectCameraPacket(const LaneVectors& eye, const LaneVectors& directions, int count,
                                      std::span<SurfaceInteraction> interactions,
                                      const CameraCandidates* candidates) const;

  // Whether any surface lies at 0 < t < tMax (a shadow feeler in a scene of opaque objects:
  // any blocker will do, the nearest is not needed). Counted in the render statistics as
  // intersect() is.
  bool occluded(const Ray& ray, double tMax) const;

  // The packet form of occluded (shadow feelers of neighbouring camera hits towards one
  // light), at most packetCapacity rays: bit i of the answer is occluded(rays[i], tMax[i]),
  // the statistics counted the same. Rays whose direction signs agree share one walk of the
  // BVH (ObjectBvh::anyPacket), each leaving it at its first blocker; otherwise each is
  // traced alone.
  std::uint32_t occludedPacket(std::span<const Ray> rays, std::span<const double> tMax) const;

  // occludedPacket for rays laid out by coordinate that carry no error (a packet's shadow
  // feelers towards one light as its shading makes them, render/shading_lanes.hpp): lane i is
  // the ray from origins[i] along directions[i], for i below count (at most packetCapacity);
  // the lanes of `rays` must be set, and where the processor has AVX all those below
  // filledLanes(count) (to any values: they are read, not asked about). Bit i of the answer,
  // for the lanes of `rays` alone, is occluded(Ray{origins[i], directions[i]}, tMax), the
  // statistics counted the same. Where the processor has AVX the lanes go straight into the
  // packet's box tests and its rays' trip into object space (a Ray is made only for a lane a
  // Boolean or a lone walk is given); otherwise the rays of `rays` are packed into an array
  // for occludedPacket.
  std::uint32_t occludedLanes(const LaneVectors& origins, const LaneVectors& directions, int count,
                              std::uint32_t rays, double tMax) const;

  // Whether every material in the scene (Boolean operands' included) has transparency 0, so
  // a feeler's first blocker stops it whichever it is.
  bool allOpaque() const { return allOpaque_; }

  // The same by testing every object in turn, no bounds, no BVH: the reference for tests.
  bool intersectEveryObject(const Ray& ray, double tMax, SurfaceInteraction& interaction) const;

  const ObjectBvh& bvh() const { return bvh_; }

 private:
  struct Entry {
    const SceneObject* object;
    Bounds3 worldBounds;  // conservative (csg.hpp's conservativeWorldBounds)
    int csg = -1;         // a Boolean: its index into csg_
    ShapeKindId statsKind = 0;  // render statistics: the shape's kind, or the Boolean's
  };
  struct Nearest;
  struct NormalMemo;
  bool testEntry(const Entry& entry, const Ray& ray, double tMax, Nearest& nearest) const;
  // The lanes of `met` whose ray meets the entry's world box below its limit (all of them when
  // the leaf's box is the entry's own, `boxMet`), each counted as a test and taken into the
  // object's space in objectRays[i] (the other lanes' slots left as they are), several lanes
  // at a time (Transform::applyInverseToLanes): the rays a shape's packet entry is given.
  // eyeImage: the lanes' shared origin's image in the object's space (camera packets tested from
  // a candidate list), or null.
  static std::uint32_t lanesIntoObjectSpace(const Entry& entry, const RayPacketBoxTest& packet,
                                            const WorldRayLanes& lanes, const double* limits,
                                            std::uint32_t met, bool boxMet, Ray* objectRays,
                                            const Transform::OriginImage* eyeImage = nullptr);
  // Whether the entry has a surface at 0 < t < limit along the ray (boxMet: the ray is known
  // to meet its box).
  bool blocks(const Entry& entry, const Ray& ray, const RayBoxTest& boxTest, double limit,
              bool boxMet) const;
  // The same once the ray is known to meet the entry's box.
  bool blocksInside(const Entry& entry, const Ray& ray, double limit) const;
  bool occluded(const Ray& ray, const RayBoxTest& boxTest, double tMax) const;
  // occludedPacket's walk for the lanes of `rays`, whose signs agree (packet.sameSigns()):
  // rayOf(i) is lane i's ray, worldLanes(at) makes the lanes' WorldRayLanes at `at` (when a
  // first shape is met).
  template <typename RayOf, typename WorldLanes>
  std::uint32_t occludedTogether(const RayPacketBoxTest& packet, const double* limits, std::uint32_t rays,
                                 RayOf&& rayOf, WorldLanes&& worldLanes) const;
  bool finish(const Nearest& nearest, SurfaceInteraction& interaction, NormalMemo& normals) const;
  // The walk of intersectPacket and intersectCameraPacket for a packet of at least two rays
  // whose signs agree (packet.sameSigns()), its lanes `lanes`: the objects met through
  // walk(limits, all, test) (the BVH's traversePacket, or a candidate list); rayOf(i) is lane
  // i's ray, for a Boolean.
  template <typename RayOf, typename Walk>
  std::uint32_t intersectTogether(const RayPacketBoxTest& packet, const WorldRayLanes& lanes,
                                  std::span<SurfaceInteraction> interactions, RayOf&& rayOf, Walk&& walk) const;

  std::vector<Entry> entries_;
  std::vector<CsgTree> csg_;
  ObjectBvh bvh_;
  bool allOpaque_ = true;
};

// A ray leaving a surface point towards `direction`, its origin moved off the surface along
// the geometric normal by the point's own error bound (render/float_error.hpp) rather than by
// a fixed epsilon. (Not the shading normal: it is not the surface's, and may even point to the
// other side of it.) Inline: a shadow feeler is made and then copied into its packet, and a
// call's result read back through memory stalled that copy.
inline Ray spawnRay(const SurfaceInteraction& from, const Vec3& direction) {
  return Ray{offsetRayOrigin(from.point, from.pointError, from.geometricNormal, direction),
             direction};
}

}  // namespace hillray
