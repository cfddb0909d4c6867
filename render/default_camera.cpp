#include "render/default_camera.hpp"

#include <cmath>

namespace hillray {
namespace {

// How much room to leave around the bounding sphere: 10 % of the view on each side.
constexpr double framingMargin = 1.1;
const Vec3 framingDirection = glm::normalize(Vec3(1.0, 0.75, 2.0));

}  // namespace

CameraSpec cameraFor(const Scene& scene) {
  if (scene.camera) return *scene.camera;
  CameraSpec framed;
  const Bounds3 bounds = scene.worldBounds();
  if (bounds.empty()) return framed;
  const Point3 centre = bounds.centre();
  const double radius = 0.5 * glm::length(bounds.upper - bounds.lower);
  if (!(radius > 0.0) || !std::isfinite(radius)) return framed;
  const double halfAngle = framed.viewAngleDegrees * (M_PI / 180.0) / 2.0;
  const double distance = framingMargin * radius / std::sin(halfAngle);
  framed.look = centre;
  framed.eye = centre + distance * framingDirection;
  framed.up = Vec3(0.0, 1.0, 0.0);
  return framed;
}

}  // namespace hillray
