#pragma once
// Hill's shading model (sdl.md, "Shading"): emissive, ambient, diffuse and Blinn specular
// from each point light, with shadow feelers attenuated by the transparency of what they
// cross. Reflection and refraction join here in the full Whitted tracer.

#include "render/intersection.hpp"
#include "render/scene.hpp"

namespace hillray {

class WhittedTracer {
 public:
  // Both must outlive the tracer.
  WhittedTracer(const Scene& scene, const SceneIntersector& intersector);

  // The colour seen along a camera ray.
  Color radiance(const Ray& ray) const;

 private:
  Color shade(const Ray& ray, const SurfaceInteraction& hit) const;
  // The fraction of the light at `lightPosition` that reaches the surface point: 1 when
  // nothing is in between, multiplied by each crossed surface's transparency.
  double shadowFactor(const SurfaceInteraction& from, const Point3& lightPosition) const;

  const Scene& scene_;
  const SceneIntersector& intersector_;
};

}  // namespace hillray
