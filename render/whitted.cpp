#include "render/whitted.hpp"

#include <cmath>

namespace hillray {

WhittedTracer::WhittedTracer(const Scene& scene, const SceneIntersector& intersector)
    : scene_(scene), intersector_(intersector) {}

Color WhittedTracer::radiance(const Ray& ray) const {
  SurfaceInteraction hit;
  if (!intersector_.intersect(ray, infinity, hit)) return scene_.settings.background;
  return shade(ray, hit);
}

Color WhittedTracer::shade(const Ray& ray, const SurfaceInteraction& hit) const {
  const Material& material = hit.object->material;
  Color colour = material.emissive + material.ambient * scene_.settings.globalAmbient;

  // Surfaces are two-sided: shade with the normal turned towards the incoming ray.
  SurfaceInteraction facing = hit;
  if (glm::dot(facing.normal, ray.direction) > 0.0) facing.normal = -facing.normal;
  const Vec3 toViewer = -glm::normalize(ray.direction);

  for (const PointLight& light : scene_.lights) {
    const Vec3 toLight = glm::normalize(light.position - facing.point);
    const double lambert = glm::dot(facing.normal, toLight);
    if (!(lambert > 0.0)) continue;  // the light is behind the surface
    const double shadow = shadowFactor(facing, light.position);
    if (shadow == 0.0) continue;
    Color reflected = material.diffuse * lambert;
    const Vec3 halfVector = glm::normalize(toLight + toViewer);
    const double highlight = glm::dot(facing.normal, halfVector);
    if (highlight > 0.0) {
      reflected += material.specular * std::pow(highlight, material.specularExponent);
    }
    colour += shadow * light.color * reflected;
  }
  return colour;
}

double WhittedTracer::shadowFactor(const SurfaceInteraction& from,
                                   const Point3& lightPosition) const {
  double factor = 1.0;
  SurfaceInteraction current = from;
  // Each surface the feeler crosses scales the light by its material's transparency; the
  // feeler goes on from there (POV-Ray's rule; it is not refracted). An opaque blocker ends it.
  for (;;) {
    const Ray feeler = spawnRay(current, lightPosition - current.point);
    SurfaceInteraction blocker;
    // Direction spans origin to light exactly, so the light sits at t = 1.
    if (!intersector_.intersect(feeler, 1.0, blocker)) return factor;
    factor *= blocker.object->material.transparency;
    if (factor == 0.0) return 0.0;
    current = blocker;
  }
}

}  // namespace hillray
