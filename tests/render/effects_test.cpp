// The Whitted tracer's secondary rays: analytic reflection and refraction colours, total
// internal reflection, the depth and weight cut-offs, Hill's thresholds, POV-Ray's
// straight-through rays and interior stack; the checkerboard; the effect sets and the render
// statistics; thread-count, effect-path and mirroring invariance.
#include "render/effects.hpp"
#include "render/render_statistics.hpp"
#include "render/renderer.hpp"
#include "render/shapes/cube.hpp"
#include "render/shapes/sphere.hpp"
#include "render/textures/checkerboard.hpp"
#include "render/whitted.hpp"

#include "tests/render/render_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <string_view>

namespace hillray {
namespace {

using testing_support::expectNear;
using testing_support::object;

// Emits `e` and nothing else (no ambient, no diffuse): colours become sums of known terms.
Material glowing(const Color& e) {
  Material m;
  m.ambient = Color(0.0);
  m.diffuse = Color(0.0);
  m.emissive = e;
  return m;
}

// Traces one camera ray through the live-effects tracer, with the statistics of that ray.
struct OneRay {
  Color colour;
  ThreadCounters counters;
};

template <Effects E>
OneRay traceWith(const Scene& scene, const Ray& ray) {
  const SceneIntersector intersector(scene);
  const WhittedTracer<E> tracer(scene, intersector);
  threadCounters() = ThreadCounters{};
  OneRay result;
  result.colour = tracer.radiance(ray);
  result.counters = threadCounters();
  return result;
}

OneRay traceAll(const Scene& scene, const Ray& ray) { return traceWith<allEffects>(scene, ray); }

const Color background(0.1, 0.2, 0.3);

Scene emptyScene() {
  Scene scene;
  scene.settings.background = background;
  return scene;
}

// A mirror slab with its top face at z = 0 under a ray coming straight down.
Scene mirrorUnderAGlowingSphere(double reflectivity) {
  Scene scene = emptyScene();
  Material mirror = glowing(Color(0.01, 0.02, 0.03));
  mirror.reflectivity = reflectivity;
  scene.objects.push_back(object(std::make_shared<Cube>(),
                                 Transform::translate({0, 0, -1}) * Transform::scale({5, 5, 1}), mirror));
  // Behind the camera: only the reflected ray can see it.
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform::translate({0, 0, 20}),
                                 glowing(Color(0.5, 0.25, 0.125))));
  return scene;
}

TEST(ReflectionTest, MirrorAddsReflectivityTimesWhatItSees) {
  const Scene scene = mirrorUnderAGlowingSphere(0.8);
  const OneRay r = traceAll(scene, Ray{{0, 0, 5}, {0, 0, -1}});
  expectNear(r.colour, Color(0.01, 0.02, 0.03) + 0.8 * Color(0.5, 0.25, 0.125));
  EXPECT_EQ(r.counters.rays[int(RayKind::reflected)], 1u);
}

TEST(ReflectionTest, ReflectedRayLeavingTheSceneSeesTheBackground) {
  Scene scene = mirrorUnderAGlowingSphere(0.8);
  scene.objects.pop_back();
  expectNear(traceAll(scene, Ray{{0, 0, 5}, {0, 0, -1}}).colour,
             Color(0.01, 0.02, 0.03) + 0.8 * background);
}

TEST(ReflectionTest, MirrorDirectionAtAnAngle) {
  // 45 degrees onto the mirror: the reflected ray goes up and to +x, into a sphere there.
  Scene scene = mirrorUnderAGlowingSphere(0.8);
  scene.objects.back().worldFromObject = Transform::translate({4, 0, 4}) * Transform::scale({0.2, 0.2, 0.2});
  const Vec3 d = glm::normalize(Vec3(1, 0, -1));
  expectNear(traceAll(scene, Ray{{-2, 0, 2}, d}).colour,
             Color(0.01, 0.02, 0.03) + 0.8 * Color(0.5, 0.25, 0.125));
}

TEST(ReflectionTest, ReflectivityAtTheThresholdSpawnsNoRay) {
  // Hill: a mirror ray only where reflectivity > minReflectivity (default 0.5).
  const Scene scene = mirrorUnderAGlowingSphere(0.5);
  EXPECT_FALSE(liveEffects(scene, true, 3).has(Effects::reflection));
  const OneRay r = traceAll(scene, Ray{{0, 0, 5}, {0, 0, -1}});
  expectNear(r.colour, Color(0.01, 0.02, 0.03));
  EXPECT_EQ(r.counters.rays[int(RayKind::reflected)], 0u);
}

// Two facing mirrors (faces at x = -1 and x = 1), a ray bouncing between them for ever.
Scene facingMirrors(double reflectivity, int maxDepth) {
  Scene scene = emptyScene();
  scene.settings.maxRecursionDepth = maxDepth;
  Material mirror = glowing(Color(0.1, 0.05, 0.02));
  mirror.reflectivity = reflectivity;
  scene.objects.push_back(object(std::make_shared<Cube>(), Transform::translate({-2, 0, 0}), mirror));
  scene.objects.push_back(object(std::make_shared<Cube>(), Transform::translate({2, 0, 0}), mirror));
  return scene;
}

Color geometricSum(const Color& e, double r, int terms) {
  Color sum(0.0);
  double factor = 1.0;
  for (int i = 0; i < terms; ++i, factor *= r) sum += factor * e;
  return sum;
}

TEST(DepthTest, ARayAtMaxRecursionDepthSpawnsNothing) {
  // The primary ray is depth 0 and meets the first mirror; the ray at depth 3 meets the
  // fourth and spawns nothing: 3 mirror rays, 4 surfaces (POV-Ray: max_trace_level 4).
  const OneRay r = traceAll(facingMirrors(0.9, 3), Ray{{0, 0, 0}, {1, 0, 0}});
  expectNear(r.colour, geometricSum(Color(0.1, 0.05, 0.02), 0.9, 4));
  EXPECT_EQ(r.counters.rays[int(RayKind::reflected)], 3u);
  EXPECT_EQ(r.counters.depthCutoffs, 1u);
  EXPECT_EQ(r.counters.maxLevel, 4);
}

TEST(DepthTest, DepthZeroTracesNoSecondaryRays) {
  const Scene scene = facingMirrors(0.9, 0);
  EXPECT_FALSE(liveEffects(scene, true, 0).has(Effects::reflection));
  const OneRay r = traceAll(scene, Ray{{0, 0, 0}, {1, 0, 0}});
  expectNear(r.colour, Color(0.1, 0.05, 0.02));
  EXPECT_EQ(r.counters.rays[int(RayKind::reflected)], 0u);
}

TEST(WeightTest, RaysBelowOneIn255AreNotTraced) {
  // Weights 0.6^k: 0.6^10 = 0.0060 is traced, 0.6^11 = 0.0036 < 1/255 is not.
  const OneRay r = traceAll(facingMirrors(0.6, 50), Ray{{0, 0, 0}, {1, 0, 0}});
  EXPECT_EQ(r.counters.rays[int(RayKind::reflected)], 10u);
  EXPECT_EQ(r.counters.weightCutoffs, 1u);
  EXPECT_EQ(r.counters.depthCutoffs, 0u);
  expectNear(r.colour, geometricSum(Color(0.1, 0.05, 0.02), 0.6, 11));
}

// A glass slab |z| <= 1, wide in x and y.
Scene glassSlab(double transparency, double speedOfLight) {
  Scene scene = emptyScene();
  Material glass = glowing(Color(0.0));
  glass.transparency = transparency;
  glass.speedOfLight = speedOfLight;
  scene.objects.push_back(object(std::make_shared<Cube>(), Transform::scale({10, 10, 1}), glass));
  return scene;
}

TEST(RefractionTest, NormalIncidenceThroughASlab) {
  Scene scene = glassSlab(0.8, 1.0 / 1.5);
  scene.objects[0].material.emissive = Color(0.01, 0.02, 0.04);
  const OneRay r = traceAll(scene, Ray{{0, 0, 5}, {0, 0, -1}});
  const Color e = scene.objects[0].material.emissive;
  expectNear(r.colour, e + 0.8 * (e + 0.8 * background));
  EXPECT_EQ(r.counters.rays[int(RayKind::refracted)], 2u);
}

TEST(RefractionTest, ObliqueRayIsShiftedBySnellsLaw) {
  // In at 45 degrees: inside at asin(sin 45 / 1.5), out again at 45 degrees, displaced. A
  // small glowing target sits where the displaced ray passes (the undisplaced one misses it).
  Scene scene = glassSlab(0.8, 1.0 / 1.5);
  const double inside = std::asin(std::sin(std::numbers::pi / 4) / 1.5);
  const double x = 2.0 * std::tan(inside) + 2.0;  // at z = -3
  scene.objects.push_back(object(std::make_shared<Sphere>(),
                                 Transform::translate({x, 0, -3}) * Transform::scale({0.05, 0.05, 0.05}),
                                 glowing(Color(1.0, 0.5, 0.25))));
  const Vec3 d = glm::normalize(Vec3(1, 0, -1));
  const OneRay r = traceAll(scene, Ray{Point3(0, 0, 1) - 2.0 * d, d});
  expectNear(r.colour, 0.8 * 0.8 * Color(1.0, 0.5, 0.25));
}

TEST(RefractionTest, TransparencyAtTheThresholdSpawnsNoRay) {
  const Scene scene = glassSlab(0.5, 1.0 / 1.5);
  EXPECT_FALSE(liveEffects(scene, true, 3).has(Effects::refraction));
  const OneRay r = traceAll(scene, Ray{{0, 0, 5}, {0, 0, -1}});
  expectNear(r.colour, Color(0.0));
  EXPECT_EQ(r.counters.rays[int(RayKind::refracted)], 0u);
}

TEST(RefractionTest, IndexOneGoesStraightOnWithoutCountingALevel) {
  // A sphere of index 1: the ray goes straight through, and the surfaces it meets inside and
  // beyond add no level (POV-Ray's continued rays): even at depth 1 the background is seen.
  Scene scene = emptyScene();
  scene.settings.maxRecursionDepth = 1;
  Material clear = glowing(Color(0.02, 0.01, 0.03));
  clear.transparency = 0.8;
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform(), clear));
  const Color e = clear.emissive;
  const OneRay straight = traceAll(scene, Ray{{0.3, 0.1, 5}, {0, 0, -1}});
  expectNear(straight.colour, e + 0.8 * (e + 0.8 * background));
  EXPECT_EQ(straight.counters.rays[int(RayKind::transmitted)], 2u);
  EXPECT_EQ(straight.counters.rays[int(RayKind::refracted)], 0u);

  // Glass of index 1.5 at the same depth: the ray leaving the sphere is not spawned.
  scene.objects[0].material.speedOfLight = 1.0 / 1.5;
  const OneRay bent = traceAll(scene, Ray{{0.3, 0.1, 5}, {0, 0, -1}});
  expectNear(bent.colour, e + 0.8 * e);
  EXPECT_EQ(bent.counters.rays[int(RayKind::refracted)], 1u);
}

TEST(TotalInternalReflectionTest, GlassBarBouncesTheRayAndAddsItUnfiltered) {
  // A bar |x| <= 3, |z| <= 1 of index 1.5. A ray enters its +x face at 80 degrees from the
  // normal, runs inside at 41.0 degrees to it, so meets the bottom and then the top at 49.0
  // degrees, beyond the critical 41.8: two total internal reflections; then it leaves through
  // the -x face. Every surface glows e; the TIR rays add their colour unfiltered:
  //   entry: e + T (TIR1),  TIR1: e + TIR2,  TIR2: e + exit,  exit: e + T background.
  Scene scene = emptyScene();
  scene.settings.maxRecursionDepth = 5;
  Material glass = glowing(Color(0.01, 0.02, 0.03));
  glass.transparency = 0.8;
  glass.speedOfLight = 1.0 / 1.5;
  scene.objects.push_back(object(std::make_shared<Cube>(), Transform::scale({3, 3, 1}), glass));
  const double incidence = 80.0 * std::numbers::pi / 180.0;
  const Vec3 d(-std::cos(incidence), 0.0, -std::sin(incidence));
  const OneRay r = traceAll(scene, Ray{Point3(3, 0, 0.9) - d, d});
  const Color e = glass.emissive;
  expectNear(r.colour, e + 0.8 * (3.0 * e + 0.8 * background));
  EXPECT_EQ(r.counters.rays[int(RayKind::internallyReflected)], 2u);
  EXPECT_EQ(r.counters.rays[int(RayKind::refracted)], 2u);

  // With a reflectivity above the threshold the entry adds a mirror ray, the TIR surface
  // does not (its mirror ray is the TIR ray). At depth 2 the path ends at the second TIR
  // surface: entry: e + r background + T (TIR1),  TIR1: e + (TIR2: e).
  scene.objects[0].material.reflectivity = 0.6;
  scene.settings.maxRecursionDepth = 2;
  const OneRay mirrored = traceAll(scene, Ray{Point3(3, 0, 0.9) - d, d});
  expectNear(mirrored.colour, e + 0.6 * background + 0.8 * (2.0 * e));
  EXPECT_EQ(mirrored.counters.rays[int(RayKind::internallyReflected)], 1u);
  EXPECT_EQ(mirrored.counters.rays[int(RayKind::reflected)], 1u);
}

TEST(InteriorStackTest, IndexRatiosOfNestedAndOverlappingObjects) {
  Scene scene;
  Material a, b;
  a.speedOfLight = 1.0 / 1.5;
  b.speedOfLight = 1.0 / 1.2;
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform(), a));
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform(), b));
  const SceneObject* A = &scene.objects[0];
  const SceneObject* B = &scene.objects[1];
  InteriorStack stack;
  EXPECT_DOUBLE_EQ(crossSurface(stack, A), 1.0 / 1.5);  // air into A
  EXPECT_DOUBLE_EQ(crossSurface(stack, B), 1.5 / 1.2);  // A into B
  EXPECT_DOUBLE_EQ(crossSurface(stack, B), 1.2 / 1.5);  // B back into A
  EXPECT_DOUBLE_EQ(crossSurface(stack, A), 1.5);        // A into the air
  EXPECT_TRUE(stack.empty());
  // Overlapping: in A, into B, then out of A while still in B.
  crossSurface(stack, A);
  crossSurface(stack, B);
  EXPECT_DOUBLE_EQ(crossSurface(stack, A), 1.5 / 1.2);
  ASSERT_EQ(stack.size(), 1);
  EXPECT_EQ(stack.innermost(), B);
}

TEST(InteriorStackTest, CameraInteriorsAreTheTransparentSolidsHoldingTheEye) {
  Scene scene;
  Material glass, water, opaque;
  glass.transparency = 0.8;
  glass.speedOfLight = 1.0 / 1.5;
  water.transparency = 0.9;
  water.speedOfLight = 0.75;
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform::scale(Vec3(3.0)), water));
  scene.objects.push_back(object(std::make_shared<Cube>(), Transform::translate({0.5, 0, 0}), glass));
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform::scale(Vec3(5.0)), opaque));
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform::translate({8, 0, 0}), glass));

  // In the water sphere and the glass cube (scene order: the cube innermost); the opaque
  // sphere holds it too, but does not refract; the far glass sphere does not hold it.
  const InteriorStack both = interiorsAround(scene, Point3(0.2, 0.1, 0.3));
  ASSERT_EQ(both.size(), 2);
  EXPECT_TRUE(both.contains(&scene.objects[0]));
  EXPECT_EQ(both.innermost(), &scene.objects[1]);
  const InteriorStack waterOnly = interiorsAround(scene, Point3(-2, 0, 0));
  ASSERT_EQ(waterOnly.size(), 1);
  EXPECT_EQ(waterOnly.innermost(), &scene.objects[0]);
  EXPECT_TRUE(interiorsAround(scene, Point3(0, 4, 0)).empty());
  // On the cube's face counts as outside the cube.
  EXPECT_EQ(interiorsAround(scene, Point3(1.5, 0.2, 0.1)).size(), 1);
}

TEST(CheckerboardTest, CellsAndParameters) {
  const Checkerboard unit;
  EXPECT_EQ(unit.value({0.5, 0.5, 0.5}), 1.0);
  EXPECT_EQ(unit.value({1.5, 0.5, 0.5}), 0.5);
  EXPECT_EQ(unit.value({-0.5, 0.5, 0.5}), 0.5);
  EXPECT_EQ(unit.value({-0.5, -0.5, 0.5}), 1.0);
  EXPECT_EQ(unit.value({-0.5, -0.5, -0.5}), 0.5);
  // POV-Ray's tolerance: a point less than 1e-10 cells below a boundary is in the cell above.
  EXPECT_EQ(unit.value({0.5, 0.5, 1.0 - 0.5e-10}), 0.5);
  EXPECT_EQ(unit.value({0.5, 0.5, 1.0 - 2e-10}), 1.0);
  EXPECT_EQ(unit.value({0.5, 0.5, -0.5e-10}), 1.0);
  EXPECT_EQ(unit.value({0.5, 0.5, -2e-10}), 0.5);

  const Checkerboard sized = Checkerboard::fromParameters({0.25, 0.1});
  EXPECT_EQ(sized.cellSize, Vec3(0.25));
  EXPECT_EQ(sized.oddFactor, 0.1);
  EXPECT_EQ(sized.value({0.3, 0.1, 0.1}), 0.1);
  const Checkerboard boxes = Checkerboard::fromParameters({1, 2, 3});
  EXPECT_EQ(boxes.cellSize, Vec3(1, 2, 3));
  EXPECT_EQ(Checkerboard::fromParameters({-1.0}).cellSize, Vec3(1.0));  // invalid: ignored
  EXPECT_EQ(Checkerboard::fromParameters({1, 1, 1, 0.0}).oddFactor, 0.0);
}

TEST(CheckerboardTest, ScalesAmbientAndDiffuseOnATurnedCube) {
  // A cube turned and scaled: its face z = 1 lies on a cell boundary; the colour is that of
  // the cells on the boundary's upper side, in front of the face, everywhere (no flicker with
  // rounding), as POV-Ray's checker shows it; 2 x 2 cells on the face.
  Scene scene = emptyScene();
  scene.settings.globalAmbient = Color(1.0);
  Material m;
  m.ambient = Color(0.4, 0.2, 0.1);
  m.diffuse = Color(0.0);
  m.texture = checkerboardTexture;
  const Transform place = Transform::translate({0.3, -0.2, 0.1}) * Transform::rotate(37, {1, 2, 3}) *
                          Transform::scale({1.7, 0.9, 1.3});
  scene.objects.push_back(object(std::make_shared<Cube>(), place, m));
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> within(-0.98, 0.98);
  for (int i = 0; i < 200; ++i) {
    const Point3 objectPoint(within(random), within(random), 1.0);
    const Point3 p = place.applyToPoint(objectPoint);
    const Vec3 outward = glm::normalize(place.applyToNormal({0, 0, 1}));
    const Color c = traceAll(scene, Ray{p + 3.0 * outward, -outward}).colour;
    // Cells in front of the face: z index 1; parity of floor(x) + floor(y) + 1.
    const bool odd =
        std::fmod(std::floor(objectPoint.x) + std::floor(objectPoint.y) + 1.0, 2.0) != 0.0;
    expectNear(c, odd ? 0.5 * m.ambient : m.ambient, 1e-12);
  }
}

TEST(EffectsTest, LiveEffectsFollowTheScene) {
  Scene scene = emptyScene();
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform(), Material{}));
  EXPECT_EQ(liveEffects(scene, true, 3), Effects{});
  scene.lights.push_back(PointLight{{0, 5, 0}, Color(1.0)});
  EXPECT_EQ(liveEffects(scene, true, 3), Effects{Effects::shadows});
  EXPECT_EQ(liveEffects(scene, false, 3), Effects{});
  scene.objects[0].material.specular = Color(0.0, 0.1, 0.0);
  scene.objects[0].material.reflectivity = 0.7;
  scene.objects[0].material.transparency = 0.7;
  scene.objects[0].material.texture = -1;
  EXPECT_EQ(liveEffects(scene, true, 3), allEffects);
  EXPECT_EQ(liveEffects(scene, true, 0),
            Effects{Effects::shadows | Effects::specular | Effects::texture});
  EXPECT_EQ(effectNames(allEffects), "shadows reflection refraction specular texture");
  EXPECT_EQ(effectNames(Effects{}), "none");
}

// Everything at once: lights, shadows through glass, mirrors, glass of two indices, a
// checkerboard, highlights.
Scene everythingScene() {
  Scene scene;
  scene.settings.background = Color(0.1, 0.15, 0.4);
  scene.settings.globalAmbient = Color(0.2);
  scene.settings.maxRecursionDepth = 4;
  scene.camera = CameraSpec{{0, 2, 7}, {0, 0.7, 0}, {0, 1, 0}, 45};
  scene.lights.push_back(PointLight{{4, 8, 6}, Color(0.7)});
  scene.lights.push_back(PointLight{{-6, 5, 3}, Color(0.35)});
  Material floor;
  floor.ambient = Color(0.2);
  floor.diffuse = Color(0.5, 0.5, 0.45);
  floor.reflectivity = 0.6;
  floor.texture = checkerboardTexture;
  floor.textureParameters = {0.5};
  scene.objects.push_back(object(std::make_shared<Cube>(),
                                 Transform::translate({0, -0.25, 0}) * Transform::scale({5, 0.25, 5}), floor));
  Material mirror;
  mirror.ambient = Color(0.05);
  mirror.diffuse = Color(0.1);
  mirror.specular = Color(0.8);
  mirror.specularExponent = 60;
  mirror.reflectivity = 0.9;
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform::translate({-1.4, 1, -1}), mirror));
  Material glass;
  glass.ambient = Color(0.02);
  glass.diffuse = Color(0.1);
  glass.specular = Color(0.7);
  glass.specularExponent = 80;
  glass.transparency = 0.8;
  glass.speedOfLight = 1.0 / 1.5;
  scene.objects.push_back(object(std::make_shared<Sphere>(),
                                 Transform::translate({1.2, 0.8, 0.6}) * Transform::scale({0.8, 0.8, 0.8}), glass));
  glass.speedOfLight = 1.0;
  scene.objects.push_back(object(std::make_shared<Cube>(),
                                 Transform::translate({0.1, 0.6, -1.9}) * Transform::rotate(35, {0, 1, 0}) *
                                     Transform::scale({0.55, 0.55, 0.55}),
                                 glass));
  return scene;
}

RenderSettings smallRender(int threads) {
  RenderSettings settings;
  settings.width = 70;
  settings.height = 45;
  settings.threads = threads;
  return settings;
}

TEST(EffectsTest, ImageIsTheSameForOneAndThreeThreadsWithEveryEffect) {
  const Scene scene = everythingScene();
  ASSERT_EQ(liveEffects(scene, true, scene.settings.maxRecursionDepth), allEffects);
  RenderStatistics oneStats, threeStats;
  RenderSettings settings = smallRender(1);
  settings.statistics = &oneStats;
  const Image one = renderScene(scene, settings);
  settings = smallRender(3);
  settings.statistics = &threeStats;
  const Image three = renderScene(scene, settings);
  EXPECT_EQ(one.pixels, three.pixels);
  EXPECT_EQ(oneStats.counters.rays, threeStats.counters.rays);
  EXPECT_EQ(oneStats.counters.intersectionTests, threeStats.counters.intersectionTests);
  EXPECT_GT(oneStats.rays(RayKind::reflected), 0u);
  EXPECT_GT(oneStats.rays(RayKind::refracted), 0u);
  EXPECT_GT(oneStats.rays(RayKind::transmitted), 0u);
  EXPECT_EQ(oneStats.rays(RayKind::primary), 70u * 45u);
}

TEST(EffectsTest, TheLiveEffectsPathGivesTheAllEffectsImage) {
  // Scenes calling for some effects only: the specialised tracer must not change a bit.
  std::vector<Scene> scenes;
  Scene s = everythingScene();
  scenes.push_back(s);
  for (SceneObject& o : s.objects) o.material.transparency = 0.0;
  scenes.push_back(s);  // no refraction
  for (SceneObject& o : s.objects) o.material.reflectivity = 0.0;
  scenes.push_back(s);  // no secondary rays
  for (SceneObject& o : s.objects) o.material.texture = 0;
  scenes.push_back(s);
  s.lights.clear();
  scenes.push_back(s);  // no lights
  for (const Scene& scene : scenes) {
    RenderSettings settings = smallRender(2);
    const Image live = renderScene(scene, settings);
    settings.allEffectsPath = true;
    const Image all = renderScene(scene, settings);
    EXPECT_EQ(live.pixels, all.pixels);
  }
}

TEST(StatisticsTest, RaysOnlyOfTheKindsTheSceneCallsFor) {
  RenderStatistics stats;
  RenderSettings settings = smallRender(2);
  settings.statistics = &stats;

  Scene scene = everythingScene();
  for (SceneObject& o : scene.objects) o.material.reflectivity = 0.0;
  renderScene(scene, settings);
  EXPECT_EQ(stats.rays(RayKind::reflected), 0u) << "no mirrors";
  EXPECT_GT(stats.rays(RayKind::refracted), 0u);
  EXPECT_FALSE(stats.effects.has(Effects::reflection));

  for (SceneObject& o : scene.objects) o.material.transparency = 0.0;
  renderScene(scene, settings);
  EXPECT_EQ(stats.rays(RayKind::refracted), 0u) << "no transparency";
  EXPECT_EQ(stats.rays(RayKind::transmitted), 0u);
  EXPECT_EQ(stats.rays(RayKind::internallyReflected), 0u);
  EXPECT_GT(stats.rays(RayKind::shadow), 0u);

  settings.shadows = false;
  renderScene(scene, settings);
  EXPECT_EQ(stats.rays(RayKind::shadow), 0u) << "--no-shadows";
  settings.shadows = true;

  scene.lights.clear();
  renderScene(scene, settings);
  EXPECT_EQ(stats.rays(RayKind::shadow), 0u) << "no lights";
  EXPECT_EQ(stats.effects, Effects{Effects::texture});
}

TEST(StatisticsTest, NoShadowsLightsEverything) {
  // With --no-shadows the all-effects path casts no feelers either, and the floor under an
  // opaque blocker is lit.
  Scene scene = everythingScene();
  RenderSettings settings = smallRender(1);
  settings.shadows = false;
  RenderStatistics stats;
  settings.statistics = &stats;
  settings.allEffectsPath = true;
  renderScene(scene, settings);
  EXPECT_EQ(stats.rays(RayKind::shadow), 0u);
}

TEST(StatisticsTest, MaxDepthOverridesTheScene) {
  RenderStatistics stats;
  RenderSettings settings = smallRender(2);
  settings.statistics = &stats;
  settings.maxRecursionDepth = 0;
  renderScene(everythingScene(), settings);
  EXPECT_EQ(stats.rays(RayKind::reflected) + stats.rays(RayKind::refracted), 0u);
  EXPECT_EQ(stats.counters.maxLevel, 1);
  EXPECT_EQ(stats.maxRecursionDepth, 0);
  const std::string text = formatStatistics(stats);
  EXPECT_NE(text.find("Render Statistics"), std::string::npos);
  EXPECT_NE(text.find("Max Level: 1/1"), std::string::npos);
}

TEST(StatisticsTest, CpuTimeOfTheRenderingThreads) {
  // Two threads render: their CPU time is summed and shown as POV-Ray shows its own.
  RenderStatistics stats;
  RenderSettings settings = smallRender(2);
  settings.threads = 2;
  settings.statistics = &stats;
  renderScene(everythingScene(), settings);
  EXPECT_EQ(stats.threads, 2);
  EXPECT_GT(stats.cpuSeconds, 0.0);
  const std::string text = formatStatistics(stats);
  EXPECT_NE(text.find("using 2 thread(s) with "), std::string::npos);
  EXPECT_NE(text.find(" CPU-seconds total"), std::string::npos);
}

TEST(StatisticsTest, EveryShapeKindAndBooleanHasItsOwnCounter) {
  std::set<ShapeKindId> ids;
  std::set<std::string_view> names;
  for (const ShapeKind kind : allShapeKinds) {
    ids.insert(shapeKindId(kind));
    names.insert(shapeKindIdName(shapeKindId(kind)));
    EXPECT_EQ(shapeKindIdName(shapeKindId(kind)), shapeKindName(kind));
  }
  for (const BooleanOperation operation :
       {BooleanOperation::unionOf, BooleanOperation::intersectionOf, BooleanOperation::differenceOf}) {
    ids.insert(shapeKindId(operation));
    names.insert(shapeKindIdName(shapeKindId(operation)));
    EXPECT_EQ(shapeKindIdName(shapeKindId(operation)), booleanName(operation));
  }
  EXPECT_EQ(ids.size(), std::size_t(shapeKindIdCount));
  EXPECT_EQ(names.size(), std::size_t(shapeKindIdCount));
  EXPECT_LT(*ids.rbegin(), shapeKindIdCount);
}

TEST(StatisticsTest, RowsFollowTheKindsFixedOrder) {
  RenderStatistics stats;
  stats.counters.intersectionTests[shapeKindId(BooleanOperation::unionOf)] = 4;
  stats.counters.intersectionTests[shapeKindId(ShapeKind::sphere)] = 3;
  stats.counters.intersectionHits[shapeKindId(ShapeKind::sphere)] = 1;
  stats.counters.intersectionTests[shapeKindId(ShapeKind::cube)] = 2;
  const std::vector<ShapeIntersectionCounts> rows = stats.intersectionsByShape();
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].kind, "cube");
  EXPECT_EQ(rows[1].kind, "sphere");
  EXPECT_EQ(rows[1].hits, 1u);
  EXPECT_EQ(rows[2].kind, "union");
  const std::string text = formatStatistics(stats);
  EXPECT_LT(text.find("Cube "), text.find("Sphere "));
  EXPECT_LT(text.find("Sphere "), text.find("Union "));
}

TEST(StatisticsTest, CountersMerge) {
  const ShapeKindId sphere = shapeKindId(ShapeKind::sphere);
  ThreadCounters a, b;
  a.count(RayKind::shadow);
  a.maxLevel = 3;
  b.count(RayKind::shadow);
  b.intersectionTests[sphere] = 5;
  b.maxLevel = 2;
  a.merge(b);
  EXPECT_EQ(a.rays[int(RayKind::shadow)], 2u);
  EXPECT_EQ(a.intersectionTests[sphere], 5u);
  EXPECT_EQ(a.maxLevel, 3);
}

TEST(AlphaTest, CoverageOfThePrimaryRays) {
  Scene scene = emptyScene();
  scene.objects.push_back(object(std::make_shared<Cube>(),
                                 Transform::translate({-10, 0, 0}) * Transform::scale({10, 10, 1}), Material{}));
  scene.camera = CameraSpec{{0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 40};
  RenderSettings settings;
  settings.width = 5;  // the middle column straddles x = 0
  settings.height = 5;
  settings.alpha = true;
  settings.antialiasing.method = AntialiasingMethod::grid;
  settings.antialiasing.samplesPerAxis = 4;
  RenderStatistics stats;
  settings.statistics = &stats;
  const Image image = renderScene(scene, settings);
  ASSERT_EQ(image.alpha.size(), 25u);
  EXPECT_EQ(image.alpha[2 * 5 + 0], 1.0);
  EXPECT_EQ(image.alpha[2 * 5 + 4], 0.0);
  EXPECT_DOUBLE_EQ(image.alpha[2 * 5 + 2], 0.5);
  EXPECT_EQ(stats.rays(RayKind::primary), 25u * 16u);  // the coverage pass is not counted
  settings.alpha = false;
  EXPECT_TRUE(renderScene(scene, settings).alpha.empty());
}

TEST(MirroringTest, NormalsStayOutwardUnderANegativeScale) {
  Scene scene;
  scene.objects.push_back(object(std::make_shared<Sphere>(),
                                 Transform::translate({1, 2, 3}) * Transform::scale({-1, 2, 1}), Material{}));
  scene.objects.push_back(object(std::make_shared<Cube>(),
                                 Transform::translate({-4, 0, 0}) * Transform::scale({1, -1, -1}), Material{}));
  const SceneIntersector intersector(scene);
  SurfaceInteraction hit;
  ASSERT_TRUE(intersector.intersect(Ray{{1, 2, 10}, {0, 0, -1}}, infinity, hit));
  EXPECT_GT(glm::dot(hit.normal, Vec3(0, 0, 1)), 0.99);
  ASSERT_TRUE(intersector.intersect(Ray{{-4, 10, 0.3}, {0, -1, 0}}, infinity, hit));
  EXPECT_GT(glm::dot(hit.normal, Vec3(0, 1, 0)), 0.99);
}

TEST(MirroringTest, MirroredObjectsShadeAsTheUnmirrored) {
  // Spheres and cubes are symmetric under x -> -x in their object space, so mirroring every
  // object there (a negative determinant) leaves the world the same: the image must not change.
  Scene plain = everythingScene();
  Scene mirrored = plain;
  for (SceneObject& o : mirrored.objects) o.worldFromObject = o.worldFromObject * Transform::scale({-1, 1, 1});
  // The floor's checkerboard is not symmetric under x -> -x cell for cell; drop it.
  plain.objects[0].material.texture = 0;
  mirrored.objects[0].material.texture = 0;
  const Image a = renderScene(plain, smallRender(2));
  const Image b = renderScene(mirrored, smallRender(2));
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  double worst = 0.0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    const Color d = glm::abs(a.pixels[i] - b.pixels[i]);
    worst = std::max({worst, d.r, d.g, d.b});
  }
  EXPECT_LT(worst, 1e-9);
}

}  // namespace
}  // namespace hillray
