// Hard cases, family "flat faces through the origin": every flat face of every shape that has
// one, moved onto each world plane through the origin (x = 0, y = 0, z = 0, facing either way)
// by inexact rotations, lit and seen from outside. A hit point there has world coordinates near
// zero across the face, so its own rounding says nothing of what the object-to-world transform
// rounded: the spawned ray's offset must clear that too (render/float_error.hpp,
// objectRoundTripError). On these convex shapes (and the plane's half-space, the square's patch):
//   - a shadow ray towards a light outside the face's plane is never blocked;
//   - a mirror ray off the face meets nothing;
//   - a ray going on through the face (as an index-1 refraction) leaves the solid through
//     another face, or, off a square or a plane, meets nothing.
// Issue 15 defect 1: a lone square under `rotate 120 1 1 1` had 6235 of 14913 shadow rays
// blocked; a floor plane under `rotate 10 1 1 1 rotate -10 1 1 1 rotate -90 1 0 0` 5973.

#include "tests/hard_cases/hard_case_support.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace hillray::hard_cases {
namespace {

struct Tally {
  int aimed = 0, onFace = 0, shadowBlocked = 0, mirrorMet = 0, throughWrong = 0;
  std::string firstFailure;
};

void traceFace(const Shape& shape, const std::shared_ptr<const Shape>& owner, const FlatFace& face,
               int axis, double side, Tally& tally) {
  const Vec3 out = side * worldAxis(axis);
  const Vec3 u = worldAxis((axis + 1) % 3), v = worldAxis((axis + 2) % 3);
  const Point3 eye = 3.0 * out + 0.3 * u + 0.2 * v;
  const Point3 light = 2.0 * out - 0.8 * u + 0.5 * v;
  const bool patchOrHalfSpace = solidKindOf(shape) != SolidKind::solid;
  int rotation = 0;
  for (const Transform& rotate : inexactRotationsTaking(face.normal, axis, side)) {
    const Transform worldFromObject = rotate * Transform::translate(-face.centre);
    const Scene scene = sceneOf({placed(owner, worldFromObject)});
    const SceneIntersector intersector(scene);
    for (const Point3& target : face.inside) {
      ++tally.aimed;
      const Point3 world = worldFromObject.applyToPoint(target);
      SurfaceInteraction hit;
      if (!intersector.intersect(Ray{eye, world - eye}, infinity, hit)) continue;
      if (!(glm::dot(hit.geometricNormal, out) > 0.999)) continue;  // another face in front
      ++tally.onFace;
      const auto fail = [&](const char* what) {
        if (!tally.firstFailure.empty()) return;
        std::ostringstream message;
        message << what << ": face centre (" << face.centre.x << ", " << face.centre.y << ", "
                << face.centre.z << ") onto world axis " << axis << " side " << side
                << ", rotation " << rotation << ", hit (" << hit.point.x << ", " << hit.point.y
                << ", " << hit.point.z << ")";
        tally.firstFailure = message.str();
      };
      if (intersector.occluded(spawnRay(hit, light - hit.point), 1.0)) {
        ++tally.shadowBlocked;
        fail("shadow ray blocked");
      }
      const Vec3 d = glm::normalize(world - eye);
      const Vec3 mirror = d - 2.0 * glm::dot(d, hit.geometricNormal) * hit.geometricNormal;
      SurfaceInteraction again;
      if (intersector.intersect(spawnRay(hit, mirror), infinity, again)) {
        ++tally.mirrorMet;
        fail("mirror ray met the shape");
      }
      const bool met = intersector.intersect(spawnRay(hit, d), infinity, again);
      const bool right = patchOrHalfSpace ? !met : met && glm::dot(again.geometricNormal, d) > 0.0;
      if (!right) {
        ++tally.throughWrong;
        fail(patchOrHalfSpace ? "ray through met something" : "ray through did not leave the solid");
      }
    }
    ++rotation;
  }
}

class FlatFacesThroughTheOrigin : public ::testing::TestWithParam<ShapeKind> {};

TEST_P(FlatFacesThroughTheOrigin, CastNoShadowOnThemselves) {
  const std::shared_ptr<const Shape> shape = testing_support::exampleShape(GetParam());
  const std::vector<FlatFace> faces = flatFacesOf(*shape);
  ASSERT_FALSE(faces.empty());
  Tally tally;
  for (const FlatFace& face : faces)
    for (int axis = 0; axis < 3; ++axis)
      for (double side : {1.0, -1.0}) traceFace(*shape, shape, face, axis, side, tally);
  // Most aimed rays meet the face (a few corners of a small face are hidden by the rotation's
  // view): the test would be empty otherwise.
  EXPECT_GT(tally.onFace, tally.aimed / 2) << "of " << tally.aimed;
  EXPECT_EQ(tally.shadowBlocked, 0) << "of " << tally.onFace << "; first: " << tally.firstFailure;
  EXPECT_EQ(tally.mirrorMet, 0) << "of " << tally.onFace << "; first: " << tally.firstFailure;
  EXPECT_EQ(tally.throughWrong, 0) << "of " << tally.onFace << "; first: " << tally.firstFailure;
  RecordProperty("rays_on_face", tally.onFace);
}

// Every kind with a flat face (all but the sphere, the torus and the teapot).
std::vector<ShapeKind> kindsWithFlatFaces() {
  std::vector<ShapeKind> kinds;
  for (ShapeKind kind : allShapeKinds) {
    if (!flatFacesOf(*testing_support::exampleShape(kind)).empty()) kinds.push_back(kind);
  }
  return kinds;
}

INSTANTIATE_TEST_SUITE_P(EveryShape, FlatFacesThroughTheOrigin, ::testing::ValuesIn(kindsWithFlatFaces()),
                         [](const auto& info) { return std::string(shapeKindName(info.param)); });

}  // namespace
}  // namespace hillray::hard_cases
