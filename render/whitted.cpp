#include "render/whitted.hpp"

#include "render/csg.hpp"

#include "render/float_error.hpp"
#include "render/shading_lanes.hpp"
#include "render/textures/image_texture.hpp"
#include "render/textures/solid_texture.hpp"
#include "render/textures/texture_points.hpp"

#include <emmintrin.h>  // SSE2: part of every x86-64

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <optional>

namespace hillray {
namespace {

// minLightCosine, POV-Ray's least N.L for a light to count: render/shading_lanes.hpp.
// POV-Ray continues a ray straight on, without refracting it or counting a level, when the
// index ratio is within EPSILON = 1e-10 of 1 (ComputeRefraction; povray-reference.md 3.3).
constexpr double sameIndexTolerance = 1e-10;

// Whether a material's highlight term is its specular colour's zeros whatever the highlight:
// specular black and the exponent in [0, 1e12]. Then pow(h, e) is finite and non-negative for
// every highlight h in (0, 1 + 1e-15] (h is a dot product of unit vectors, so at most a few
// roundings above 1, and (1 + 1e-15)^1e12 < e^0.001), and +-0 times it is that same +-0: the
// term is the specular colour itself, bit for bit, without pow (5-9 % of
// the examples' CPU time is pow).
bool highlightFree(const Material& m) {
  return m.specular == Color(0.0) && m.specularExponent >= 0.0 && m.specularExponent <= 1e12;
}

// Surfaces are two-sided: a hit is shaded with its normal turned towards the incoming ray
// (`direction`, unit).
Vec3 facingNormal(const SurfaceInteraction& hit, const Vec3& direction) {
  return glm::dot(hit.normal, direction) > 0.0 ? -hit.normal : hit.normal;
}

// Whether adding a highlight-free material's specular colour (its zeros, highlightFree) to
// `reflected` leaves every bit of it as it is, so the highlight need not be worked out: x + z
// is x for a zero z, but for -0 + +0, which is +0.
inline bool addsNothing(const Color& zeros, const Color& reflected) {
  const Color sum = reflected + zeros;
  return std::bit_cast<std::uint64_t>(sum.r) == std::bit_cast<std::uint64_t>(reflected.r) &&
         std::bit_cast<std::uint64_t>(sum.g) == std::bit_cast<std::uint64_t>(reflected.g) &&
         std::bit_cast<std::uint64_t>(sum.b) == std::bit_cast<std::uint64_t>(reflected.b);
}

Vec3 mirrorDirection(const Vec3& d, const Vec3& n) {
  return glm::normalize(d - 2.0 * glm::dot(d, n) * n);
}

// The solid textures' values at hits[list[k]] (k < count), in values[k], as localColour's
// solidTextureValue(material, solidTexturePoint(hit)) makes each, bit for bit: the hits' noises
// taken together (solidTextureValues). Hits without a solid texture are left out (their
// values are not written).
void solidTexturesOfHits(std::span<const SurfaceInteraction> hits, const int* list, int count, double* values) {
  constexpr int capacity = SceneIntersector::packetCapacity;
  [[maybe_unused]] const Material* materials[capacity];
  const SurfaceInteraction* textureHits[capacity];
  int at[capacity];
  int textured = 0;
  for (int k = 0; k < count; ++k) {
    const SurfaceInteraction& hit = hits[std::size_t(list[k])];
    if (hit.object->material.texture >= 0) continue;
    materials[textured] = &hit.object->material;
    textureHits[textured] = &hit;
    at[textured++] = k;
  }
  if (textured == 0) return;
  Point3 points[capacity];  // solidTexturePoint of each, four at a time (texture_points.hpp)
  solidTexturePoints(std::span<const SurfaceInteraction* const>(textureHits, std::size_t(textured)),
                     std::span<Point3>(points, std::size_t(textured)));
  double found[capacity];
  solidTextureValues(std::span<const Material* const>(materials, std::size_t(textured)),
                     std::span<const Point3>(points, std::size_t(textured)),
                     std::span<double>(found, std::size_t(textured)));
  for (int j = 0; j < textured; ++j) values[at[j]] = found[j];
}

// The picture's colour at the hit, if the material's texture is a pixmap that was made and
// the shape takes pictures there (render/textures/image_texture.hpp).
std::optional<Color> imageTexel(const Scene& scene, const SurfaceInteraction& hit) {
  const SceneObject& object = *hit.object;
  const Image* picture = scene.picture(object.material.texture);
  if (picture == nullptr) return std::nullopt;
  const std::optional<ImageProjection> projection = imageProjectionOf(object.shape->kind());
  if (!projection) return std::nullopt;
  const Vec3 objectNormal = glm::transpose(glm::dmat3(object.worldFromObject.matrix())) * hit.normal;
  const Point3 objectPoint = solidTexturePoint(hit);
  const std::optional<ImagePart> part = imagePartAt(*projection, objectPoint, objectNormal);
  if (!part) return std::nullopt;
  return imageTextureColour(*picture, *projection, object.material.textureParameters, *part,
                            objectPoint);
}

template <typename Visit>
void forEachMaterial(const std::vector<SceneObject>& objects, Visit&& visit) {
  for (const SceneObject& object : objects) {
    visit(object.material);
    if (object.isBoolean()) forEachMaterial(object.operands, visit);
  }
}

}  // namespace

Effects liveEffects(const Scene& scene, bool shadowsWanted, int maxRecursionDepth) {
  const SceneSettings& settings = scene.settings;
  const bool lights = !scene.lights.empty();
  const bool secondaryRays = maxRecursionDepth > 0;
  unsigned bits = 0;
  if (lights && shadowsWanted) bits |= Effects::shadows;
  forEachMaterial(scene.objects, [&](const Material& m) {
    if (secondaryRays && tracesReflection(m, settings)) bits |= Effects::reflection;
    if (secondaryRays && tracesRefraction(m, settings)) bits |= Effects::refraction;
    if (lights && m.specular != Color(0.0)) bits |= Effects::specular;
    if (m.texture != 0) bits |= Effects::texture;
  });
  return Effects{bits};
}

std::string effectNames(Effects effects) {
  static constexpr std::pair<Effects::Bit, const char*> names[] = {
      {Effects::shadows, "shadows"},   {Effects::reflection, "reflection"},
      {Effects::refraction, "refraction"}, {Effects::specular, "specular"},
      {Effects::texture, "texture"}};
  std::string result;
  for (const auto& [bit, name] : names) {
    if (!effects.has(bit)) continue;
    if (!result.empty()) result += " ";
    result += name;
  }
  return result.empty() ? "none" : result;
}

bool InteriorStack::contains(const SceneObject* object) const {
  return std::find(objects_.begin(), objects_.begin() + size_, object) != objects_.begin() + size_;
}

void InteriorStack::push(const SceneObject* object) {
  if (size_ < capacity) objects_[size_++] = object;
}

void InteriorStack::remove(const SceneObject* object) {
  for (int i = size_ - 1; i >= 0; --i) {
    if (objects_[i] != object) continue;
    std::copy(objects_.begin() + i + 1, objects_.begin() + size_, objects_.begin() + i);
    --size_;
    return;
  }
}

InteriorStack interiorsAround(const Scene& scene, const Point3& point) {
  // A ray from the point in a fixed direction no face of an axis-aligned or evenly turned
  // solid is parallel to: the point is inside where the ray's first span begins at -infinity
  // (csg.hpp: the winding count starts where it never goes negative, so a ray that starts
  // inside meets a leaving crossing first). Asked through a one-operand union, the Boolean
  // machinery's span list of a single solid.
  const Ray probe{point, glm::normalize(Vec3(0.5377, 0.6211, 0.5701))};
  InteriorStack interiors;
  for (const SceneObject& object : scene.objects) {
    if (object.isBoolean() || !tracesRefraction(object.material, scene.settings)) continue;
    if (solidKindOf(*object.shape) == SolidKind::patch) continue;
    SceneObject alone;
    alone.operation = BooleanOperation::unionOf;
    alone.operands = {object};
    const std::vector<CsgSpanEnds> spans = CsgTree(alone).spans(probe);
    if (!spans.empty() && spans.front().tIn == -infinity) interiors.push(&object);
  }
  return interiors;
}

double crossSurface(InteriorStack& interiors, const SceneObject* object) {
  const auto indexOf = [](const SceneObject* o) { return 1.0 / o->material.speedOfLight; };
  if (interiors.contains(object)) {  // leaving it, into the next one out or the air
    interiors.remove(object);
    return indexOf(object) / (interiors.empty() ? 1.0 : indexOf(interiors.innermost()));
  }
  const double from = interiors.empty() ? 1.0 : indexOf(interiors.innermost());
  interiors.push(object);
  return from / indexOf(object);
}

template <Effects E>
WhittedTracer<E>::WhittedTracer(const Scene& scene, const SceneIntersector& intersector,
                                int maxRecursionDepth, const InteriorStack& cameraInteriors,
                                const Backdrop* backdrop)
    : scene_(scene), intersector_(intersector), maxDepth_(maxRecursionDepth),
      cameraInteriors_(cameraInteriors), backdrop_(backdrop) {}

template <Effects E>
typename WhittedTracer<E>::Path WhittedTracer<E>::cameraPath() const {
  Path path;
  if constexpr (E.has(Effects::refraction)) path.interiors = cameraInteriors_;
  return path;
}

template <Effects E>
Color WhittedTracer<E>::radiance(const Ray& ray) const {
  threadCounters().count(RayKind::primary);
  return trace(ray, cameraPath());
}

template <Effects E>
Color WhittedTracer<E>::radiance(const Ray& ray, const SurfaceInteraction* hit) const {
  threadCounters().count(RayKind::primary);
  return traced(ray, hit, cameraPath());
}

template <Effects E>
struct WhittedTracer<E>::LightsAlone {
  const WhittedTracer& tracer;
  const SurfaceInteraction& hit;
  mutable Vec3 toLight{};  // the unit direction to the light lambert() was last asked about

  double lambert(std::size_t j, const Vec3& n) const {
    toLight = glm::normalize(tracer.scene_.lights[j].position - hit.point);
    return glm::dot(n, toLight);
  }
  double highlight(std::size_t, const Vec3& n, const Vec3& toViewer) const {
    return glm::dot(n, glm::normalize(toLight + toViewer));
  }
  double shadow(std::size_t j) const { return tracer.shadowFactor(hit, tracer.scene_.lights[j].position); }
  bool materialHighlightFree() const { return highlightFree(hit.object->material); }
};

namespace {

// The hits k of `wanted` (those lightCosines finds the light in front of, which localColour
// asks the light's feeler for) that a light reaches, as bits, in a scene of opaque
// objects: origins[k] and directions[k] are hit k's feeler (feelersTowards, as spawnRay makes
// it; the lanes below filledLanes(hitCount) set). The feelers go through the scene together,
// straight from these lanes, counted as shadowFactor counts them; each stops at the light
// (limit 1: the direction spans origin to light).
std::uint32_t reachingFeelers(const SceneIntersector& intersector, std::uint32_t wanted, int hitCount,
                              const LaneVectors& origins, const LaneVectors& directions) {
  ThreadCounters& counters = threadCounters();
  counters.rays[static_cast<int>(RayKind::shadow)] += std::uint64_t(std::popcount(wanted));
  const std::uint32_t blocked = intersector.occludedLanes(origins, directions, hitCount, wanted, 1.0);
  counters.shadowRaysBlocked += std::uint64_t(std::popcount(blocked));
  return wanted & ~blocked;
}

}  // namespace

// The lights of hit k of a packet: the first `known` lights' cosines as radiancePacket worked
// them out across the hits (lightCosines), the others alone; where the feelers went through
// the scene together, whether each of the first lights reaches the hit.
template <Effects E>
struct WhittedTracer<E>::PacketLights {
  static constexpr std::size_t capacity = 8;  // lights worked out for a whole packet
  static constexpr std::size_t stride = LaneVectors::capacity;
  LightsAlone alone;
  std::size_t known;
  const double* lamberts;    // lamberts[j * stride]: light j's
  const double* highlights;  // the same, where highlightKnown
  bool highlightKnown;       // the hit's material has a highlight (not highlightFree)
  const std::uint32_t* lit;  // bit k of lit[j]: light j reaches the hit; null: asked alone
  int k;                     // the hit's lane
  double solidTexture;       // where the hit's material has a solid texture: its value there

  double lambert(std::size_t j, const Vec3& n) const {
    return j < known ? lamberts[j * stride] : alone.lambert(j, n);
  }
  double highlight(std::size_t j, const Vec3& n, const Vec3& toViewer) const {
    if (j < known) {
      if (highlightKnown) return highlights[j * stride];
      alone.lambert(j, n);  // the direction to the light, for the half vector
    }
    return alone.highlight(j, n, toViewer);
  }
  double shadow(std::size_t j) const {
    if (j < known && lit != nullptr) return ((lit[j] >> k) & 1u) != 0 ? 1.0 : 0.0;
    return alone.shadow(j);
  }
  // radiancePacket asked it for the hit's material already (highlightsWanted), where the
  // tracer has highlights; where it has none, the answer is not asked for.
  bool materialHighlightFree() const { return !highlightKnown; }
};

template <Effects E>
void WhittedTracer<E>::radiancePacket(std::span<const Ray> rays,
                                      std::span<const SurfaceInteraction> hits, std::uint32_t found,
                                      std::span<Color> colours) const {
  const int count = int(rays.size());
  if (count == 0) return;
  // The rays' directions by coordinate, two at a time (each vector read as one 16-byte and
  // one 8-byte piece), the lanes past them copying ray 0's.
  LaneVectors directions;
  for (int k = 0; k < filledLanes(count); k += 2)
    directions.setTwo(k, rays[std::size_t(k < count ? k : 0)].direction,
                      rays[std::size_t(k + 1 < count ? k + 1 : 0)].direction);
  radiancePacketOf(directions, rays.data(), rays[0].origin, count, hits, found, colours);
}

template <Effects E>
void WhittedTracer<E>::radiancePacket(const Point3& eye, const LaneVectors& directions, int count,
                                      std::span<const SurfaceInteraction> hits, std::uint32_t found,
                                      std::span<Color> colours) const {
  radiancePacketOf(directions, nullptr, eye, count, hits, found, colours);
}

template <Effects E>
void WhittedTracer<E>::radiancePacketOf(const LaneVectors& rayDirections, const Ray* rays, const Point3& eye,
                                        int count, std::span<const SurfaceInteraction> hits, std::uint32_t found,
                                        std::span<Color> colours) const {
  constexpr int capacity = SceneIntersector::packetCapacity;
  static_assert(capacity <= LaneVectors::capacity);
  constexpr std::size_t lightCapacity = PacketLights::capacity;
  const std::size_t lightCount = std::min(scene_.lights.size(), lightCapacity);
  // In a scene of opaque objects the hits' feelers towards each of the first lights go
  // through the scene together: bit k of lit[j] for hit k and light j. Each feeler is the one
  // shadowFactor casts where localColour asks for it (the light in front of the surface), and
  // its answer is 1 or 0 by whether anything blocks it.
  const bool feelersTogether = E.has(Effects::shadows) && intersector_.allOpaque();

  // The hits as lanes: hit k is ray list[k]'s, in order; the lanes past them copy hit 0.
  int list[capacity];
  int hitCount = 0;
  for (std::uint32_t left = found; left != 0; left &= left - 1) list[hitCount++] = std::countr_zero(left);
  for (int k = hitCount; k < filledLanes(hitCount); ++k) list[k] = list[0];
  LaneVectors gathered, normals, points, unit, facing;
  LaneVectors pointErrors, geometricNormals, feelerOrigins, feelerDirections;  // for the feelers
  FeelerOrigins sharedOrigins;  // the hits' feeler origins no light changes
  const LaneWidth width = widestLanes();
  alignas(32) double lamberts[lightCapacity][LaneVectors::capacity];
  alignas(32) double highlights[lightCapacity][LaneVectors::capacity];
  std::uint32_t highlightsWanted = 0;  // bit k: hit k's material has a highlight to work out
  std::uint32_t lit[lightCapacity] = {};
  if (hitCount > 0) {
    // The hits' directions: where every ray hits, hit k is ray k (the lanes past count are
    // read, never asked about), and the rays' lanes serve as they are.
    const LaneVectors& directions = found == (1u << count) - 1u ? rayDirections : gathered;
    if (&directions == &gathered) {
      for (int k = 0; k < filledLanes(hitCount); ++k) {
        gathered.x[k] = rayDirections.x[list[k]];
        gathered.y[k] = rayDirections.y[list[k]];
        gathered.z[k] = rayDirections.z[list[k]];
      }
    }
    // Two hits at a time, each vector read as one 16-byte and one 8-byte piece.
    for (int k = 0; k < filledLanes(hitCount); k += 2) {
      const std::size_t i = std::size_t(list[k]), i1 = std::size_t(list[k + 1]);
      normals.setTwo(k, hits[i].normal, hits[i1].normal);
      points.setTwo(k, hits[i].point, hits[i1].point);
      if (feelersTogether) {
        pointErrors.setTwo(k, hits[i].pointError, hits[i1].pointError);
        geometricNormals.setTwo(k, hits[i].geometricNormal, hits[i1].geometricNormal);
      }
    }
    unitDirectionsAndFacingNormals(directions, normals, hitCount, unit, facing, width);
    if (feelersTogether)
      feelerOriginsFacing(points, pointErrors, geometricNormals, facing, hitCount, sharedOrigins, width);
  }
  // The hits' materials, asked once per run of hits of one material: whether each has a
  // highlight to work out (not highlightFree), and, where a hit's colour is its local colour
  // alone (no secondary rays, no texture), whether localColours below can add it up. That adds
  // no highlight to a highlight-free material, as localColour does where adding its zeros
  // changes no bit: where no component of the diffuse colour has its sign bit set
  // (localColour's minusZeroPossible).
  constexpr bool localAlone = !E.has(Effects::reflection) && !E.has(Effects::refraction) && !E.has(Effects::texture);
  [[maybe_unused]] const Material* materials[capacity];
  [[maybe_unused]] bool materialsInLanes = true;
  if constexpr (E.has(Effects::specular) || localAlone) {
    const Material* last = nullptr;
    bool wantsHighlight = false, inLanes = true;
    for (int k = 0; k < hitCount; ++k) {
      const Material* m = &hits[std::size_t(list[k])].object->material;
      materials[k] = m;
      if (m != last) {
        last = m;
        wantsHighlight = E.has(Effects::specular) && !highlightFree(*m);
        inLanes = !E.has(Effects::specular) || wantsHighlight ||
                  !(std::signbit(m->diffuse.r) || std::signbit(m->diffuse.g) || std::signbit(m->diffuse.b));
      }
      highlightsWanted |= std::uint32_t(wantsHighlight) << k;
      materialsInLanes = materialsInLanes && inLanes;
    }
  }
  for (std::size_t j = 0; j < lightCount && hitCount > 0; ++j) {
    const Point3& position = scene_.lights[j].position;
    const std::uint32_t wanted =
        lightCosines(position, points, unit, facing, hitCount, highlightsWanted, lamberts[j], highlights[j], width);
    if (!feelersTogether || wanted == 0) continue;
    feelersTowards(position, points, pointErrors, geometricNormals, sharedOrigins, wanted, hitCount, feelerOrigins,
                   feelerDirections, width);
    lit[j] = reachingFeelers(intersector_, wanted, hitCount, feelerOrigins, feelerDirections);
  }
  alignas(32) double solidTextures[capacity] = {};  // solidTexturesOfHits: hit k's, where it has one
  if constexpr (E.has(Effects::texture)) solidTexturesOfHits(hits, list, hitCount, solidTextures);
  // Every ray of the packet is a primary ray, counted once for all; a miss is the background
  // (or the backdrop's picture), as radiance(ray, nullptr) gives it.
  ThreadCounters& counters = threadCounters();
  counters.rays[static_cast<int>(RayKind::primary)] += std::uint64_t(count);
  // Where a hit's colour is its local colour alone, every light's cosines are the packet's,
  // every feeler's answer is known and every material can be (above), the hits' colours are
  // added up in lanes, eight to a register (localColours), each as localColour adds it up.
  if constexpr (localAlone) {
    if (hitCount > 0 && materialsInLanes && localColoursInLanes() && scene_.lights.size() <= lightCapacity &&
        (feelersTogether || !E.has(Effects::shadows))) {
      LaneVectors local;
      localColours(materials, hitCount, scene_.settings.globalAmbient, scene_.lights, &lamberts[0][0],
                   &highlights[0][0], LaneVectors::capacity, feelersTogether ? lit : nullptr, highlightsWanted,
                   local);
      counters.maxLevel = std::max(counters.maxLevel, cameraPath().depth + 1);  // shade's level of a camera hit
      for (int k = 0; k < hitCount; ++k) colours[std::size_t(list[k])] = local[k];
      if (hitCount == count) return;
      for (int i = 0; i < count; ++i) {
        if (((found >> i) & 1u) != 0) continue;
        colours[std::size_t(i)] =
            backdrop_ == nullptr ? scene_.settings.background : traced(rays != nullptr ? rays[i] : Ray{eye, rayDirections[i]}, nullptr, cameraPath());
      }
      return;
    }
  }
  for (int i = 0, k = 0; i < count; ++i) {
    if (((found >> i) & 1u) == 0) {
      colours[std::size_t(i)] =
          backdrop_ == nullptr ? scene_.settings.background : traced(rays != nullptr ? rays[i] : Ray{eye, rayDirections[i]}, nullptr, cameraPath());
      continue;
    }
    const SurfaceInteraction& hit = hits[std::size_t(i)];
    const PacketLights lights{LightsAlone{*this, hit}, lightCount, &lamberts[0][k], &highlights[0][k],
                              ((highlightsWanted >> k) & 1u) != 0, feelersTogether ? lit : nullptr, k,
                              solidTextures[k]};
    colours[std::size_t(i)] = shade(unit[k], facing[k], hit, cameraPath(), lights);
    ++k;
  }
}

template <Effects E>
Color WhittedTracer<E>::trace(const Ray& ray, const Path& path) const {
  SurfaceInteraction hit;
  return traced(ray, intersector_.intersect(ray, infinity, hit) ? &hit : nullptr, path);
}

// The colour along a ray whose nearest hit is `hit` (null: none).
template <Effects E>
Color WhittedTracer<E>::traced(const Ray& ray, const SurfaceInteraction* hit, const Path& path) const {
  if (hit == nullptr) {
    if (backdrop_ != nullptr && !path.mirrored) {
      if (const std::optional<Color> picture = backdrop_->seen(ray)) return *picture;
    }
    return scene_.settings.background;
  }
  return shade(ray, *hit, path);
}

template <Effects E>
Color WhittedTracer<E>::shade(const Ray& ray, const SurfaceInteraction& hit, const Path& path) const {
  const Vec3 direction = glm::normalize(ray.direction);
  return shade(direction, facingNormal(hit, direction), hit, path, LightsAlone{*this, hit});
}

template <Effects E>
template <typename Lights>
Color WhittedTracer<E>::shade(const Vec3& direction, const Vec3& n, const SurfaceInteraction& hit,
                              const Path& path, const Lights& lights) const {
  const int level = path.continued ? path.depth : path.depth + 1;
  ThreadCounters& counters = threadCounters();
  counters.maxLevel = std::max(counters.maxLevel, level);

  Color colour = localColour(direction, hit, n, lights);

  if constexpr (E.has(Effects::reflection) || E.has(Effects::refraction)) {
    if (level <= maxDepth_) {
      colour += secondary(direction, hit, n, path, level);
    } else {
      const Material& m = hit.object->material;
      counters.depthCutoffs += tracesReflection(m, scene_.settings) + tracesRefraction(m, scene_.settings);
    }
  }
  return colour;
}

template <Effects E>
template <typename Lights>
Color WhittedTracer<E>::localColour(const Vec3& direction, const SurfaceInteraction& hit,
                                    const Vec3& n, const Lights& lights) const {
  const Material& material = hit.object->material;
  Color ambient = material.ambient;
  Color diffuse = material.diffuse;
  if constexpr (E.has(Effects::texture)) {
    if (material.texture < 0) {
      // Worked out for the hit alone, or with its packet's hits (PacketLights::solidTexture).
      double value;
      if constexpr (requires { lights.solidTexture; }) {
        value = lights.solidTexture;
      } else {
        value = solidTextureValue(material, solidTexturePoint(hit));
      }
      ambient *= value;
      diffuse *= value;
    } else if (material.texture > 0) {
      if (const std::optional<Color> texel = imageTexel(scene_, hit)) ambient = diffuse = *texel;
    }
  }
  Color colour = material.emissive + ambient * scene_.settings.globalAmbient;

  // Asked once for the hit, not once per light: whether the material's highlight term is its
  // specular colour's zeros, and whether a light's diffuse term, diffuse * lambert, can have a
  // -0 component, which adding a +0 would change (addsNothing). It cannot where no component
  // of diffuse has its sign bit set: lambert is positive, so each product is +0, positive,
  // +infinity or a quiet NaN, and adding a zero of either sign to those leaves their bits.
  [[maybe_unused]] const bool free = E.has(Effects::specular) && lights.materialHighlightFree();
  [[maybe_unused]] const bool minusZeroPossible =
      std::signbit(diffuse.r) || std::signbit(diffuse.g) || std::signbit(diffuse.b);
  const Vec3 toViewer = -direction;
  for (std::size_t j = 0; j < scene_.lights.size(); ++j) {
    const PointLight& light = scene_.lights[j];
    const double lambert = lights.lambert(j, n);
    if (!(lambert >= minLightCosine)) continue;  // the light is behind the surface
    double shadow = 1.0;
    if constexpr (E.has(Effects::shadows)) {
      shadow = lights.shadow(j);
      if (shadow == 0.0) continue;
    }
    Color reflected = diffuse * lambert;
    if constexpr (E.has(Effects::specular)) {
      if (free && (!minusZeroPossible || addsNothing(material.specular, reflected))) {
        colour += shadow * light.color * reflected;
        continue;
      }
      const double highlight = lights.highlight(j, n, toViewer);
      if (highlight > 0.0) {
        reflected += free
                         ? material.specular
                         : material.specular * std::pow(highlight, material.specularExponent);
      }
    }
    colour += shadow * light.color * reflected;
  }
  return colour;
}

template <Effects E>
Color WhittedTracer<E>::secondary(const Vec3& d, const SurfaceInteraction& hit, const Vec3& n,
                                  const Path& path, int childDepth) const {
  const Material& m = hit.object->material;
  const SceneSettings& settings = scene_.settings;
  Color colour(0.0);
  bool totalInternalReflection = false;
  // The children share what is left of this ray's budget in proportion to their weights.
  const double reflectionWeight = tracesReflection(m, settings) ? m.reflectivity : 0.0;
  const double refractionWeight = tracesRefraction(m, settings) ? m.transparency : 0.0;
  const auto shareOf = [&](double weight, double otherWeight) -> std::int64_t {
    const double available = double(path.budget - 1);
    const double total = weight + otherWeight;
    return total > 0.0 ? std::int64_t(available * (weight / total)) : 0;
  };

  if constexpr (E.has(Effects::refraction)) {
    if (tracesRefraction(m, settings)) {
      Path child = path;
      child.depth = childDepth;
      child.weight = path.weight * m.transparency;
      child.continued = false;
      const double eta = crossSurface(child.interiors, hit.object);
      child.budget = shareOf(refractionWeight, reflectionWeight);
      if (std::abs(eta - 1.0) < sameIndexTolerance) {
        child.continued = true;
        colour += m.transparency * traceSecondary(RayKind::transmitted, hit, d, child);
      } else {
        const double cosine = -glm::dot(d, n);
        const double k = 1.0 + eta * eta * (cosine * cosine - 1.0);
        if (k < 0.0) {
          // Total internal reflection: the mirror ray takes the transmitted ray's weight, stays
          // inside, and is added unfiltered; the surface's own reflection is not added (POV-Ray).
          totalInternalReflection = true;
          child.interiors = path.interiors;
          child.budget = shareOf(refractionWeight, 0.0);  // no mirror ray of its own follows
          colour += traceSecondary(RayKind::internallyReflected, hit, mirrorDirection(d, n), child);
        } else {
          const Vec3 refracted = eta * d + (eta * cosine - std::sqrt(k)) * n;
          colour += m.transparency * traceSecondary(RayKind::refracted, hit, refracted, child);
        }
      }
    }
  }

  if constexpr (E.has(Effects::reflection)) {
    if (!totalInternalReflection && tracesReflection(m, settings)) {
      Path child = path;
      child.depth = childDepth;
      child.weight = path.weight * m.reflectivity;
      child.continued = false;
      child.budget = shareOf(reflectionWeight, refractionWeight);
      colour += m.reflectivity * traceSecondary(RayKind::reflected, hit, mirrorDirection(d, n), child);
    }
  }
  return colour;
}

template <Effects E>
Color WhittedTracer<E>::traceSecondary(RayKind kind, const SurfaceInteraction& from,
                                       const Vec3& direction, const Path& child) const {
  ThreadCounters& counters = threadCounters();
  if (child.weight < scene_.settings.weightCutoff) {
    ++counters.weightCutoffs;
    return Color(0.0);
  }
  if (child.budget < 1) {
    ++counters.budgetCutoffs;
    return Color(0.0);
  }
  counters.count(kind);
  if (kind == RayKind::reflected || kind == RayKind::internallyReflected) {
    Path mirrored = child;
    mirrored.mirrored = true;
    return trace(spawnRay(from, direction), mirrored);
  }
  return trace(spawnRay(from, direction), child);
}

template <Effects E>
double WhittedTracer<E>::shadowFactor(const SurfaceInteraction& from,
                                      const Point3& lightPosition) const {
  ThreadCounters& counters = threadCounters();
  if (intersector_.allOpaque()) {
    // Every blocker stops the feeler: any one will do (the same answer as the loop below).
    counters.count(RayKind::shadow);
    if (!intersector_.occluded(spawnRay(from, lightPosition - from.point), 1.0)) return 1.0;
    ++counters.shadowRaysBlocked;
    return 0.0;
  }
  double factor = 1.0;
  SurfaceInteraction current = from;
  // Each surface the feeler crosses scales the light by its material's transparency; the
  // feeler goes on from there (POV-Ray's rule; it is not refracted). An opaque blocker ends it.
  for (;;) {
    const Ray feeler = spawnRay(current, lightPosition - current.point);
    counters.count(RayKind::shadow);
    SurfaceInteraction blocker;
    // Direction spans origin to light exactly, so the light sits at t = 1.
    if (!intersector_.intersect(feeler, 1.0, blocker)) return factor;
    factor *= blocker.object->material.transparency;
    if (factor == 0.0) {
      ++counters.shadowRaysBlocked;
      return 0.0;
    }
    current = blocker;
  }
}

// Every combination of effects, for the renderer's dispatch table (render/renderer.cpp).
static_assert(Effects::combinations == 32, "instantiate every combination below");
#define HILLRAY_TRACER_1(bits) template class WhittedTracer<Effects{bits}>;
#define HILLRAY_TRACER_2(bits) HILLRAY_TRACER_1(bits) HILLRAY_TRACER_1(bits + 1)
#define HILLRAY_TRACER_4(bits) HILLRAY_TRACER_2(bits) HILLRAY_TRACER_2(bits + 2)
#define HILLRAY_TRACER_8(bits) HILLRAY_TRACER_4(bits) HILLRAY_TRACER_4(bits + 4)
#define HILLRAY_TRACER_16(bits) HILLRAY_TRACER_8(bits) HILLRAY_TRACER_8(bits + 8)
HILLRAY_TRACER_16(0u)
HILLRAY_TRACER_16(16u)
#undef HILLRAY_TRACER_16
#undef HILLRAY_TRACER_8
#undef HILLRAY_TRACER_4
#undef HILLRAY_TRACER_2
#undef HILLRAY_TRACER_1

}  // namespace hillray
