#include "render/intersection.hpp"

#include "render/float_error.hpp"
#include "render/float_error_rows.hpp"
#include "render/lane_vectors.hpp"
#include "render/render_statistics.hpp"

#include <bit>
#include <cstdint>
#include <new>
#include <optional>
#include <type_traits>
#include <utility>

namespace hillray {

namespace {

bool sameBits(const Vec3& a, const Vec3& b) {
  return std::bit_cast<std::uint64_t>(a.x) == std::bit_cast<std::uint64_t>(b.x) &&
         std::bit_cast<std::uint64_t>(a.y) == std::bit_cast<std::uint64_t>(b.y) &&
         std::bit_cast<std::uint64_t>(a.z) == std::bit_cast<std::uint64_t>(b.z);
}

}  // namespace

// The nearest hit so far while the objects are tested. `hit` is left unset until an entry is
// found (a packet keeps 16 of these, and a camera ray finds about one hit: setting all of
// them up was 2 % of a render).
struct SceneIntersector::Nearest {
  Nearest() {}
  double t = infinity;
  const Entry* entry = nullptr;
  union {
    CsgHit hit;  // set when entry is; for a plain object: hit.object is the object, never flipped
  };
};
static_assert(std::is_trivially_copyable_v<CsgHit> && std::is_trivially_destructible_v<CsgHit>);

// The last world normal finish() worked out: the unit world direction of a shape's
// object-space normal under one transform (before a Boolean's flip). The hits of a packet
// meet one face of a cube or a plane again and again, whose object-space normal is then the
// same vector; as the result depends on nothing but the transform and the vector's bits,
// giving the remembered one changes no bit. Lives for one call (a packet), so no scene
// outlives what it remembers.
struct SceneIntersector::NormalMemo {
  const Transform* transform = nullptr;
  Vec3 objectNormal{0.0};
  Vec3 worldNormal{0.0};

  const Vec3& worldNormalOf(const Transform& worldFromObject, const Vec3& normal) {
    if (transform != &worldFromObject || !sameBits(objectNormal, normal)) {
      transform = &worldFromObject;
      objectNormal = normal;
      worldNormal = glm::normalize(worldFromObject.applyToNormal(normal));
    }
    return worldNormal;
  }
};

namespace {

// A packet's object-space rays, left unset rather than built 16 at a time: only the lanes a
// shape's test is for are set, and only they are read.
union UnsetRays {
  UnsetRays() {}
  Ray rays[SceneIntersector::packetCapacity];
};

// A packet's shape hits, left unset as the rays are.
union UnsetShapeHits {
  UnsetShapeHits() {}
  ShapeHit hits[SceneIntersector::packetCapacity];
};

bool opaque(const SceneObject& object) {
  if (object.material.transparency != 0.0) return false;
  for (const SceneObject& operand : object.operands)
    if (!opaque(operand)) return false;
  return true;
}

}  // namespace

SceneIntersector::SceneIntersector(const Scene& scene) {
  entries_.reserve(scene.objects.size());
  for (const SceneObject& object : scene.objects) {
    Entry entry{&object, Bounds3{}, -1, 0};
    if (object.isBoolean()) {
      entry.csg = int(csg_.size());
      csg_.emplace_back(object);
      entry.worldBounds = csg_.back().bounds();
      entry.statsKind = shapeKindId(*object.operation);
    } else {
      entry.worldBounds = conservativeWorldBounds(object.worldFromObject, object.shape->objectBounds());
      entry.statsKind = shapeKindId(object.shape->kind());
    }
    entries_.push_back(entry);
    allOpaque_ = allOpaque_ && opaque(object);
  }
  std::vector<Bounds3> boxes;
  boxes.reserve(entries_.size());
  for (const Entry& entry : entries_) boxes.push_back(entry.worldBounds);
  bvh_ = ObjectBvh(boxes);
}

bool SceneIntersector::testEntry(const Entry& entry, const Ray& ray, double tMax,
                                 Nearest& nearest) const {
  countIntersectionTest(entry.statsKind);
  if (entry.csg >= 0) {
    CsgHit hit;
    if (!csg_[std::size_t(entry.csg)].intersect(ray, tMax, hit)) return false;
    countIntersectionHit(entry.statsKind);
    nearest.t = hit.hit.t;
    nearest.entry = &entry;
    nearest.hit = hit;
    return true;
  }
  const Ray objectRay = entry.object->worldFromObject.applyInverseToRay(ray);
  ShapeHit hit;
  if (!entry.object->shape->intersect(objectRay, 0.0, tMax, hit)) return false;
  countIntersectionHit(entry.statsKind);
  nearest.t = hit.t;
  nearest.entry = &entry;
  nearest.hit = CsgHit{hit, entry.object, false};
  return true;
}

// finish's work after the world point (interaction.point and pointError): the rest of the hit.
template <typename Nearest, typename Memo>
__attribute__((always_inline)) inline void finishNormals(const Nearest& nearest, SurfaceInteraction& interaction,
                                                         Memo& normals) {
  const ShapeHit& hit = nearest.hit.hit;
  const SceneObject& object = *nearest.hit.object;
  const Transform& worldFromObject = object.worldFromObject;
  interaction.t = hit.t;
  const double orientation = nearest.hit.flipped ? -1.0 : 1.0;
  interaction.normal = orientation * normals.worldNormalOf(worldFromObject, hit.normal);
  // Every shape but a smooth mesh gives the same vector twice: transformed once (bit for bit
  // the same, so even a zero's sign is kept).
  interaction.geometricNormal =
      sameBits(hit.geometricNormal, hit.normal)
          ? interaction.normal
          : orientation * glm::normalize(worldFromObject.applyToNormal(hit.geometricNormal));
  interaction.object = &object;
}

// finish, for a function compiled for AVX: the world point's four-row arithmetic inlined
// (worldPointWithErrorFourRowsInline) instead of called once per hit, with its stack realigned
// for AVX. The same operations, so the same bits.
template <typename Nearest, typename Memo>
__attribute__((target("avx"), always_inline)) inline bool finishFourWide(const Nearest& nearest,
                                                                        SurfaceInteraction& interaction,
                                                                        Memo& normals) {
  if (nearest.entry == nullptr) return false;
  const Transform& worldFromObject = nearest.hit.object->worldFromObject;
  interaction.point = worldPointWithErrorFourRowsInline(worldFromObject.matrix(), worldFromObject.inverse(),
                                                        nearest.hit.hit.point, nearest.hit.hit.pointError,
                                                        interaction.pointError);
  finishNormals(nearest, interaction, normals);
  return true;
}

// finishFourWide for each of a packet's lanes below count, the lanes with a hit as bits:
// compiled for AVX (the target attribute enables AVX for this function alone, not FMA, so
// nothing is contracted: the same operations, the same bits). Only where the processor has AVX.
template <typename Nearest, typename Memo>
__attribute__((target("avx"))) std::uint32_t finishedFourWide(const Nearest* nearest, SurfaceInteraction* interactions,
                                                              int count, Memo& normals) {
  std::uint32_t found = 0;
  for (int i = 0; i < count; ++i)
    if (finishFourWide(nearest[i], interactions[i], normals)) found |= 1u << i;
  return found;
}

bool SceneIntersector::finish(const Nearest& nearest, SurfaceInteraction& interaction,
                              NormalMemo& normals) const {
  if (nearest.entry == nullptr) return false;
  const Transform& worldFromObject = nearest.hit.object->worldFromObject;
  // float_error.hpp's bounds, four rows at a time with AVX, two without
  // (render/float_error_rows.hpp: the same bits). Spawned rays go back into object space:
  // their offset must clear that rounding too (objectRoundTripError).
  interaction.point = worldPointWithError(worldFromObject.matrix(), worldFromObject.inverse(), nearest.hit.hit.point,
                                          nearest.hit.hit.pointError, interaction.pointError);
  finishNormals(nearest, interaction, normals);
  return true;
}

bool SceneIntersector::intersect(const Ray& ray, double tMax,
                                 SurfaceInteraction& interaction) const {
  Nearest nearest;
  nearest.t = tMax;
  // A shape writes its hit into one of two slots while the other keeps the nearest so far;
  // the nearest is copied into `nearest` once the walk is done. Copying it right after the
  // shape's test (as testEntry does) read the hit back while its stores, in other sizes, were
  // still in flight, which stalled (as intersectPacket's slots, for the same reason).
  // Left unset (written by the shape before they are read): setting them up was a sixth of
  // this function's samples on a mirror scene.
  union Slots {
    Slots() {}
    ShapeHit hits[2];
  } unsetSlots;
  ShapeHit* const slots = unsetSlots.hits;
  int freeSlot = 0;
  bool inSlot = false;  // nearest's hit is slots[freeSlot ^ 1], not yet in nearest.hit
  const RayBoxTest boxTest(ray);
  bvh_.traverse(boxTest, nearest.t, [&](std::uint32_t index, double& limit, bool boxMet) {
    const Entry& entry = entries_[index];
    // The node's box was met; the object's own box is a cheaper test than most shapes.
    if (!boxMet && !boxTest.meets(entry.worldBounds, 0.0, limit)) return false;
    if (entry.csg >= 0) {
      if (!testEntry(entry, ray, limit, nearest)) return false;
      inSlot = false;  // the Boolean's hit is the nearest now
    } else {
      // testEntry's test, its hit left in the slot.
      countIntersectionTest(entry.statsKind);
      const Ray objectRay = entry.object->worldFromObject.applyInverseToRay(ray);
      ShapeHit& slot = slots[freeSlot];
      if (!entry.object->shape->intersect(objectRay, 0.0, limit, slot)) return false;
      countIntersectionHit(entry.statsKind);
      nearest.t = slot.t;
      nearest.entry = &entry;
      nearest.hit.object = entry.object;
      nearest.hit.flipped = false;
      freeSlot ^= 1;
      inSlot = true;
    }
    limit = nearest.t;
    return true;
  });
  if (inSlot) nearest.hit.hit = slots[freeSlot ^ 1];
  NormalMemo normals;
  return finish(nearest, interaction, normals);
}

std::uint32_t SceneIntersector::lanesIntoObjectSpace(const Entry& entry, const RayPacketBoxTest& packet,
                                                   const WorldRayLanes& lanes, const double* limits,
                                                   std::uint32_t met, bool boxMet, Ray* objectRays,
                                                   const Transform::OriginImage* eyeImage) {
  // The packet's box test gives each lane its own test's answer (RayPacketBoxTest::meets).
  const std::uint32_t tested = boxMet ? met : packet.meets(entry.worldBounds, limits, met);
  for (std::uint32_t left = tested; left != 0; left &= left - 1) countIntersectionTest(entry.statsKind);
  const Transform& worldFromObject = entry.object->worldFromObject;
  if (eyeImage != nullptr)
    worldFromObject.applyInverseToLanes(lanes, tested, *eyeImage, objectRays);
  else
    worldFromObject.applyInverseToLanes(lanes, tested, objectRays);
  return tested;
}

std::uint32_t SceneIntersector::intersectPacket(std::span<const Ray> rays,
                                                std::span<SurfaceInteraction> interactions) const {
  const int count = int(rays.size());
  std::uint32_t found = 0;
  if (count == 0) return 0;
  const RayPacketBoxTest packet(rays.data(), count);
  if (count < 2 || !packet.sameSigns()) {
    for (int i = 0; i < count; ++i)
      if (intersect(rays[i], infinity, interactions[i])) found |= 1u << i;
    return found;
  }
  return intersectTogether(
      packet, WorldRayLanes(rays.data(), count), interactions, [&](int i) -> const Ray& { return rays[std::size_t(i)]; },
      [&](double* limits, std::uint32_t all, auto&& test) { bvh_.traversePacket(packet, limits, all, test); });
}

std::uint32_t SceneIntersector::intersectCameraPacket(const LaneVectors& eye, const LaneVectors& directions,
                                                      int count, std::span<SurfaceInteraction> interactions,
                                                      const CameraCandidates* candidates) const {
  if (count == 0) return 0;
  const bool listed = candidates != nullptr && candidates->usable;
  if (listed && candidates->count == 0) return 0;
  const auto rayOf = [&](int i) { return Ray{eye[i], directions[i]}; };
  const std::uint32_t all = count == 32 ? ~0u : (1u << count) - 1u;
  const RayPacketBoxTest packet(eye, directions, count, all);
  std::uint32_t found = 0;
  if (count < 2 || !packet.sameSigns()) {
    for (int i = 0; i < count; ++i)
      if (intersect(rayOf(i), infinity, interactions[std::size_t(i)])) found |= 1u << i;
    return found;
  }
  const WorldRayLanes lanes(eye[0], directions, count);
  if (!listed) {
    return intersectTogether(packet, lanes, interactions, rayOf, [&](double* limits, std::uint32_t rays, auto&& test) {
      bvh_.traversePacket(packet, limits, rays, test);
    });
  }
  return intersectTogether(packet, lanes, interactions, rayOf, [&](double*, std::uint32_t rays, auto&& test) {
    // Each object's own box is tested for every lane (boxMet false).
    for (int k = 0; k < candidates->count; ++k) test(candidates->entries[k], rays, false, &candidates->eyeImages[k]);
  });
}

void SceneIntersector::cameraCandidates(const RayRegionBoxTest& region, CameraCandidates& candidates) const {
  candidates.usable = false;
  candidates.count = 0;
  if (!region.bounded()) return;
  const auto add = [&](std::uint32_t index) {
    if (candidates.count == CameraCandidates::capacity) return false;
    const Entry& entry = entries_[index];
    // The eye's image in the object's space, once for the cell (a Boolean's operands take
    // the rays one by one: none needed).
    if (entry.csg < 0)
      candidates.eyeImages[candidates.count] = entry.object->worldFromObject.imageOfExactOrigin(region.origin());
    candidates.entries[candidates.count++] = index;
    return true;
  };
  // In the object BVH's own order (traverseRegion: the unbounded objects, then depth first,
  // the near child first by the rays' signs along the node's axis); an object alone in its
  // leaf has had its box tested with the leaf's.
  bool complete = true;
  bvh_.traverseRegion(region, [&](std::uint32_t index, bool boxMet) {
    if (!boxMet && !region.mayMeet(entries_[index].worldBounds)) return true;
    complete = add(index);
    return complete;
  });
  if (!complete) return;
  candidates.usable = true;
}

template <typename RayOf, typename Walk>
std::uint32_t SceneIntersector::intersectTogether(const RayPacketBoxTest& packet, const WorldRayLanes& lanes,
                                                  std::span<SurfaceInteraction> interactions, RayOf&& rayOf,
                                                  Walk&& walk) const {
  const int count = packet.count();
  std::uint32_t found = 0;
  Nearest nearest[packetCapacity];
  double limits[packetCapacity];
  for (int i = 0; i < packetCapacity; ++i) limits[i] = infinity;
  const std::uint32_t all = count == 32 ? ~0u : (1u << count) - 1u;
  UnsetRays unsetRays;
  Ray* const objectRays = unsetRays.rays;
  // Left unset too: a lane's slot is written by the shape before it is read (setting up the
  // 16 slots was a memset of 1.6 KB a packet, 0.6 % of the held-out trace).
  UnsetShapeHits unsetHits;
  ShapeHit* const shapeHits = unsetHits.hits;
  // The lanes whose nearest hit so far is still in shapeHits (nearest[i].hit.hit not yet
  // copied from it): copied before the slots are next written, or at the end.
  // Copying right after the shape's test read the hit back while its stores were in flight,
  // which stalled (a fifth of a packet's walk).
  std::uint32_t inSlot = 0;
  const auto takeFromSlots = [&](std::uint32_t which) {
    for (std::uint32_t left = which & inSlot; left != 0; left &= left - 1) {
      const int i = std::countr_zero(left);
      nearest[i].hit.hit = shapeHits[i];
    }
    inSlot &= ~which;
  };
  // eyeImage: from a candidate list, the shared origin's image in the object's space.
  walk(limits, all, [&](std::uint32_t index, std::uint32_t met, bool boxMet,
                        const Transform::OriginImage* eyeImage = nullptr) {
    const Entry& entry = entries_[index];
    if (entry.csg >= 0) {
      for (std::uint32_t left = met; left != 0; left &= left - 1) {
        const int i = std::countr_zero(left);
        // As intersect's test, ray by ray.
        if (!boxMet && !packet.lane(i).meets(entry.worldBounds, 0.0, limits[i])) continue;
        if (testEntry(entry, rayOf(i), limits[i], nearest[i])) {
          limits[i] = nearest[i].t;
          inSlot &= ~(1u << i);  // the Boolean's hit is the nearest now
        }
      }
      return;
    }
    // A shape: the rays intersect's test would test, into object space as testEntry makes
    // them, through the shape's packet entry (a mesh's through Embree's packets), each hit
    // kept as testEntry keeps it.
    const std::uint32_t tested =
        lanesIntoObjectSpace(entry, packet, lanes, limits, met, boxMet, objectRays, eyeImage);
    if (tested == 0) return;
    takeFromSlots(all);  // the shape may write any lane's slot (Shape::intersectPacket)
    const std::uint32_t hit = entry.object->shape->intersectPacket(
        std::span<const Ray>(objectRays, std::size_t(count)), 0.0,
        std::span<const double>(limits, std::size_t(count)), tested,
        std::span<ShapeHit>(shapeHits, std::size_t(count)));
    for (std::uint32_t left = hit; left != 0; left &= left - 1) {
      const int i = std::countr_zero(left);
      countIntersectionHit(entry.statsKind);
      nearest[i].t = shapeHits[i].t;
      nearest[i].entry = &entry;
      nearest[i].hit.object = entry.object;
      nearest[i].hit.flipped = false;
      limits[i] = nearest[i].t;
    }
    inSlot |= hit;
  });
  takeFromSlots(all);
  NormalMemo normals;
  if (processorHasAvx()) return finishedFourWide(nearest, interactions.data(), count, normals);
  for (int i = 0; i < count; ++i)
    if (finish(nearest[i], interactions[std::size_t(i)], normals)) found |= 1u << i;
  return found;
}

bool SceneIntersector::blocks(const Entry& entry, const Ray& ray, const RayBoxTest& boxTest,
                              double limit, bool boxMet) const {
  if (!boxMet && !boxTest.meets(entry.worldBounds, 0.0, limit)) return false;
  return blocksInside(entry, ray, limit);
}

bool SceneIntersector::blocksInside(const Entry& entry, const Ray& ray, double limit) const {
  if (entry.csg >= 0) {
    Nearest nearest;
    return testEntry(entry, ray, limit, nearest);
  }
  countIntersectionTest(entry.statsKind);
  const Ray objectRay = entry.object->worldFromObject.applyInverseToRay(ray);
  if (!entry.object->shape->occludes(objectRay, 0.0, limit)) return false;
  countIntersectionHit(entry.statsKind);
  return true;
}

bool SceneIntersector::occluded(const Ray& ray, const RayBoxTest& boxTest, double tMax) const {
  return bvh_.any(boxTest, tMax, [&](std::uint32_t index, double limit, bool boxMet) {
    return blocks(entries_[index], ray, boxTest, limit, boxMet);
  });
}

bool SceneIntersector::occluded(const Ray& ray, double tMax) const {
  return occluded(ray, RayBoxTest(ray), tMax);
}

template <typename RayOf, typename WorldLanes>
std::uint32_t SceneIntersector::occludedTogether(const RayPacketBoxTest& packet, const double* limits,
                                                 std::uint32_t rays, RayOf&& rayOf, WorldLanes&& worldLanes) const {
  const int count = packet.count();
  UnsetRays unsetRays;
  Ray* const objectRays = unsetRays.rays;
  // The world rays by coordinate, made when a first shape is met (a packet blocked by a
  // Boolean alone needs none). Left unset until then in a union of its own: a std::optional of
  // it was zeroed whole by GCC on every call (a 1600-byte memset, 1 % of the held-out scene's
  // samples).
  union UnsetWorldLanes {
    UnsetWorldLanes() {}
    WorldRayLanes lanes;
  } unsetLanes;
  static_assert(std::is_trivially_destructible_v<WorldRayLanes>);
  const WorldRayLanes* lanes = nullptr;
  return bvh_.anyPacket(packet, limits, rays, [&](std::uint32_t index, std::uint32_t met, bool boxMet) {
    const Entry& entry = entries_[index];
    std::uint32_t stopped = 0;
    if (entry.csg >= 0) {
      for (std::uint32_t left = met; left != 0; left &= left - 1) {
        const int i = std::countr_zero(left);
        // As occluded's test, ray by ray (the ray's own box test only where the leaf's box is
        // not the object's).
        if (!boxMet && !packet.lane(i).meets(entry.worldBounds, 0.0, limits[i])) continue;
        if (blocksInside(entry, rayOf(i), limits[i])) stopped |= 1u << i;
      }
      return stopped;
    }
    // The rays blocksInside would test, into object space as it makes them, counted as it
    // counts them.
    if (lanes == nullptr) lanes = worldLanes(&unsetLanes.lanes);
    const std::uint32_t tested = lanesIntoObjectSpace(entry, packet, *lanes, limits, met, boxMet, objectRays);
    if (tested == 0) return stopped;
    // Through the shape's packet entry (Shape::occludesPacket): a mesh's traces them as
    // Embree's packets, the cube's and the sphere's four to an AVX register, any other's loops
    // over occludes(); bit i is occludes(objectRays[i], 0, limits[i]) in each.
    stopped = entry.object->shape->occludesPacket(std::span<const Ray>(objectRays, std::size_t(count)), 0.0,
                                                  std::span<const double>(limits, std::size_t(count)), tested);
    for (std::uint32_t left = stopped; left != 0; left &= left - 1) countIntersectionHit(entry.statsKind);
    return stopped;
  });
}

std::uint32_t SceneIntersector::occludedPacket(std::span<const Ray> rays,
                                               std::span<const double> tMax) const {
  const int count = int(rays.size());
  std::uint32_t blocked = 0;
  if (count == 0) return 0;
  const RayPacketBoxTest packet(rays.data(), count);
  if (count < 2 || !packet.sameSigns()) {
    for (int i = 0; i < count; ++i)
      if (occluded(rays[i], packet.lane(i), tMax[i])) blocked |= 1u << i;
    return blocked;
  }
  double limits[packetCapacity];
  for (int i = 0; i < packetCapacity; ++i) limits[i] = tMax[i < count ? i : 0];
  const std::uint32_t all = count == 32 ? ~0u : (1u << count) - 1u;
  return occludedTogether(
      packet, limits, all, [&](int i) -> const Ray& { return rays[std::size_t(i)]; },
      [&](WorldRayLanes* at) { return new (at) WorldRayLanes(rays.data(), count); });
}

std::uint32_t SceneIntersector::occludedLanes(const LaneVectors& origins, const LaneVectors& directions, int count,
                                              std::uint32_t rays, double tMax) const {
  if (rays == 0) return 0;
  const auto rayOf = [&](int i) { return Ray{origins[i], directions[i]}; };
  if (!Transform::fourWide()) {
    // WorldRayLanes from lanes needs AVX's arithmetic (transform.hpp): the rays packed.
    Ray packed[packetCapacity];
    double limits[packetCapacity];
    int from[packetCapacity];
    int packedCount = 0;
    for (std::uint32_t left = rays; left != 0; left &= left - 1) {
      from[packedCount] = std::countr_zero(left);
      limits[packedCount] = tMax;
      packed[packedCount] = rayOf(from[packedCount]);
      ++packedCount;
    }
    const std::uint32_t blocked =
        occludedPacket(std::span<const Ray>(packed, std::size_t(packedCount)),
                       std::span<const double>(limits, std::size_t(packedCount)));
    std::uint32_t answer = 0;
    for (int f = 0; f < packedCount; ++f)
      if (((blocked >> f) & 1u) != 0) answer |= 1u << from[f];
    return answer;
  }
  const RayPacketBoxTest packet(origins, directions, count, rays);
  if ((rays & (rays - 1)) == 0 || !packet.sameSigns()) {  // one ray, or signs that part
    std::uint32_t blocked = 0;
    for (std::uint32_t left = rays; left != 0; left &= left - 1) {
      const int i = std::countr_zero(left);
      if (occluded(rayOf(i), packet.lane(i), tMax)) blocked |= 1u << i;
    }
    return blocked;
  }
  double limits[packetCapacity];
  for (double& limit : limits) limit = tMax;
  return occludedTogether(packet, limits, rays, rayOf, [&](WorldRayLanes* at) {
    return new (at) WorldRayLanes(origins, directions, count);
  });
}

bool SceneIntersector::intersectEveryObject(const Ray& ray, double tMax,
                                            SurfaceInteraction& interaction) const {
  Nearest nearest;
  nearest.t = tMax;
  for (const Entry& entry : entries_) testEntry(entry, ray, nearest.t, nearest);
  NormalMemo normals;
  return finish(nearest, interaction, normals);
}

}  // namespace hillray
