#pragma once
// Hill's shading model (sdl.md, "Shading"), the Whitted tracer: emissive, ambient, diffuse
// and Blinn specular from each point light; shadow feelers attenuated by the transparency of
// what they cross; mirror reflection; refraction by Snell's law with POV-Ray's stack of the
// interiors a ray is in; total internal reflection; the depth and weight cut-offs; Hill's
// checkerboard solid texture.
//
// The tracer is a template over the set of effects it carries (render/effects.hpp): the
// renderer picks the instantiation the scene calls for once, and the per-ray code has no
// test of a scene-wide setting. All 32 instantiations are compiled in whitted.cpp.
//
// Recursion, as POV-Ray's max_trace_level = maxRecursionDepth + 1 and adc_bailout = 1/255
// (povray-reference.md 3.3, 3.5):
//  - a ray has a depth, the primary ray 0; the surface it meets is at level depth + 1, and the
//    rays spawned there have depth = that level. A ray is spawned only if its depth is at most
//    maxRecursionDepth, so a ray at depth maxRecursionDepth spawns nothing (POV-Ray traces it
//    and returns black: the same colour).
//  - a ray going straight on through an interface of equal indices (|eta - 1| < 1e-10) is
//    spawned like any other, but the surface it then meets adds no level: its own children
//    have its depth. (POV-Ray's "continued" rays.)
//  - a ray whose weight (the product of the reflectivities and transparencies along its path)
//    is below 1/255 (SceneSettings::weightCutoff) is not traced and gives black.
//  - a camera ray's whole tree traces at most maxRaysPerCameraRay rays, shared at each surface
//    between its mirror and refracted rays in proportion to their weights; a ray left with no
//    share is not traced and gives black (render/ray_tree_budget.hpp).

#include "render/effects.hpp"
#include "render/backdrop.hpp"
#include "render/intersection.hpp"
#include "render/ray_tree_budget.hpp"
#include "render/render_statistics.hpp"
#include "render/scene.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <type_traits>

namespace hillray {

// The objects a ray is inside, innermost last, for the index ratio at the next surface it
// crosses (POV-Ray's ray interior list). Fixed capacity, copied by value along the path: no
// allocation per ray. Past the capacity further objects are not recorded (a ray inside more
// than 32 nested transparent objects is refracted as if in the 32nd).
class InteriorStack {
 public:
  static constexpr int capacity = 32;

  bool empty() const { return size_ == 0; }
  int size() const { return size_; }
  const SceneObject* innermost() const { return objects_[size_ - 1]; }
  bool contains(const SceneObject* object) const;
  void push(const SceneObject* object);
  void remove(const SceneObject* object);  // removes the innermost entry for the object

 private:
  std::array<const SceneObject*, capacity> objects_{};
  int size_ = 0;
};

// A ray in `interiors` crosses the surface of `object`: returns the index ratio
// eta = n_from / n_to and turns `interiors` into those on the far side (POV-Ray's
// ComputeRefraction): the object is left if the ray is in it, else entered. An object's index
// is 1 / speedOfLight; outside everything it is 1.
double crossSurface(InteriorStack& interiors, const SceneObject* object);

// The transparent objects (those that refract: transparency above the scene's
// minTransparency) whose solid holds `point`, in scene order, so the last is taken as the
// innermost: the interiors a ray starting there is in, as POV-Ray sets a camera ray's
// containers from the objects holding the camera. A point on a surface counts as outside.
// Boolean objects are not looked into (their refraction tracks interiors per operand; see
// docs/povray.md), nor are patches (a square holds nothing).
InteriorStack interiorsAround(const Scene& scene, const Point3& point);

template <Effects E>
class WhittedTracer {
 public:
  // Scene and intersector must outlive the tracer. maxRecursionDepth overrides the scene's.
  // Camera rays start inside `cameraInteriors` (interiorsAround the camera's eye).
  // `backdrop`: the scene's backgroundImage for the camera (render/backdrop.hpp), or null.
  WhittedTracer(const Scene& scene, const SceneIntersector& intersector, int maxRecursionDepth,
                const InteriorStack& cameraInteriors = {}, const Backdrop* backdrop = nullptr);
  WhittedTracer(const Scene& scene, const SceneIntersector& intersector)
      : WhittedTracer(scene, intersector, scene.settings.maxRecursionDepth) {}

  // The colour seen along a camera ray (depth 0, weight 1, inside the camera's interiors).
  Color radiance(const Ray& ray) const;
  // The same for a camera ray whose nearest hit the caller found already (`hit`, or null for
  // none: SceneIntersector::intersectPacket), bit for bit radiance(ray)'s colour.
  Color radiance(const Ray& ray, const SurfaceInteraction* hit) const;
  // The same for a packet of camera rays (at most SceneIntersector::packetCapacity) whose
  // nearest hits the caller found: hits[i] where bit i of `found` is set, none where it is
  // not (SceneIntersector::intersectPacket). colours[i] is, bit for bit, radiance(rays[i],
  // hit), the statistics counted the same. In a scene of opaque objects the hits' shadow
  // feelers towards each light go through the scene together
  // (SceneIntersector::occludedPacket).
  void radiancePacket(std::span<const Ray> rays, std::span<const SurfaceInteraction> hits,
                      std::uint32_t found, std::span<Color> colours) const;
  // The same for camera rays laid out by coordinate as the camera writes them
  // (PerspectiveCamera::directionsThrough, SceneIntersector::intersectCameraPacket): ray i
  // runs from `eye` along directions[i], for i below count (hits.size(), colours.size()), the
  // lanes below filledLanes(count) set. colours[i] is, bit for bit, radiance(Ray{eye,
  // directions[i]}, hit). Where every ray hits, the shading reads the directions where they
  // are (the lanes past count are read but never asked about, so any values serve).
  void radiancePacket(const Point3& eye, const LaneVectors& directions, int count,
                      std::span<const SurfaceInteraction> hits, std::uint32_t found,
                      std::span<Color> colours) const;

 private:
  struct NoInteriors {};
  struct Path {
    int depth = 0;
    double weight = 1.0;
    bool continued = false;  // a straight-on ray: the surface it meets adds no level
    std::int64_t budget = maxRaysPerCameraRay;  // rays this ray's tree may trace, itself included
    bool mirrored = false;   // a mirror ray, or one that came from one: it misses the backdrop
    [[no_unique_address]] std::conditional_t<E.has(Effects::refraction), InteriorStack, NoInteriors>
        interiors;
  };

  // radiancePacket's body, for both forms: ray i's direction is directions[i]; a miss's ray
  // (for the backdrop) is rays[i], or where rays is null the ray from `eye` along it. One
  // function, not a template over the forms: with two copies GCC no longer inlined the light
  // loop (localColour) into either.
  void radiancePacketOf(const LaneVectors& directions, const Ray* rays, const Point3& eye, int count,
                        std::span<const SurfaceInteraction> hits, std::uint32_t found,
                        std::span<Color> colours) const;
  Color trace(const Ray& ray, const Path& path) const;
  Color traced(const Ray& ray, const SurfaceInteraction* hit, const Path& path) const;
  Color shade(const Ray& ray, const SurfaceInteraction& hit, const Path& path) const;
  // What shading asks about scene light j at a hit whose normal facing the ray is n:
  // lambert(j, n), n . the unit direction to the light; where that is at least
  // minLightCosine, shadow(j), the fraction of the light that arrives, and highlight(j, n,
  // toViewer), n . Blinn's half vector between the light and the viewer. LightsAlone works
  // them out for one hit (highlight from the direction lambert found, so asked after it, for
  // the same light); radiancePacket answers from what it worked out for its packet across the
  // hits (render/shading_lanes.hpp), the same values.
  struct LightsAlone;
  struct PacketLights;
  // shade() for a ray of unit direction `direction`, n the hit's normal facing it, with what
  // `lights` says of each light.
  template <typename Lights>
  Color shade(const Vec3& direction, const Vec3& n, const SurfaceInteraction& hit,
              const Path& path, const Lights& lights) const;
  // Emissive, ambient and the lights' diffuse and specular; n is the normal facing the ray.
  template <typename Lights>
  Color localColour(const Vec3& direction, const SurfaceInteraction& hit, const Vec3& n,
                    const Lights& lights) const;
  // The path of a camera ray.
  Path cameraPath() const;
  // Reflected and refracted light at a surface whose level allows secondary rays.
  Color secondary(const Vec3& direction, const SurfaceInteraction& hit, const Vec3& n,
                  const Path& path, int childDepth) const;
  // Traces a secondary ray unless its weight is below the cut-off.
  Color traceSecondary(RayKind kind, const SurfaceInteraction& from, const Vec3& direction,
                       const Path& child) const;
  // The fraction of the light at `lightPosition` that reaches the surface point: 1 when
  // nothing is in between, multiplied by each crossed surface's transparency.
  double shadowFactor(const SurfaceInteraction& from, const Point3& lightPosition) const;

  const Scene& scene_;
  const SceneIntersector& intersector_;
  int maxDepth_;
  InteriorStack cameraInteriors_;
  const Backdrop* backdrop_;
};

}  // namespace hillray
