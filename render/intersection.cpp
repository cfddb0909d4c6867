#include "render/intersection.hpp"

#include "render/float_error.hpp"
#include "render/render_statistics.hpp"

#include <bit>
#include <cstdint>
#include <utility>

namespace hillray {

// The nearest hit so far while the objects are tested.
struct SceneIntersector::Nearest {
  double t = infinity;
  const Entry* entry = nullptr;
  CsgHit hit;  // for a plain object: hit.object is the object, never flipped
};

namespace {

bool sameBits(const Vec3& a, const Vec3& b) {
  return std::bit_cast<std::uint64_t>(a.x) == std::bit_cast<std::uint64_t>(b.x) &&
         std::bit_cast<std::uint64_t>(a.y) == std::bit_cast<std::uint64_t>(b.y) &&
         std::bit_cast<std::uint64_t>(a.z) == std::bit_cast<std::uint64_t>(b.z);
}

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

bool SceneIntersector::finish(const Nearest& nearest, SurfaceInteraction& interaction) const {
  if (nearest.entry == nullptr) return false;
  const ShapeHit& hit = nearest.hit.hit;
  const SceneObject& object = *nearest.hit.object;
  const Transform& worldFromObject = object.worldFromObject;
  interaction.t = hit.t;
  interaction.point = transformPointWithError(worldFromObject.matrix(), hit.point, hit.pointError,
                                              interaction.pointError);
  // Spawned rays go back into object space: their offset must clear that rounding too.
  interaction.pointError += objectRoundTripError(worldFromObject.matrix(), worldFromObject.inverse(),
                                                 interaction.point, hit.point);
  const double orientation = nearest.hit.flipped ? -1.0 : 1.0;
  interaction.normal = orientation * glm::normalize(worldFromObject.applyToNormal(hit.normal));
  // Every shape but a smooth mesh gives the same vector twice: transformed once (bit for bit
  // the same, so even a zero's sign is kept).
  interaction.geometricNormal =
      sameBits(hit.geometricNormal, hit.normal)
          ? interaction.normal
          : orientation * glm::normalize(worldFromObject.applyToNormal(hit.geometricNormal));
  interaction.object = &object;
  return true;
}

bool SceneIntersector::intersect(const Ray& ray, double tMax,
                                 SurfaceInteraction& interaction) const {
  Nearest nearest;
  nearest.t = tMax;
  const RayBoxTest boxTest(ray);
  bvh_.traverse(boxTest, nearest.t, [&](std::uint32_t index, double& limit, bool boxMet) {
    const Entry& entry = entries_[index];
    // The node's box was met; the object's own box is a cheaper test than most shapes.
    if (!boxMet && !boxTest.meets(entry.worldBounds, 0.0, limit)) return false;
    if (!testEntry(entry, ray, limit, nearest)) return false;
    limit = nearest.t;
    return true;
  });
  return finish(nearest, interaction);
}

std::uint32_t SceneIntersector::intersectPacket(std::span<const Ray> rays,
                                                std::span<SurfaceInteraction> interactions) const {
  const int count = int(rays.size());
  std::uint32_t found = 0;
  RayBoxTest boxTests[packetCapacity];
  for (int i = 0; i < count; ++i) boxTests[i] = RayBoxTest(rays[i]);
  if (count < 2 || !RayPacketBoxTest::sameSigns(boxTests, count)) {
    for (int i = 0; i < count; ++i)
      if (intersect(rays[i], infinity, interactions[i])) found |= 1u << i;
    return found;
  }
  const RayPacketBoxTest packet(boxTests, count);
  Nearest nearest[packetCapacity];
  double limits[packetCapacity];
  for (int i = 0; i < packetCapacity; ++i) limits[i] = infinity;
  const std::uint32_t all = count == 32 ? ~0u : (1u << count) - 1u;
  Ray objectRays[packetCapacity];
  ShapeHit shapeHits[packetCapacity];
  bvh_.traversePacket(packet, limits, all, [&](std::uint32_t index, std::uint32_t met, bool boxMet) {
    const Entry& entry = entries_[index];
    if (entry.csg >= 0) {
      for (std::uint32_t left = met; left != 0; left &= left - 1) {
        const int i = std::countr_zero(left);
        // As intersect's test, ray by ray.
        if (!boxMet && !boxTests[i].meets(entry.worldBounds, 0.0, limits[i])) continue;
        if (testEntry(entry, rays[std::size_t(i)], limits[i], nearest[i])) limits[i] = nearest[i].t;
      }
      return;
    }
    // A shape: the rays intersect's test would test, into object space as testEntry makes
    // them, through the shape's packet entry (a mesh's through Embree's packets), each hit
    // kept as testEntry keeps it.
    std::uint32_t tested = 0;
    for (std::uint32_t left = met; left != 0; left &= left - 1) {
      const int i = std::countr_zero(left);
      if (!boxMet && !boxTests[i].meets(entry.worldBounds, 0.0, limits[i])) continue;
      countIntersectionTest(entry.statsKind);
      objectRays[i] = entry.object->worldFromObject.applyInverseToRay(rays[std::size_t(i)]);
      tested |= 1u << i;
    }
    if (tested == 0) return;
    const std::uint32_t hit = entry.object->shape->intersectPacket(
        std::span<const Ray>(objectRays, std::size_t(count)), 0.0,
        std::span<const double>(limits, std::size_t(count)), tested,
        std::span<ShapeHit>(shapeHits, std::size_t(count)));
    for (std::uint32_t left = hit; left != 0; left &= left - 1) {
      const int i = std::countr_zero(left);
      countIntersectionHit(entry.statsKind);
      nearest[i].t = shapeHits[i].t;
      nearest[i].entry = &entry;
      nearest[i].hit = CsgHit{shapeHits[i], entry.object, false};
      limits[i] = nearest[i].t;
    }
  });
  for (int i = 0; i < count; ++i)
    if (finish(nearest[i], interactions[std::size_t(i)])) found |= 1u << i;
  return found;
}

bool SceneIntersector::occluded(const Ray& ray, double tMax) const {
  const RayBoxTest boxTest(ray);
  return bvh_.any(boxTest, tMax, [&](std::uint32_t index, double limit, bool boxMet) {
    const Entry& entry = entries_[index];
    if (!boxMet && !boxTest.meets(entry.worldBounds, 0.0, limit)) return false;
    if (entry.csg >= 0) {
      Nearest nearest;
      return testEntry(entry, ray, limit, nearest);
    }
    countIntersectionTest(entry.statsKind);
    const Ray objectRay = entry.object->worldFromObject.applyInverseToRay(ray);
    if (!entry.object->shape->occludes(objectRay, 0.0, limit)) return false;
    countIntersectionHit(entry.statsKind);
    return true;
  });
}

bool SceneIntersector::intersectEveryObject(const Ray& ray, double tMax,
                                            SurfaceInteraction& interaction) const {
  Nearest nearest;
  nearest.t = tMax;
  for (const Entry& entry : entries_) testEntry(entry, ray, nearest.t, nearest);
  return finish(nearest, interaction);
}

Ray spawnRay(const SurfaceInteraction& from, const Vec3& direction) {
  return Ray{offsetRayOrigin(from.point, from.pointError, from.geometricNormal, direction),
             direction};
}

}  // namespace hillray
