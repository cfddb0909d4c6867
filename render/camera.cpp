#include "render/camera.hpp"

#include <cmath>
#include <stdexcept>

namespace hillray {

double horizontalFieldOfView(double verticalDegrees, int width, int height) {
  const double halfVertical = verticalDegrees * (M_PI / 180.0) / 2.0;
  const double aspect = static_cast<double>(width) / height;
  return 2.0 * std::atan(std::tan(halfVertical) * aspect) * (180.0 / M_PI);
}

PerspectiveCamera::PerspectiveCamera(const CameraSpec& spec, int width, int height)
    : eye_(spec.eye), width_(width), height_(height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("image size must be positive");
  const Vec3 towardsLook = spec.look - spec.eye;
  if (glm::dot(towardsLook, towardsLook) == 0.0) {
    throw std::invalid_argument("camera eye and look are the same point");
  }
  const Vec3 sky = spec.up;
  const Vec3 d = glm::normalize(towardsLook);
  const Vec3 skyCrossD = glm::cross(sky, d);
  if (glm::dot(skyCrossD, skyCrossD) == 0.0) {
    throw std::invalid_argument("camera up is parallel to the direction of view");
  }
  if (!(spec.viewAngleDegrees > 0.0 && spec.viewAngleDegrees < 180.0)) {
    throw std::invalid_argument("camera viewAngle must lie strictly between 0 and 180 degrees");
  }
  // POV-Ray: Right = normalize(sky x d) scaled by -|right| (the written right is -x*W/H, so
  // the handedness test is negative), Up = d x normalize(Right) scaled by |up| = 1, and
  // Direction = d scaled to |right| / tan(angle/2) / 2 with angle the horizontal view.
  const double rightLength = static_cast<double>(width) / height;
  const Vec3 r = glm::normalize(skyCrossD);
  right_ = -rightLength * r;
  up_ = glm::cross(d, r);
  const double horizontal = horizontalFieldOfView(spec.viewAngleDegrees, width, height);
  direction_ = d * (rightLength / std::tan(horizontal * (M_PI / 180.0) / 2.0) / 2.0);
}

}  // namespace hillray
