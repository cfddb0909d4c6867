#pragma once
// The vectors of a camera packet's shading worked out across its hits at once
// (WhittedTracer::radiancePacket): the rays' unit directions and the normals facing them, and,
// for each light, the cosine of the light at each hit (Lambert's) and the cosine of Blinn's
// half vector. Four hits to an AVX register where the processor has AVX (chosen at run time),
// two to an SSE2 register otherwise; each lane does glm's operations in glm's order
// (glm::normalize: (x x + y y) + z z, its square root, one over that, the three products;
// glm::dot: (x x' + y y') + z z'), all IEEE operations correctly rounded and none fused, so
// each lane's result is the scalar code's bit for bit. Square roots and divisions were the
// most of a packet's shading.

#include "render/geometry.hpp"
#include "render/lane_vectors.hpp"
#include "render/light.hpp"
#include "render/material.hpp"

#include <cstddef>
#include <cstdint>
#include <span>

namespace hillray {

// POV-Ray skips a light, diffuse and highlight alike, when N.L < EPSILON = 1e-10
// (povray-reference.md 3.3, 6.6); reproduced for parity at grazing incidence.
constexpr double minLightCosine = 1e-10;

enum class LaneWidth { two, four };  // SSE2, AVX
// Four where this processor runs AVX. Checked once.
LaneWidth widestLanes();

// For each vector k: unit[k] = glm::normalize(directions[k]), and facing[k] the surface
// normal normals[k] turned towards the ray: -normals[k] where glm::dot(normals[k], unit[k])
// > 0, else normals[k].
void unitDirectionsAndFacingNormals(const LaneVectors& directions, const LaneVectors& normals, int count,
                                    LaneVectors& unit, LaneVectors& facing, LaneWidth width = widestLanes());

// For a point light at `light` and each hit k (at points[k], seen along unit direction
// unit[k], facing[k] the normal facing the ray), with toLight = glm::normalize(light -
// points[k]):
//   lambert[k] = glm::dot(facing[k], toLight),
//   highlight[k] = glm::dot(facing[k], glm::normalize(toLight + -unit[k])) (Blinn's half
//   vector between the light and the viewer), for the hits of bit k of `highlightsWanted` at
//   least (the others' entries may be written too, or left).
// lambert and highlight have filledLanes(count) entries. Returns the hits k below count that
// the light is in front of, lambert[k] >= minLightCosine (those the light loop adds the light
// to, where its feeler reaches them), as bits.
std::uint32_t lightCosines(const Point3& light, const LaneVectors& points, const LaneVectors& unit,
                           const LaneVectors& facing, int count, std::uint32_t highlightsWanted, double* lambert,
                           double* highlight, LaneWidth width = widestLanes());

// The shadow feelers from each hit k (at points[k], rounding error bound pointErrors[k],
// unit geometric normal geometricNormals[k]) towards a point light at `light`, as spawnRay
// makes them (render/intersection.hpp): directions[k] = light - points[k], and origins[k]
// the point pushed off the surface past its error bound to the side the light is on, then
// one ulp further (offsetRayOrigin, render/float_error.hpp): the same arithmetic in the same
// order, the ulp steps (nextUp, nextDown) done on a finite non-zero origin's bits with
// masks instead of a branch per axis (mispredicted, those branches were most of a feeler's
// making); a lane with a zero, infinite or NaN coordinate to step is made by offsetRayOrigin
// itself. Two lanes to an SSE2 register (the steps are 64-bit integer additions, which AVX
// without AVX2 has not; there is no division to share). A change to offsetRayOrigin must be
// made here too: ShadingLanesTest.FeelersAreSpawnRaysBitForBit holds the two together.
void feelersTowards(const Point3& light, const LaneVectors& points, const LaneVectors& pointErrors,
                    const LaneVectors& geometricNormals, int count, LaneVectors& origins,
                    LaneVectors& directions);

// What of the hits' feelers no light changes. offsetRayOrigin depends on the feeler's
// direction w only through the side it pushes the point to (whether dot(w, n) < 0): so each
// hit's origin is made once, for the side its facing normal points to (where the lights it
// is lit by are, bar rounding at grazing light and a smooth mesh's normals), and each light's
// feelers take it where their side is that one.
struct FeelerOrigins {
  LaneVectors origins;         // offsetRayOrigin's for a w on the side of the facing normal
  std::uint32_t behind = 0;    // bit k: that side is against geometricNormals[k] (dot < 0)
  std::uint32_t unusual = 0;   // bit k: origins[k] not made (a zero, infinite or NaN coordinate to step)
};
// Once per packet: hit k's feeler origin for a w with dot(w, n) < 0 exactly where
// dot(facing[k], n) < 0 (n = geometricNormals[k]), as feelersTowards makes it (the ulp steps
// with masks). `width`: the one unitDirectionsAndFacingNormals filled `facing` with.
void feelerOriginsFacing(const LaneVectors& points, const LaneVectors& pointErrors,
                         const LaneVectors& geometricNormals, const LaneVectors& facing, int count,
                         FeelerOrigins& shared, LaneWidth width = widestLanes());
// The feelers towards `light` from the shared origins: directions[k] = light - points[k] for
// every lane, and origins[k], for the lanes of `wanted` (bits below count), spawnRay's bit for
// bit: the shared origin where the light is on its side (dot(w, n) < 0 as for it) and it was
// made, offsetRayOrigin's own otherwise. The light's part four lanes to an AVX register where
// `width` is four (no integer steps left in it), two otherwise.
void feelersTowards(const Point3& light, const LaneVectors& points, const LaneVectors& pointErrors,
                    const LaneVectors& geometricNormals, const FeelerOrigins& shared, std::uint32_t wanted,
                    int count, LaneVectors& origins, LaneVectors& directions, LaneWidth width = widestLanes());

// Whether this processor takes localColours below in lanes (AVX-512: eight hits to a
// register, the lanes' choices in mask registers). Checked once.
bool localColoursInLanes();

// Hill's local colour at each hit k below count (at most LaneVectors::capacity) of a packet,
// from the cosines lightCosines worked out (lamberts[j * stride + k], highlights[j * stride +
// k] for light j), as WhittedTracer's light loop adds it up for an untextured material
// m = *materials[k], lane by lane in the same order with the same operations:
//   colour = m.emissive + m.ambient * globalAmbient;
//   for each light j, where lamberts[.] >= minLightCosine and (lit null, or bit k of lit[j]):
//     reflected = m.diffuse * lambert;
//     where bit k of highlightsWanted and highlight > 0:
//       reflected += m.specular * std::pow(highlight, m.specularExponent);
//     colour += (1.0 * lights[j].color) * reflected;   (the shadow factor of a lit hit is 1)
// into colours (lane k; the lanes from count on may be written too, with any values). The hits of a
// material are taken together: its colours are broadcast once into the lanes it covers (a
// packet's hits have few materials), and pow is libm's, asked lane by lane for the lanes that
// add it. Where the processor has no AVX-512 (localColoursInLanes() false), hit by hit.
void localColours(const Material* const* materials, int count, const Color& globalAmbient,
                  std::span<const PointLight> lights, const double* lamberts, const double* highlights,
                  std::size_t stride, const std::uint32_t* lit, std::uint32_t highlightsWanted,
                  LaneVectors& colours);

}  // namespace hillray
