// Hill's local shading: emissive + ambient + diffuse + Blinn specular, shadows.
#include "render/renderer.hpp"
#include "render/lane_vectors.hpp"
#include "render/shapes/cube.hpp"
#include "render/shapes/sphere.hpp"
#include "render/whitted.hpp"

#include "tests/render/render_test_support.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace hillray {
namespace {

using testing_support::expectNear;
using testing_support::object;

Material plainMaterial() {
  Material m;
  m.ambient = Color(0.2, 0.1, 0.0);
  m.diffuse = Color(0.5, 0.25, 0.125);
  m.specular = Color(0.3);
  m.specularExponent = 8;
  m.emissive = Color(0.01, 0.02, 0.03);
  return m;
}

TEST(WhittedTest, MissReturnsTheBackground) {
  Scene scene;
  scene.settings.background = Color(0.1, 0.2, 0.3);
  const SceneIntersector intersector(scene);
  const WhittedTracer<allEffects> tracer(scene, intersector);
  EXPECT_EQ(tracer.radiance(Ray{{0, 0, 5}, {0, 0, -1}}), Color(0.1, 0.2, 0.3));
}

TEST(WhittedTest, LocalModelAtAKnownPoint) {
  // Ray straight down onto a sphere at the origin; light on the axis above at an angle.
  Scene scene;
  scene.settings.globalAmbient = Color(0.5);
  const Material m = plainMaterial();
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform(), m));
  const Point3 lightPosition(3, 5, 0);
  scene.lights.push_back(PointLight{lightPosition, Color(0.9, 0.8, 0.7)});
  const SceneIntersector intersector(scene);
  const WhittedTracer<allEffects> tracer(scene, intersector);

  const Point3 p(0, 1, 0);
  const Vec3 n(0, 1, 0);
  const Vec3 l = glm::normalize(lightPosition - p);
  const Vec3 v(0, 1, 0);
  const Vec3 h = glm::normalize(l + v);
  const Color expected = m.emissive + m.ambient * 0.5 +
                         Color(0.9, 0.8, 0.7) * (m.diffuse * glm::dot(n, l) +
                                                 m.specular * std::pow(glm::dot(n, h), 8.0));
  expectNear(tracer.radiance(Ray{{0, 10, 0}, {0, -1, 0}}), expected);
}

TEST(WhittedTest, LightBehindTheSurfaceAddsNothing) {
  Scene scene;
  const Material m = plainMaterial();
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform(), m));
  scene.lights.push_back(PointLight{{0, -5, 0}, Color(1.0)});
  const SceneIntersector intersector(scene);
  const WhittedTracer<allEffects> tracer(scene, intersector);
  expectNear(tracer.radiance(Ray{{0, 10, 0}, {0, -1, 0}}),
             m.emissive + m.ambient * scene.settings.globalAmbient);
}

TEST(WhittedTest, OpaqueBlockerCastsAFullShadow) {
  Scene scene;
  const Material m = plainMaterial();
  // A floor slab with its top at y = 0, a cube hovering between it and the light.
  scene.objects.push_back(object(std::make_shared<Cube>(),
                                 Transform::translate({0, -1, 0}) * Transform::scale({10, 1, 10}), m));
  scene.objects.push_back(object(std::make_shared<Cube>(),
                                 Transform::translate({0, 2, 0}) * Transform::scale({0.5, 0.5, 0.5}), m));
  scene.lights.push_back(PointLight{{0, 10, 0}, Color(1.0)});
  const SceneIntersector intersector(scene);
  const WhittedTracer<allEffects> tracer(scene, intersector);
  const Color unlit = m.emissive + m.ambient * scene.settings.globalAmbient;
  // Under the blocker: shadowed. Far to the side: lit.
  expectNear(tracer.radiance(Ray{{0.1, 1.0, 0.1}, {0, -1, 0}}), unlit);
  EXPECT_GT(tracer.radiance(Ray{{6, 1.0, 0}, {0, -1, 0}}).r, unlit.r + 0.1);
}

TEST(WhittedTest, TransparentBlockerAttenuatesTheShadowPerSurface) {
  Scene scene;
  Material floor = plainMaterial();
  floor.specular = Color(0.0);
  Material glass = floor;
  glass.transparency = 0.5;
  scene.objects.push_back(object(std::make_shared<Cube>(),
                                 Transform::translate({0, -1, 0}) * Transform::scale({10, 1, 10}), floor));
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform::translate({0, 3, 0}), glass));
  scene.lights.push_back(PointLight{{0, 10, 0}, Color(1.0)});
  const SceneIntersector intersector(scene);
  const WhittedTracer<allEffects> tracer(scene, intersector);
  const Color unlit = floor.emissive + floor.ambient * scene.settings.globalAmbient;
  // Straight up from the floor the feeler crosses the sphere twice: 0.5 * 0.5 of the light.
  expectNear(tracer.radiance(Ray{{0, 1.0, 0}, {0, -1, 0}}), unlit + 0.25 * floor.diffuse);
}

TEST(WhittedTest, SurfacesAreTwoSided) {
  // From inside a sphere, the inner surface is lit by a light inside it.
  Scene scene;
  Material m = plainMaterial();
  m.specular = Color(0.0);
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform::scale({4, 4, 4}), m));
  scene.lights.push_back(PointLight{{0, 0, 0}, Color(1.0)});
  const SceneIntersector intersector(scene);
  const WhittedTracer<allEffects> tracer(scene, intersector);
  expectNear(tracer.radiance(Ray{{0, 0, 0}, {0, 0, 1}}),
             m.emissive + m.ambient * scene.settings.globalAmbient + m.diffuse);
}

TEST(WhittedTest, AHighlightFreeMaterialsZerosStillTurnMinusZeroToPlusZero) {
  // Black specular adds its zeros where the highlight is positive; shading skips working out
  // the highlight only where that changes no bit: not for a red of -0 (-0 + +0 is +0).
  Scene scene;
  scene.settings.globalAmbient = Color(0.5);
  Material m;
  m.emissive = Color(-0.0, 0.0, 0.0);
  m.ambient = Color(-0.0, 0.1, 0.1);
  m.diffuse = Color(-0.0, 0.5, 0.5);
  m.specular = Color(0.0);
  m.specularExponent = 10;
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform(), m));
  scene.lights.push_back(PointLight{Point3(0, 5, 0), Color(1.0)});
  const SceneIntersector intersector(scene);
  // No secondary rays: their colour, +0 for a material that neither mirrors nor refracts,
  // would be added last.
  constexpr Effects local{Effects::shadows | Effects::specular};
  const Color lit = WhittedTracer<local>(scene, intersector).radiance(Ray{{0, 10, 0}, {0, -1, 0}});
  EXPECT_EQ(lit.r, 0.0);
  EXPECT_FALSE(std::signbit(lit.r));  // -0 (emissive) + -0 (ambient) + +0 (diffuse + specular)
  m.specular = Color(-0.0);           // -0 + -0 is -0 all along
  scene.objects[0].material = m;
  EXPECT_TRUE(std::signbit(WhittedTracer<local>(scene, intersector).radiance(Ray{{0, 10, 0}, {0, -1, 0}}).r));
  // A negative diffuse red whose product with a small cosine (about 0.1: the light low on the
  // horizon) underflows to -0: the +0 specular red still makes it +0, as a sign bit in
  // diffuse tells shading to look.
  m.specular = Color(0.0);
  m.diffuse = Color(-DBL_TRUE_MIN, 0.5, 0.5);
  scene.objects[0].material = m;
  scene.lights[0].position = Point3(5, 1.5, 0);
  const Color low = WhittedTracer<local>(scene, intersector).radiance(Ray{{0, 10, 0}, {0, -1, 0}});
  EXPECT_EQ(low.r, 0.0);
  EXPECT_FALSE(std::signbit(low.r));
  EXPECT_GT(low.g, 0.1 * 0.5);  // the light is seen
}

// Cubes and spheres under ten lights (more than a packet's worth, so some are asked alone),
// some objects mirrors, some textured, a floor; `glass` makes one transparent (every feeler
// is then traced alone, the transparent way).
Scene packetScene(std::mt19937_64& random, bool glass) {
  std::uniform_real_distribution<double> position(-3.0, 3.0);
  std::uniform_real_distribution<double> size(0.2, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Scene scene;
  scene.settings.globalAmbient = Color(0.3);
  Material floor = plainMaterial();
  floor.texture = -1;
  scene.objects.push_back(object(std::make_shared<Cube>(),
                                 Transform::translate({0, -1.5, 0}) * Transform::scale({6, 0.5, 6}), floor));
  for (int i = 0; i < 12; ++i) {
    Material m = plainMaterial();
    m.diffuse = Color(unit(random), unit(random), unit(random));
    m.specularExponent = 1.0 + 60.0 * unit(random);
    if (i % 4 == 1) m.reflectivity = 0.5;
    if (i % 5 == 2) m.specular = Color(0.0);
    if (glass && i == 3) m.transparency = 0.6;
    const Transform where = Transform::translate({position(random), position(random), position(random)}) *
                            Transform::rotate(360.0 * unit(random), {1, 2, 3}) *
                            Transform::scale({size(random), size(random), size(random)});
    if (i % 2 == 0) scene.objects.push_back(object(std::make_shared<Sphere>(), where, m));
    else scene.objects.push_back(object(std::make_shared<Cube>(), where, m));
  }
  for (int j = 0; j < 10; ++j)
    scene.lights.push_back(PointLight{Point3(3.0 * position(random), 4.0 + 2.0 * unit(random), 3.0 * position(random)),
                                      Color(0.1 + 0.2 * unit(random))});
  return scene;
}

template <Effects E>
void expectPacketShadingAsRayByRay(const Scene& scene, std::mt19937_64& random, int packets) {
  const SceneIntersector intersector(scene);
  const WhittedTracer<E> tracer(scene, intersector, 3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> size(1, SceneIntersector::packetCapacity);
  const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  for (int p = 0; p < packets; ++p) {
    // A fan of camera rays from one eye, as a block of pixels gives.
    const Point3 eye(8.0 * unit(random), 2.0 + 4.0 * unit(random), 8.0 * unit(random));
    const Vec3 centre = glm::normalize(Point3(2.0 * unit(random), 0.0, 2.0 * unit(random)) - eye);
    const int n = size(random);
    std::vector<Ray> rays;
    for (int i = 0; i < n; ++i)
      rays.push_back(Ray{eye, centre + 0.05 * Vec3(unit(random), unit(random), unit(random))});
    // Form 0: an array of Rays; 1: the camera's lanes (intersectCameraPacket and the lanes'
    // radiancePacket).
    for (int form = 0; form < 2; ++form) {
      std::vector<SurfaceInteraction> hits(rays.size());
      std::vector<Color> viaPacket(rays.size());
      // Counted from the packet's search on, against radiance(ray)'s own search and shading.
      const ThreadCounters before = threadCounters();
      if (form == 0) {
        const std::uint32_t found = intersector.intersectPacket(rays, hits);
        tracer.radiancePacket(rays, hits, found, viaPacket);
      } else {
        // As the camera lays them out (the lanes past n other values, never asked about).
        LaneVectors eyes, directions;
        for (int i = 0; i < filledLanes(n); ++i) {
          eyes.set(i, eye);
          directions.set(i, i < n ? rays[std::size_t(i)].direction : -centre);
        }
        const std::uint32_t found = intersector.intersectCameraPacket(eyes, directions, n, hits, nullptr);
        tracer.radiancePacket(eye, directions, n, hits, found, viaPacket);
      }
      const ThreadCounters afterPacket = threadCounters();
      threadCounters() = before;
      for (int i = 0; i < n; ++i) {
        const Color alone = tracer.radiance(rays[std::size_t(i)]);
        const Color& packed = viaPacket[std::size_t(i)];
        ASSERT_TRUE(bits(alone.r) == bits(packed.r) && bits(alone.g) == bits(packed.g) &&
                    bits(alone.b) == bits(packed.b))
            << "packet " << p << " form " << form << " ray " << i;
      }
      const ThreadCounters& alone = threadCounters();
      ASSERT_EQ(afterPacket.rays, alone.rays) << "packet " << p << " form " << form;
      ASSERT_EQ(afterPacket.intersectionTests, alone.intersectionTests) << "packet " << p << " form " << form;
      ASSERT_EQ(afterPacket.intersectionHits, alone.intersectionHits) << "packet " << p << " form " << form;
      ASSERT_EQ(afterPacket.shadowRaysBlocked, alone.shadowRaysBlocked) << "packet " << p << " form " << form;
      ASSERT_EQ(afterPacket.weightCutoffs, alone.weightCutoffs) << "packet " << p << " form " << form;
      ASSERT_EQ(afterPacket.depthCutoffs, alone.depthCutoffs) << "packet " << p << " form " << form;
      ASSERT_EQ(afterPacket.maxLevel, alone.maxLevel) << "packet " << p << " form " << form;
    }
  }
}

TEST(WhittedTest, PacketShadingIsEachRaysOwnBitForBit) {
  // radiancePacket, whose feelers towards each light go through the scene together, gives
  // each camera ray the colour and the statistics radiance(ray) gives it: opaque scenes
  // (the feelers in packets) with every effect and with shadows and highlights only, and a
  // scene with a transparent object (each feeler alone).
  std::mt19937_64 random(12);
  threadCounters() = ThreadCounters{};
  const Scene opaque = packetScene(random, false);
  expectPacketShadingAsRayByRay<allEffects>(opaque, random, 400);
  expectPacketShadingAsRayByRay<Effects{Effects::shadows | Effects::specular}>(opaque, random, 400);
  const std::uint64_t blocked = threadCounters().shadowRaysBlocked;
  const std::uint64_t feelers = threadCounters().rays[static_cast<int>(RayKind::shadow)];
  EXPECT_GT(blocked, 1000u);  // the test tests something: lit and shadowed hits
  EXPECT_GT(feelers - blocked, 1000u);
  expectPacketShadingAsRayByRay<allEffects>(packetScene(random, true), random, 200);
}

// Materials at the edges of the highlight's arithmetic: exponents 0 and 1, beyond the range
// in which black specular is skipped, negative; black specular with -0 components, -0
// diffuse; a light below the floor (behind most surfaces) and one at a sphere's centre.
Scene edgeCaseScene(std::mt19937_64& random) {
  Scene scene = packetScene(random, false);
  const double exponents[] = {0.0, 1.0, 1e13, -2.0, 1e12, 0.5};
  for (std::size_t i = 1; i < scene.objects.size(); ++i) {
    Material& m = scene.objects[i].material;
    m.specularExponent = exponents[i % std::size(exponents)];
    if (i % 3 == 0) m.specular = Color(-0.0, 0.0, -0.0);
    if (i % 4 == 0) m.diffuse = Color(-0.0, 0.5, 0.0);
    if (i == 5) m.specular = Color(0.0);
  }
  scene.lights.resize(4);
  scene.lights.push_back(PointLight{Point3(0.5, -6.0, 0.25), Color(0.7)});
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform::translate({1.0, 0.5, -1.0}), plainMaterial()));
  scene.lights.push_back(PointLight{Point3(1.0, 0.5, -1.0), Color(0.4)});
  return scene;
}

TEST(WhittedTest, PacketShadingIsEachRaysOwnForEveryEffectSetAndEdgeMaterial) {
  // The packet's cosines across lanes (render/shading_lanes.hpp) serve every effect set: with
  // and without feelers, highlights and secondary rays; and hits of different materials in one
  // packet, highlight exponents at their edges, lights behind the surfaces.
  std::mt19937_64 random(34);
  threadCounters() = ThreadCounters{};
  const Scene scene = edgeCaseScene(random);
  expectPacketShadingAsRayByRay<allEffects>(scene, random, 300);
  expectPacketShadingAsRayByRay<Effects{Effects::specular}>(scene, random, 200);
  expectPacketShadingAsRayByRay<Effects{Effects::shadows}>(scene, random, 200);
  expectPacketShadingAsRayByRay<Effects{Effects::shadows | Effects::specular | Effects::texture}>(scene, random, 200);
  expectPacketShadingAsRayByRay<Effects{}>(scene, random, 100);
  expectPacketShadingAsRayByRay<Effects{Effects::specular | Effects::refraction}>(packetScene(random, true), random, 200);
  EXPECT_GT(threadCounters().shadowRaysBlocked, 1000u);
}

// A scene whose hits' colours are their local colours alone where the effects have no
// secondary rays or textures, under seven lights (all of them a packet's: their cosines worked
// out across the hits): radiancePacket then adds the hits' colours up in lanes
// (localColours, render/shading_lanes.hpp). Thirteen materials, many to a packet; black
// specular with a -0 diffuse red, whose zeros turn the red's -0 into +0 where the highlight is
// positive (localColours leaves those hits to the light loop); black specular with an exponent
// outside the range in which it is skipped (pow with a zero colour); negative and -0 colours,
// lights among them; exponents 0.5 and -2.
Scene localColourScene(std::mt19937_64& random) {
  Scene scene = packetScene(random, false);
  scene.lights.resize(7);
  scene.lights[2].color = Color(-0.0, 0.5, 0.25);
  scene.lights[3].color = Color(0.2, -0.1, 0.3);
  for (std::size_t i = 1; i < scene.objects.size(); ++i) {
    Material& m = scene.objects[i].material;
    m.reflectivity = 0.0;
    switch (i % 4) {
      case 0:
        m.specular = Color(0.0);
        m.specularExponent = 8.0;
        m.diffuse.r = -0.0;
        m.ambient.r = -0.0;  // the red a -0 until a highlight's zeros add a +0
        m.emissive = Color(-0.0, 0.1, 0.1);
        break;
      case 1:
        m.specular = Color(0.0);
        m.specularExponent = 1e13;
        m.diffuse = Color(-0.0, 0.3, 0.2);
        break;
      case 2:
        m.diffuse = Color(-0.3, 0.5, -DBL_TRUE_MIN);
        m.specularExponent = 0.5;
        break;
      default:
        m.emissive = Color(-0.0, 0.1, 0.0);
        m.specularExponent = -2.0;
        break;
    }
  }
  return scene;
}

TEST(WhittedTest, PacketLocalColoursInLanesAreEachRaysOwnBitForBit) {
  std::mt19937_64 random(90);
  threadCounters() = ThreadCounters{};
  const Scene scene = localColourScene(random);
  expectPacketShadingAsRayByRay<Effects{Effects::shadows | Effects::specular}>(scene, random, 500);
  expectPacketShadingAsRayByRay<Effects{Effects::specular}>(scene, random, 300);
  expectPacketShadingAsRayByRay<Effects{Effects::shadows}>(scene, random, 300);
  expectPacketShadingAsRayByRay<Effects{}>(scene, random, 200);
  EXPECT_GT(threadCounters().shadowRaysBlocked, 1000u);
}

// Wood and marble on the floor and the objects (their parameters of every form, turbulence 0
// and more than four numbers among them): radiancePacket values a packet's solid textures
// together (solidTextureValues, the hits' noises a hit to a lane), radiance each hit alone;
// the same colours bit for bit.
TEST(WhittedTest, PacketSolidTexturesAreEachHitsOwnBitForBit) {
  std::mt19937_64 random(56);
  threadCounters() = ThreadCounters{};
  Scene scene = packetScene(random, false);
  const std::vector<std::vector<double>> parameters = {
      {}, {0.3}, {0.4, 0.0}, {0.45, 0.6}, {0.2, 0.3, 0.5}, {0.3, 0.25, 0.5, 0.8}, {0.3, 0.2, 0.5, 0.9, 1.0}};
  scene.objects[0].material.texture = -3;
  scene.objects[0].material.textureParameters = {0.5, 0.5};
  for (std::size_t i = 1; i < scene.objects.size(); ++i) {
    Material& m = scene.objects[i].material;
    m.texture = i % 3 == 0 ? -1 : (i % 2 == 0 ? -2 : -3);
    m.textureParameters = parameters[i % parameters.size()];
  }
  expectPacketShadingAsRayByRay<allEffects>(scene, random, 600);
  expectPacketShadingAsRayByRay<Effects{Effects::texture}>(scene, random, 300);
}

TEST(RendererTest, ImageIsTheSameForAnyThreadCount) {
  Scene scene;
  scene.objects.push_back(object(std::make_shared<Sphere>(), Transform(), plainMaterial()));
  scene.lights.push_back(PointLight{{3, 4, 5}, Color(1.0)});
  scene.camera = CameraSpec{{0, 0, 4}, {0, 0, 0}, {0, 1, 0}, 40};
  RenderSettings settings;
  settings.width = 70;  // not a multiple of the tile size
  settings.height = 45;
  settings.threads = 1;
  const Image one = renderScene(scene, settings);
  settings.threads = 3;
  const Image three = renderScene(scene, settings);
  EXPECT_EQ(one.pixels, three.pixels);
  EXPECT_NE(one.at(35, 22), scene.settings.background);  // the sphere is in the middle
  EXPECT_EQ(one.at(0, 0), scene.settings.background);
}

TEST(RendererTest, GridSupersamplingAveragesAcrossAnEdge) {
  Scene scene;
  scene.settings.background = Color(0.0);
  Material white;
  white.ambient = Color(1.0);
  white.diffuse = Color(0.0);
  scene.settings.globalAmbient = Color(1.0);
  // A cube covering exactly the left half of the view.
  scene.objects.push_back(object(std::make_shared<Cube>(),
                                 Transform::translate({-10, 0, 0}) * Transform::scale({10, 10, 1}), white));
  scene.camera = CameraSpec{{0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 40};
  RenderSettings settings;
  settings.width = 5;  // the middle column straddles x = 0
  settings.height = 5;
  settings.antialiasing.method = AntialiasingMethod::grid;
  settings.antialiasing.samplesPerAxis = 4;
  const Image image = renderScene(scene, settings);
  EXPECT_EQ(image.at(0, 2), Color(1.0));
  EXPECT_EQ(image.at(4, 2), Color(0.0));
  EXPECT_DOUBLE_EQ(image.at(2, 2).r, 0.5);
}

}  // namespace
}  // namespace hillray
