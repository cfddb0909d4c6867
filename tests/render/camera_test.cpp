// Camera rays through known pixels (povray-reference.md section 1.2).
#include "render/camera.hpp"
#include "render/antialiasing/antialiaser.hpp"
#include "render/cpu_features.hpp"
#include "render/lane_vectors.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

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

// A random camera: eye, look and up each coordinate in [-50, 50], a view angle of 1 to 170
// degrees.
CameraSpec randomCameraSpec(std::mt19937_64& random) {
  std::uniform_real_distribution<double> coordinate(-50.0, 50.0);
  std::uniform_real_distribution<double> angle(1.0, 170.0);
  CameraSpec spec;
  spec.eye = Point3(coordinate(random), coordinate(random), coordinate(random));
  spec.look = Point3(coordinate(random), coordinate(random), coordinate(random));
  spec.up = Vec3(coordinate(random), coordinate(random), coordinate(random));
  spec.viewAngleDegrees = angle(random);
  return spec;
}

bool sameBits(const Vec3& a, const Vec3& b) {
  return std::bit_cast<std::uint64_t>(a.x) == std::bit_cast<std::uint64_t>(b.x) &&
         std::bit_cast<std::uint64_t>(a.y) == std::bit_cast<std::uint64_t>(b.y) &&
         std::bit_cast<std::uint64_t>(a.z) == std::bit_cast<std::uint64_t>(b.z);
}

TEST(CameraTest, RaysThroughManyOffsetsAreRayThroughEachBitForBit) {
  std::mt19937_64 random(10);
  std::uniform_real_distribution<double> offset(-0.7, 0.7);
  std::uniform_int_distribution<int> size(1, 4000);
  std::uniform_int_distribution<int> count(1, 16);
  int rays = 0;
  for (int c = 0; c < 300; ++c) {
    const CameraSpec spec = randomCameraSpec(random);
    const PerspectiveCamera camera(spec, size(random), size(random));
    for (int packet = 0; packet < 20; ++packet) {
      const int n = count(random);
      double xs[16], ys[16];
      for (int i = 0; i < n; ++i) {
        xs[i] = offset(random);
        ys[i] = i > 0 && i % 4 != 0 ? ys[i - 1] : offset(random);  // rows of a block share y
      }
      if (packet == 0) xs[0] = -0.0, ys[0] = 0.0;  // the centre, a signed zero
      Ray out[16];
      camera.raysThrough(xs, ys, std::size_t(n), out);
      // The directions alone, by coordinate: lane i raysThrough's ray i's, the lanes from n up
      // to a whole AVX register lane 0's, and the lanes past that as they were.
      // Both widths: four lanes to an AVX register (where the processor has AVX) and two.
      for (int width = 0; width < 2; ++width) {
        LaneVectors lanes;
        const Vec3 untouched(1.5, -2.5, -0.0);
        for (int i = 0; i < LaneVectors::capacity; ++i) lanes.set(i, untouched);
        if (width == 0) camera.directionsThrough(xs, ys, std::size_t(n), lanes);
        else camera.directionsTwoAtATime(xs, ys, std::size_t(n), lanes);
        for (int i = 0; i < LaneVectors::capacity; ++i) {
          const Vec3 expected = i < n ? out[i].direction : i < filledLanes(n) ? out[0].direction : untouched;
          ASSERT_TRUE(sameBits(lanes[i], expected)) << "camera " << c << " lane " << i << " of " << n << " width " << width;
        }
      }
      for (int i = 0; i < n; ++i, ++rays) {
        const Ray expected = camera.rayThrough(xs[i], ys[i]);
        ASSERT_TRUE(sameBits(out[i].origin, expected.origin)) << "camera " << c << " ray " << i;
        ASSERT_TRUE(sameBits(out[i].direction, expected.direction)) << "camera " << c << " ray " << i;
        ASSERT_TRUE(sameBits(out[i].originError, expected.originError));
        ASSERT_TRUE(sameBits(out[i].directionError, expected.directionError));
      }
    }
  }
  EXPECT_GT(rays, 40000);
}


// A packet's directions from its samples' image positions (the batch tracer's entry): lane i
// generateRay's direction bit for bit, with AVX (where the processor has it) and without; the
// lanes from n up to a whole AVX register lane 0's, those past it as they were. Positions of
// pixel centres in blocks (rows sharing their y, columns their x), scattered ones (as the
// antialiasing methods' samples are), and some outside the image and at zero.
TEST(CameraTest, DirectionsThroughPositionsAreGenerateRaysBitForBit) {
  std::mt19937_64 random(12);
  std::uniform_int_distribution<int> size(1, 4000);
  std::uniform_int_distribution<int> count(1, 16);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (int c = 0; c < 300; ++c) {
    const CameraSpec spec = randomCameraSpec(random);
    const int width = size(random), height = size(random);
    const PerspectiveCamera camera(spec, width, height);
    for (int packet = 0; packet < 20; ++packet) {
      const int n = count(random);
      SamplePosition positions[16];
      const double x0 = std::floor(unit(random) * width), y0 = std::floor(unit(random) * height);
      for (int i = 0; i < n; ++i) {
        if (packet % 3 == 0) positions[i] = {x0 + i % 4 + 0.5, y0 + i / 4 + 0.5};  // a block's centres
        else if (packet % 3 == 1) positions[i] = {unit(random) * width, unit(random) * height};
        else positions[i] = {(3.0 * unit(random) - 1.0) * width, (3.0 * unit(random) - 1.0) * height};
      }
      if (packet == 1) positions[0] = {0.0, -0.0};
      for (const bool fourWide : {false, processorHasAvx()}) {
        LaneVectors lanes;
        const Vec3 untouched(1.5, -2.5, -0.0);
        for (int i = 0; i < LaneVectors::capacity; ++i) lanes.set(i, untouched);
        camera.directionsThroughPositions(positions, std::size_t(n), lanes, fourWide);
        for (int i = 0; i < LaneVectors::capacity; ++i) {
          const SamplePosition& p = positions[i < n ? i : 0];
          const Vec3 expected = i < filledLanes(n) ? camera.generateRay(p.x, p.y).direction : untouched;
          ASSERT_TRUE(sameBits(lanes[i], expected))
              << "camera " << c << " lane " << i << " of " << n << (fourWide ? " AVX" : " SSE2");
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 100000);
}

// Every direction through a rectangle of screen offsets lies in the rectangle's direction
// ranges (RayRegionBoxTest's premise): random cameras and rectangles, from a pixel's width to
// the whole view, rays at the corners, on the edges and inside.
TEST(CameraTest, DirectionRangesHoldEveryDirectionThroughTheRectangle) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> size(1, 4000);
  int directions = 0, tight = 0;
  for (int c = 0; c < 400; ++c) {
    const CameraSpec spec = randomCameraSpec(random);
    const int width = size(random), height = size(random);
    const PerspectiveCamera camera(spec, width, height);
    for (int r = 0; r < 10; ++r) {
      // A cell of the image in pixels, as the renderer bounds one.
      const double side = r < 5 ? 32.0 : (r < 8 ? 1.0 : 4000.0);
      const double x0 = std::floor(unit(random) * width / side) * side;
      const double y0 = std::floor(unit(random) * height / side) * side;
      const auto ranges = camera.directionRangesThrough(camera.screenX(x0), camera.screenX(x0 + side),
                                                        camera.screenY(y0 + side), camera.screenY(y0));
      bool narrow = true;
      for (int a = 0; a < 3; ++a) narrow = narrow && ranges.high[a] - ranges.low[a] < 0.5;
      if (narrow && side == 32.0) ++tight;
      for (int k = 0; k < 40; ++k) {
        double x = x0 + unit(random) * side, y = y0 + unit(random) * side;
        if (k < 4) x = k & 1 ? x0 + side : x0, y = k & 2 ? y0 + side : y0;  // the corners
        if (k == 4) x = x0 + 0.5 * side;                                        // an edge
        const Ray ray = camera.generateRay(x, y);
        for (int a = 0; a < 3; ++a) {
          ASSERT_LE(ranges.low[a], ray.direction[a]) << "camera " << c << " cell " << r << " sample " << k;
          ASSERT_GE(ranges.high[a], ray.direction[a]) << "camera " << c << " cell " << r << " sample " << k;
        }
        ++directions;
      }
    }
  }
  EXPECT_GT(directions, 100000);
  EXPECT_GT(tight, 1000);  // the ranges are a cell's, not the whole sphere's
}

}  // namespace
}  // namespace hillray
