// Booleans: union, intersection and difference of solids, nested, seen through the
// SceneIntersector as the tracer sees them (nearest boundary, its outward normal, its material).
#include "render/csg.hpp"
#include "render/accel/ray_box.hpp"
#include "render/intersection.hpp"
#include "render/render_statistics.hpp"
#include "render/shapes/cube.hpp"
#include "render/shapes/plane.hpp"
#include "render/shapes/sphere.hpp"
#include "render/shapes/square.hpp"
#include "render/shapes/tapered_cylinder.hpp"
#include "render/shapes/torus.hpp"
#include "render/shapes/triangle_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

namespace hillray {
namespace {

using Op = BooleanOperation;

SceneObject placed(std::shared_ptr<const Shape> shape, const Transform& worldFromObject = {},
                   double ior = 1.0) {
  SceneObject object;
  object.shape = std::move(shape);
  object.worldFromObject = worldFromObject;
  object.material.speedOfLight = 1.0 / ior;
  return object;
}

SceneObject boolean(Op operation, std::vector<SceneObject> operands) {
  SceneObject object;
  object.operation = operation;
  object.operands = std::move(operands);
  return object;
}

Scene sceneOf(std::vector<SceneObject> objects) {
  Scene scene;
  scene.objects = std::move(objects);
  return scene;
}

const auto sphere = std::make_shared<Sphere>();
const auto cube = std::make_shared<Cube>();

Transform at(double x, double y, double z) { return Transform::translate(Vec3(x, y, z)); }
Transform scaled(double s) { return Transform::scale(Vec3(s)); }

struct Crossing {
  Point3 point;
  Vec3 normal;
  bool entering;
  const SceneObject* object;
};

// Every surface along the ray, each found from a ray spawned off the last one (as the tracer
// continues a refracted ray of index 1).
std::vector<Crossing> crossings(const SceneIntersector& intersector, Ray ray) {
  std::vector<Crossing> result;
  SurfaceInteraction hit;
  while (result.size() < 64 && intersector.intersect(ray, infinity, hit)) {
    result.push_back({hit.point, hit.normal, glm::dot(hit.normal, ray.direction) < 0.0, hit.object});
    ray = spawnRay(hit, ray.direction);
  }
  return result;
}

void expectNear(const Vec3& a, const Vec3& b, double tolerance = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

// Entering and leaving alternate, starting entering and ending leaving: what refraction needs.
void expectAlternating(const std::vector<Crossing>& path, const char* where) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_EQ(path[i].entering, i % 2 == 0) << where << ": crossing " << i << " of " << path.size();
  }
  EXPECT_EQ(path.size() % 2, 0u) << where;
}

TEST(CsgTest, IntersectorTakesBooleans) {
  const Scene scene = sceneOf({boolean(Op::unionOf, {placed(sphere), placed(cube, at(3, 0, 0))})});
  EXPECT_NO_THROW(SceneIntersector{scene});
}

TEST(CsgTest, UnionOfOverlappingSpheresHasNoInnerSurfaces) {
  const Scene scene = sceneOf({boolean(Op::unionOf, {placed(sphere, at(-0.5, 0, 0)), placed(sphere, at(0.5, 0, 0))})});
  const SceneIntersector intersector(scene);
  const auto path = crossings(intersector, Ray{Point3(-5, 0, 0), Vec3(1, 0, 0)});
  ASSERT_EQ(path.size(), 2u);
  expectNear(path[0].point, Point3(-1.5, 0, 0));
  expectNear(path[0].normal, Vec3(-1, 0, 0));
  EXPECT_EQ(path[0].object, &scene.objects[0].operands[0]);
  expectNear(path[1].point, Point3(1.5, 0, 0));
  expectNear(path[1].normal, Vec3(1, 0, 0));
  EXPECT_EQ(path[1].object, &scene.objects[0].operands[1]);
}

TEST(CsgTest, IntersectionOfSpheresIsALens) {
  const Scene scene = sceneOf({boolean(Op::intersectionOf, {placed(sphere, at(-0.5, 0, 0)), placed(sphere, at(0.5, 0, 0))})});
  const SceneIntersector intersector(scene);
  const auto path = crossings(intersector, Ray{Point3(-5, 0, 0), Vec3(1, 0, 0)});
  ASSERT_EQ(path.size(), 2u);
  expectNear(path[0].point, Point3(-0.5, 0, 0));  // the right sphere's surface
  expectNear(path[0].normal, Vec3(-1, 0, 0));
  EXPECT_EQ(path[0].object, &scene.objects[0].operands[1]);
  expectNear(path[1].point, Point3(0.5, 0, 0));
  EXPECT_EQ(path[1].object, &scene.objects[0].operands[0]);
  // Off the lens (inside one sphere only): nothing.
  SurfaceInteraction hit;
  EXPECT_FALSE(intersector.intersect(Ray{Point3(-5, 0, 0.95), Vec3(1, 0, 0)}, infinity, hit));
}

TEST(CsgTest, DifferenceHoleNormalPointsIntoTheHole) {
  const Scene scene = sceneOf({boolean(Op::differenceOf, {placed(cube), placed(sphere, scaled(0.5))})});
  const SceneIntersector intersector(scene);
  const auto path = crossings(intersector, Ray{Point3(0, 0, 5), Vec3(0, 0, -1)});
  ASSERT_EQ(path.size(), 4u);
  const double z[] = {1.0, 0.5, -0.5, -1.0};
  const double nz[] = {1.0, -1.0, 1.0, -1.0};  // outward of the solid: into the hole at 0.5, -0.5
  for (int i = 0; i < 4; ++i) {
    expectNear(path[i].point, Point3(0, 0, z[i]));
    expectNear(path[i].normal, Vec3(0, 0, nz[i]));
  }
  expectAlternating(path, "through the hole");
  EXPECT_EQ(path[1].object, &scene.objects[0].operands[1]);  // the hole has the sphere's material
  EXPECT_EQ(path[0].object, &scene.objects[0].operands[0]);
}

TEST(CsgTest, NestedBooleans) {
  // (cube - sphere) + a small sphere in the hole; the same as cube - (sphere - small sphere).
  const Scene a = sceneOf({boolean(Op::unionOf, {boolean(Op::differenceOf, {placed(cube), placed(sphere, scaled(0.5))}),
                                                 placed(sphere, scaled(0.25))})});
  const Scene b = sceneOf({boolean(Op::differenceOf, {placed(cube), boolean(Op::differenceOf, {placed(sphere, scaled(0.5)),
                                                                                                placed(sphere, scaled(0.25))})})});
  const double z[] = {1.0, 0.5, 0.25, -0.25, -0.5, -1.0};
  const double nz[] = {1.0, -1.0, 1.0, -1.0, 1.0, -1.0};
  for (const Scene* scene : {&a, &b}) {
    const SceneIntersector intersector(*scene);
    const auto path = crossings(intersector, Ray{Point3(0, 0, 5), Vec3(0, 0, -1)});
    ASSERT_EQ(path.size(), 6u);
    for (int i = 0; i < 6; ++i) {
      expectNear(path[i].point, Point3(0, 0, z[i]));
      expectNear(path[i].normal, Vec3(0, 0, nz[i]));
    }
  }
}

TEST(CsgTest, RayStartingInsideABoolean) {
  const Scene scene = sceneOf({boolean(Op::differenceOf, {placed(cube), placed(sphere, scaled(0.5))})});
  const SceneIntersector intersector(scene);
  SurfaceInteraction hit;
  ASSERT_TRUE(intersector.intersect(Ray{Point3(0, 0, 0.75), Vec3(0, 0, -1)}, infinity, hit));
  expectNear(hit.point, Point3(0, 0, 0.5));
  expectNear(hit.normal, Vec3(0, 0, -1));  // leaving the solid into the hole
  ASSERT_TRUE(intersector.intersect(Ray{Point3(0, 0, 0.75), Vec3(0, 0, 1)}, infinity, hit));
  expectNear(hit.point, Point3(0, 0, 1));
  expectNear(hit.normal, Vec3(0, 0, 1));
  // From inside the hole: the hole's wall, facing the ray.
  ASSERT_TRUE(intersector.intersect(Ray{Point3(0, 0, 0), Vec3(0, 0, 1)}, infinity, hit));
  expectNear(hit.point, Point3(0, 0, 0.5));
  EXPECT_LT(glm::dot(hit.normal, Vec3(0, 0, 1)), 0.0);
  // tMax short of the first boundary: nothing.
  EXPECT_FALSE(intersector.intersect(Ray{Point3(0, 0, 0.75), Vec3(0, 0, -1)}, 0.2, hit));
}

TEST(CsgTest, SeamOfAUnionIsNoSurface) {
  // Two cubes sharing a face, placed with transforms that do not round alike.
  const Transform frame = at(0.3, -0.7, 0.1) * Transform::rotate(33.0, Vec3(1, 2, 3)) * scaled(0.1);
  const Scene scene = sceneOf({boolean(Op::unionOf, {placed(cube, frame * at(-1, 0, 0)), placed(cube, frame * at(1, 0, 0))})});
  const SceneIntersector intersector(scene);
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> across(-0.95, 0.95);
  int crossingSeam = 0;
  for (int i = 0; i < 2000; ++i) {
    // From the left cube's outside through the seam into the right one, in the frame.
    const Point3 from = frame.applyToPoint(Point3(-5, across(random), across(random)));
    const Point3 to = frame.applyToPoint(Point3(5, across(random), across(random)));
    const auto path = crossings(intersector, Ray{from, to - from});
    expectAlternating(path, "across the seam");
    if (path.size() == 2) ++crossingSeam;
  }
  EXPECT_GT(crossingSeam, 500);
}

TEST(CsgTest, RaysThroughTheCircleWhereTwoOperandsMeet) {
  // A cube minus a sphere centred on its top face: the sphere's surface meets the face in a
  // circle of radius 1. Rays aimed at points on that circle cross exactly where two surfaces
  // meet; the solid must still be entered and left in turn.
  const Scene scene = sceneOf({boolean(Op::differenceOf, {placed(cube, scaled(2)), placed(sphere, at(0, 0, 2))})});
  const SceneIntersector intersector(scene);
  std::mt19937_64 random(8);
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586);
  std::uniform_real_distribution<double> coordinate(-4.0, 4.0);
  for (int i = 0; i < 20000; ++i) {
    const double a = angle(random);
    const Point3 onCircle(std::cos(a), std::sin(a), 2.0);
    const Point3 from(coordinate(random), coordinate(random), 6.0 + coordinate(random));
    const auto path = crossings(intersector, Ray{from, onCircle - from});
    expectAlternating(path, "through the circle");
  }
}

TEST(CsgTest, CoplanarFaceOfASubtractedPartIsRemoved) {
  // The cube minus a cube standing on its top half, sharing the top face z = 1 (and the sides):
  // what is left is the bottom half; the shared top face shows nowhere. Both placed in a frame
  // that makes the two faces' t round differently.
  const Transform frame = at(0.1, 0.2, -0.3) * Transform::rotate(17.0, Vec3(3, 1, 2)) * scaled(0.3);
  const Scene scene = sceneOf({boolean(Op::differenceOf, {placed(cube, frame),
                                                          placed(cube, frame * at(0, 0, 1) * Transform::scale(Vec3(1.5, 1.5, 1)))})});
  const SceneIntersector intersector(scene);
  std::mt19937_64 random(9);
  std::uniform_real_distribution<double> across(-0.9, 0.9);
  for (int i = 0; i < 2000; ++i) {
    const Point3 from = frame.applyToPoint(Point3(across(random), across(random), 5.0));
    const Point3 to = frame.applyToPoint(Point3(across(random), across(random), -5.0));
    const auto path = crossings(intersector, Ray{from, to - from});
    ASSERT_EQ(path.size(), 2u) << i;
    const Point3 first = frame.inverted().applyToPoint(path[0].point);
    EXPECT_NEAR(first.z, 0.0, 1e-12);  // the subtracted cube's bottom face, flipped
    EXPECT_TRUE(path[0].entering);
    EXPECT_EQ(path[0].object, &scene.objects[0].operands[1]);
    expectAlternating(path, "coplanar");
  }
}

TEST(CsgTest, GlassDifferenceEntersAndLeavesInTurn) {
  // A glass sphere with a cylindrical bore and a spherical cavity, tumbled; random rays
  // through it alternate entering and leaving, as the tracer's interior stack needs.
  const auto cylinder = std::make_shared<TaperedCylinder>(1.0);
  const Transform frame = at(0.2, 0.1, 0.0) * Transform::rotate(41.0, Vec3(1, -1, 2));
  const Scene scene = sceneOf({boolean(Op::differenceOf,
                                       {placed(sphere, frame, 1.5),
                                        placed(cylinder, frame * at(0, 0, -2) * Transform::scale(Vec3(0.3, 0.3, 4)), 1.5),
                                        placed(sphere, frame * at(0.5, 0.3, 0.2) * scaled(0.3), 1.5),
                                        placed(std::make_shared<Torus>(), frame * scaled(0.9), 1.5)})});
  const SceneIntersector intersector(scene);
  std::mt19937_64 random(10);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  int long_paths = 0;
  for (int i = 0; i < 5000; ++i) {
    const Point3 from(4.0 * coordinate(random), 4.0 * coordinate(random), 4.0);
    const Point3 to(coordinate(random), coordinate(random), coordinate(random));
    const auto path = crossings(intersector, Ray{from, to - from});
    expectAlternating(path, "glass");
    for (const Crossing& c : path) EXPECT_EQ(c.object->material.speedOfLight, 1.0 / 1.5);
    if (path.size() >= 4) ++long_paths;
  }
  EXPECT_GT(long_paths, 500);
}

TEST(CsgTest, PlaneIsTheHalfSpaceBelowIt) {
  // The unit sphere cut by the plane z = 0: the lower hemisphere.
  const Scene scene = sceneOf({boolean(Op::intersectionOf, {placed(sphere), placed(std::make_shared<Plane>())})});
  const SceneIntersector intersector(scene);
  auto path = crossings(intersector, Ray{Point3(0.5, 0, -5), Vec3(0, 0, 1)});
  ASSERT_EQ(path.size(), 2u);
  EXPECT_NEAR(path[1].point.z, 0.0, 1e-15);
  expectNear(path[1].normal, Vec3(0, 0, 1));
  path = crossings(intersector, Ray{Point3(0.5, 0, 5), Vec3(0, 0, -1)});
  ASSERT_EQ(path.size(), 2u);
  expectNear(path[0].point, Point3(0.5, 0, 0));
  // Parallel to the plane below it: the sphere's surface; above it: nothing.
  SurfaceInteraction hit;
  EXPECT_TRUE(intersector.intersect(Ray{Point3(-5, 0, -0.5), Vec3(1, 0, 0)}, infinity, hit));
  EXPECT_FALSE(intersector.intersect(Ray{Point3(-5, 0, 0.5), Vec3(1, 0, 0)}, infinity, hit));
  // A plane minus a sphere: a floor with a dent; from above, the dent's bottom.
  const Scene floor = sceneOf({boolean(Op::differenceOf, {placed(std::make_shared<Plane>()), placed(sphere)})});
  const SceneIntersector floorIntersector(floor);
  ASSERT_TRUE(floorIntersector.intersect(Ray{Point3(0, 0, 5), Vec3(0, 0, -1)}, infinity, hit));
  expectNear(hit.point, Point3(0, 0, -1));
  expectNear(hit.normal, Vec3(0, 0, 1));
}

TEST(CsgTest, SquareContainsNothing) {
  const Scene scene = sceneOf({boolean(Op::unionOf, {placed(std::make_shared<Square>()), placed(sphere, at(5, 0, 0))}),
                               boolean(Op::differenceOf, {placed(cube, at(0, 5, 0)), placed(std::make_shared<Square>(), at(0, 5, 0))})});
  const SceneIntersector intersector(scene);
  SurfaceInteraction hit;
  EXPECT_FALSE(intersector.intersect(Ray{Point3(0, 0, 5), Vec3(0, 0, -1)}, infinity, hit));
  const auto path = crossings(intersector, Ray{Point3(0, 5, 5), Vec3(0, 0, -1)});
  ASSERT_EQ(path.size(), 2u);  // the cube, uncut
  expectNear(path[0].point, Point3(0, 5, 1));
}

// A closed triangle-mesh cube, [-1, 1]^3, two triangles a face, wound outwards.
std::shared_ptr<TriangleMesh> meshCube() {
  MeshData data;
  for (int i = 0; i < 8; ++i) data.positions.emplace_back(i & 1 ? 1.f : -1.f, i & 2 ? 1.f : -1.f, i & 4 ? 1.f : -1.f);
  const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    data.triangles.push_back({{q[0], q[1], q[2]}, {-1, -1, -1}});
    data.triangles.push_back({{q[0], q[2], q[3]}, {-1, -1, -1}});
  }
  return std::make_shared<TriangleMesh>(std::move(data));
}

TEST(CsgTest, MeshSolidThroughItsDiagonalEdges) {
  const auto mesh = meshCube();
  // Check the winding: the normal at the top face points up.
  ShapeHit top;
  ASSERT_TRUE(mesh->intersect(Ray{Point3(0.2, 0.1, 5), Vec3(0, 0, -1)}, 0.0, infinity, top));
  ASSERT_GT(top.geometricNormal.z, 0.0);
  const Scene scene = sceneOf({boolean(Op::differenceOf, {placed(mesh), placed(sphere, scaled(0.5))})});
  const SceneIntersector intersector(scene);
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> across(-0.9, 0.9);
  for (int i = 0; i < 2000; ++i) {
    // Through the faces' diagonals (every face's two triangles share one), and anywhere.
    const double u = across(random), v = across(random);
    const Point3 from = i % 2 ? Point3(u, u, 5) : Point3(u, v, 5);
    const Point3 to = i % 2 ? Point3(v, v, -5) : Point3(v, u, -5);
    const auto path = crossings(intersector, Ray{from, to - from});
    expectAlternating(path, "mesh");
    ASSERT_GE(path.size(), 2u);
  }
}

// Seven unit cubes in one mesh, centred at x = 0, 3, ..., 18: fourteen crossings along x,
// more than a leaf's batch of hits (csg.cpp: eight at a time).
std::shared_ptr<TriangleMesh> meshOfSevenCubes() {
  MeshData data;
  const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (std::uint32_t c = 0; c < 7; ++c) {
    const float x = 3.f * float(c);
    for (int i = 0; i < 8; ++i) data.positions.emplace_back(x + (i & 1 ? 1.f : -1.f), i & 2 ? 1.f : -1.f, i & 4 ? 1.f : -1.f);
    for (const auto& q : quads) {
      data.triangles.push_back({{8 * c + q[0], 8 * c + q[1], 8 * c + q[2]}, {-1, -1, -1}});
      data.triangles.push_back({{8 * c + q[0], 8 * c + q[2], 8 * c + q[3]}, {-1, -1, -1}});
    }
  }
  return std::make_shared<TriangleMesh>(std::move(data));
}

TEST(CsgTest, ALeafWithMoreHitsThanABatchKeepsEveryCrossing) {
  // The leaves' hits stay where their shapes wrote them, a batch after the other: the mesh's
  // second batch and the sphere's hits must not take the place of the mesh's first hits.
  const auto mesh = meshOfSevenCubes();
  for (const Op op : {Op::unionOf, Op::differenceOf}) {
    const Scene scene = sceneOf({boolean(op, {placed(mesh), placed(sphere, at(24, 0, 0))})});
    const SceneObject& meshObject = scene.objects[0].operands[0];
    const SceneObject& sphereObject = scene.objects[0].operands[1];
    const CsgTree tree(scene.objects[0]);
    std::mt19937_64 random(op == Op::unionOf ? 5 : 6);
    std::uniform_real_distribution<double> across(-0.8, 0.8), start(-9.0, 9.5);
    for (int i = 0; i < 500; ++i) {
      // Along +x, off the faces' diagonals, from before the first cube or from a gap or a cube.
      const double y = across(random), z = across(random), x0 = start(random);
      if (std::abs(std::abs(y) - std::abs(z)) < 1e-3) continue;
      const Ray ray{Point3(x0, y, z), Vec3(1, 0, 0)};
      std::vector<CsgSpanEnds> expected;
      for (int c = 0; c < 7; ++c) {
        const double in = 3.0 * c - 1.0 - x0, out = 3.0 * c + 1.0 - x0;
        if (out > 0.0) expected.push_back({in > 0.0 ? in : -infinity, out, in > 0.0 ? &meshObject : nullptr, &meshObject});
      }
      const double sphereHalf = std::sqrt(1.0 - y * y - z * z);
      if (op == Op::unionOf && y * y + z * z < 1.0) {
        expected.push_back({24.0 - sphereHalf - x0, 24.0 + sphereHalf - x0, &sphereObject, &sphereObject});
      }
      const std::vector<CsgSpanEnds> spans = tree.spans(ray);
      ASSERT_EQ(spans.size(), expected.size()) << "from x = " << x0;
      for (std::size_t s = 0; s < spans.size(); ++s) {
        if (expected[s].tIn == -infinity) {
          EXPECT_EQ(spans[s].tIn, -infinity);
        } else {
          EXPECT_NEAR(spans[s].tIn, expected[s].tIn, 1e-6);
        }
        EXPECT_NEAR(spans[s].tOut, expected[s].tOut, 1e-6);
        EXPECT_EQ(spans[s].objectIn, expected[s].objectIn);
        EXPECT_EQ(spans[s].objectOut, expected[s].objectOut);
      }
      // The nearest hit is the first span's first end, with that end's own hit.
      CsgHit hit;
      ASSERT_TRUE(tree.intersect(ray, infinity, hit));
      const double t = expected[0].tIn > 0.0 ? expected[0].tIn : expected[0].tOut;
      EXPECT_EQ(hit.object, &meshObject);
      EXPECT_NEAR(hit.hit.t, t, 1e-6);
      expectNear(hit.hit.point, ray.origin + t * ray.direction, 1e-6);
    }
  }
}

TEST(CsgTest, TangentRayAndEdgeRayMeetNothingInside) {
  // A ray along a cube's edge, or tangent to a sphere, makes no span of the intersection.
  const Scene scene = sceneOf({boolean(Op::intersectionOf, {placed(cube), placed(sphere, at(0, 0, 0))})});
  const CsgTree tree(scene.objects[0]);
  EXPECT_TRUE(tree.spans(Ray{Point3(-5, 0, 1), Vec3(1, 0, 0)}).size() <= 1);
  const Scene spheres = sceneOf({boolean(Op::unionOf, {placed(sphere), placed(sphere, at(3, 0, 0))})});
  const CsgTree pair(spheres.objects[0]);
  const auto spans = pair.spans(Ray{Point3(-5, 1, 0), Vec3(1, 0, 0)});  // tangent to both
  for (const CsgSpanEnds& span : spans) EXPECT_GT(span.tOut - span.tIn, 0.0);
  EXPECT_TRUE(pair.spans(Ray{Point3(-5, 0, 0), Vec3(1, 0, 0)}).size() == 2);
}

// A Boolean does not ask an operand's box when it holds its parent's (an intersection's
// operands, a difference's first one): RayBoxTest's verdict is monotone in the box, so a ray
// the parent's box lets through passes a box holding it. Random boxes and rays, with the
// test's special cases: direction components of 0 and -0 (infinite reciprocals), origins in
// a box's planes (0 * infinity), components whose reciprocal overflows, infinite planes.
TEST(CsgTest, ABoxHoldingAnotherIsMetByEveryRayThatMeetsTheOther) {
  std::mt19937_64 random(20261218);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0), unit(0.0, 1.0);
  const auto component = [&](double value) {
    const double choice = unit(random);
    if (choice < 0.08) return 0.0;
    if (choice < 0.16) return -0.0;
    if (choice < 0.20) return std::copysign(1e-310, value);
    return value;
  };
  int met = 0, widerOnly = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    Bounds3 box;
    box.lower = Point3(coordinate(random), coordinate(random), coordinate(random));
    box.upper = box.lower + Vec3(unit(random), unit(random), unit(random)) * 2.0;
    Bounds3 wider = box;
    for (int axis = 0; axis < 3; ++axis) {
      const double lowerChoice = unit(random), upperChoice = unit(random);
      if (lowerChoice < 0.1) wider.lower[axis] = -infinity;
      else if (lowerChoice < 0.6) wider.lower[axis] -= unit(random);
      if (upperChoice < 0.1) wider.upper[axis] = infinity;
      else if (upperChoice < 0.6) wider.upper[axis] += unit(random);
    }
    Ray ray{Point3(coordinate(random), coordinate(random), coordinate(random)),
            Vec3(component(coordinate(random)), component(coordinate(random)), component(coordinate(random)))};
    // Now and then the origin in one of the box's planes, or the wider box's.
    const int axis = int(unit(random) * 3.0);
    const double onPlane = unit(random);
    if (onPlane < 0.1) ray.origin[axis] = box.lower[axis];
    else if (onPlane < 0.2) ray.origin[axis] = box.upper[axis];
    else if (onPlane < 0.25 && std::isfinite(wider.lower[axis])) ray.origin[axis] = wider.lower[axis];
    const RayBoxTest test(ray);
    const bool meetsBox = test.meets(box, 0.0, infinity);
    const bool meetsWider = test.meets(wider, 0.0, infinity);
    if (meetsBox) {
      ++met;
      EXPECT_TRUE(meetsWider) << "trial " << trial;
    } else if (meetsWider) {
      ++widerOnly;
    }
  }
  EXPECT_GT(met, 5000);
  EXPECT_GT(widerOnly, 10000);
}

// Where an operand's box does not hold its parent's (a union's operands, a difference's
// subtracted ones), a ray missing it does not test the operand's shape: the statistics count
// only the operands whose boxes the ray meets (and would count the other too if its box were
// taken for met).
TEST(CsgTest, AnOperandWhoseBoxDoesNotHoldItsParentsIsTestedOnlyWhereItsBoxIsMet) {
  const Ray down{Point3(0, 0, 5), Vec3(0, 0, -1)};  // through the unit sphere and cube at 0 only
  const auto testsOf = [&](const SceneObject& object) {
    threadCounters() = ThreadCounters{};
    CsgHit hit;
    EXPECT_TRUE(CsgTree(object).intersect(down, infinity, hit));
    return threadCounters().intersectionTests;
  };
  const SceneObject pair = boolean(Op::unionOf, {placed(sphere), placed(cube, at(5, 0, 0))});
  auto tests = testsOf(pair);
  EXPECT_GT(tests[shapeKindId(ShapeKind::sphere)], 0u);
  EXPECT_EQ(tests[shapeKindId(ShapeKind::cube)], 0u);  // its box is not met
  const SceneObject bitten = boolean(Op::differenceOf, {placed(cube), placed(sphere, at(5, 0, 0))});
  tests = testsOf(bitten);
  EXPECT_GT(tests[shapeKindId(ShapeKind::cube)], 0u);
  EXPECT_EQ(tests[shapeKindId(ShapeKind::sphere)], 0u);
  // An intersection's operands hold its box: both are tested.
  const SceneObject lens = boolean(Op::intersectionOf, {placed(sphere), placed(cube, scaled(0.9))});
  tests = testsOf(lens);
  EXPECT_GT(tests[shapeKindId(ShapeKind::sphere)], 0u);
  EXPECT_GT(tests[shapeKindId(ShapeKind::cube)], 0u);
  threadCounters() = ThreadCounters{};
}

TEST(CsgTest, BoundsOfBooleans) {
  const SceneObject lens = boolean(Op::intersectionOf, {placed(sphere, at(-0.5, 0, 0)), placed(sphere, at(0.5, 0, 0))});
  const Bounds3 b = worldBoundsOf(lens);
  EXPECT_EQ(b.lower, Point3(-0.5, -1, -1));
  EXPECT_EQ(b.upper, Point3(0.5, 1, 1));
  // A plane as an operand is its half-space: the hemisphere's box reaches down to -1.
  const SceneObject hemisphere = boolean(Op::intersectionOf, {placed(std::make_shared<Plane>()), placed(sphere)});
  EXPECT_EQ(worldBoundsOf(hemisphere).lower, Point3(-1, -1, -1));
  EXPECT_EQ(worldBoundsOf(hemisphere).upper, Point3(1, 1, 0));
  const SceneObject apart = boolean(Op::intersectionOf, {placed(sphere), placed(sphere, at(5, 0, 0))});
  EXPECT_TRUE(worldBoundsOf(apart).empty());
}

}  // namespace
}  // namespace hillray
