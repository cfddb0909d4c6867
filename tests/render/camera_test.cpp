// Camera rays through known pixels (povray-reference.md section 1.2).
#include "render/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hillray {
namespace {

void expectNear(const Vec3& a, const Vec3& b, double tolerance = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(CameraTest, CentreRayLooksAtTheTarget) {
  // An even-sized image has no pixel at its centre; position (W/2, H/2) is the centre.
  const PerspectiveCamera camera(CameraSpec{{1, 2, 3}, {1, 2, -7}, {0, 1, 0}, 40}, 64, 48);
  const Ray ray = camera.generateRay(32, 24);
  EXPECT_EQ(ray.origin, Point3(1, 2, 3));
  expectNear(ray.direction, Vec3(0, 0, -1));
}

TEST(CameraTest, TopRowIsUpAndRightColumnIsPlusXForAnOpenGLStyleView) {
  // Looking down -z with y up, OpenGL puts +x on the right and +y at the top.
  const PerspectiveCamera camera(CameraSpec{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90}, 20, 20);
  const Ray topLeft = camera.generateRay(0.5, 0.5);
  EXPECT_LT(topLeft.direction.x, 0.0);
  EXPECT_GT(topLeft.direction.y, 0.0);
  const Ray bottomRight = camera.generateRay(19.5, 19.5);
  EXPECT_GT(bottomRight.direction.x, 0.0);
  EXPECT_LT(bottomRight.direction.y, 0.0);
}

TEST(CameraTest, VerticalViewAngleSpansTheImageHeight) {
  // With a 90 degree vertical view the top edge of the image is 45 degrees above the axis,
  // whatever the aspect ratio; the left edge is atan(W/H) to the side.
  const PerspectiveCamera camera(CameraSpec{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90}, 40, 20);
  const Ray topEdge = camera.generateRay(20, 0);
  expectNear(topEdge.direction, glm::normalize(Vec3(0, 1, -1)));
  const Ray leftEdge = camera.generateRay(0, 10);
  expectNear(leftEdge.direction, glm::normalize(Vec3(-2, 0, -1)));
}

TEST(CameraTest, PixelCentresAreHalfAPixelIn) {
  // 90 degrees vertical on a 4x4 image: the image plane at distance 1 spans [-1, 1]; pixel
  // (0, 0)'s centre is at (-0.75, 0.75).
  const PerspectiveCamera camera(CameraSpec{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90}, 4, 4);
  expectNear(camera.generateRay(0.5, 0.5).direction, glm::normalize(Vec3(-0.75, 0.75, -1)));
  expectNear(camera.generateRay(3.5, 2.5).direction, glm::normalize(Vec3(0.75, -0.25, -1)));
}

TEST(CameraTest, HorizontalFieldOfViewForPovRay) {
  EXPECT_NEAR(horizontalFieldOfView(90, 1, 1), 90.0, 1e-12);
  EXPECT_NEAR(horizontalFieldOfView(40, 640, 480),
              2 * std::atan(std::tan(20 * M_PI / 180) * 4.0 / 3.0) * 180 / M_PI, 1e-12);
}

TEST(CameraTest, DegenerateSpecsAreRejected) {
  EXPECT_THROW(PerspectiveCamera(CameraSpec{{0, 0, 0}, {0, 0, 0}, {0, 1, 0}, 40}, 4, 4),
               std::invalid_argument);
  EXPECT_THROW(PerspectiveCamera(CameraSpec{{0, 0, 0}, {0, 5, 0}, {0, 1, 0}, 40}, 4, 4),
               std::invalid_argument);
}

}  // namespace
}  // namespace hillray
