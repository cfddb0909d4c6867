#include "render/intersection.hpp"

#include "render/float_error.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace hillray {
namespace {

// Slab test: does the ray meet the box anywhere in [0, tMax)? Conservative: the box is
// widened by the rounding of the slab distances (pbrt's 1 + 2 gamma(3) factor), so a ray that
// meets the object is never rejected here.
bool meetsBounds(const Bounds3& bounds, const Ray& ray, double tMax) {
  double t0 = 0.0;
  double t1 = tMax;
  for (int axis = 0; axis < 3; ++axis) {
    const double inverse = 1.0 / ray.direction[axis];
    double tNear = (bounds.lower[axis] - ray.origin[axis]) * inverse;
    double tFar = (bounds.upper[axis] - ray.origin[axis]) * inverse;
    if (tNear > tFar) std::swap(tNear, tFar);
    tFar *= 1.0 + 2.0 * gamma(3);
    // NaN (0 * infinity, a ray in a slab's plane) leaves the interval as it was.
    if (tNear > t0) t0 = tNear;
    if (tFar < t1) t1 = tFar;
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

SceneIntersector::SceneIntersector(const Scene& scene) {
  entries_.reserve(scene.objects.size());
  for (const SceneObject& object : scene.objects) {
    if (object.isBoolean()) {
      const Provenance& where = object.provenance;
      throw std::invalid_argument("the tracer cannot intersect Boolean objects yet (the Boolean at " +
                                  where.file + ":" + std::to_string(where.line) + ":" +
                                  std::to_string(where.column) + ")");
    }
    entries_.push_back({&object, object.worldFromObject.applyToBounds(object.shape->objectBounds())});
  }
}

bool SceneIntersector::intersect(const Ray& ray, double tMax,
                                 SurfaceInteraction& interaction) const {
  const Entry* nearest = nullptr;
  ShapeHit nearestHit;
  double tNearest = tMax;
  for (const Entry& entry : entries_) {
    if (!meetsBounds(entry.worldBounds, ray, tNearest)) continue;
    const Ray objectRay = entry.object->worldFromObject.applyInverseToRay(ray);
    ShapeHit hit;
    if (entry.object->shape->intersect(objectRay, 0.0, tNearest, hit)) {
      tNearest = hit.t;
      nearestHit = hit;
      nearest = &entry;
    }
  }
  if (nearest == nullptr) return false;

  const Transform& worldFromObject = nearest->object->worldFromObject;
  interaction.t = nearestHit.t;
  interaction.point = transformPointWithError(worldFromObject.matrix(), nearestHit.point,
                                              nearestHit.pointError, interaction.pointError);
  interaction.normal = glm::normalize(worldFromObject.applyToNormal(nearestHit.normal));
  interaction.object = nearest->object;
  return true;
}

Ray spawnRay(const SurfaceInteraction& from, const Vec3& direction) {
  return Ray{offsetRayOrigin(from.point, from.pointError, from.normal, direction), direction};
}

}  // namespace hillray
