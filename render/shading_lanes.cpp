#include "render/shading_lanes.hpp"

#include "render/cpu_features.hpp"
#include "render/float_error.hpp"

#include <immintrin.h>

#include <bit>
#include <cassert>
#include <cmath>
#include <limits>

namespace hillray {
namespace {

// Two lanes at a time (SSE2, part of every x86-64).
struct Two {
  __m128d x, y, z;
};

inline Two loadTwo(const LaneVectors& v, int k) {
  return {_mm_load_pd(v.x + k), _mm_load_pd(v.y + k), _mm_load_pd(v.z + k)};
}

inline void storeTwo(const Two& v, LaneVectors& to, int k) {
  _mm_store_pd(to.x + k, v.x);
  _mm_store_pd(to.y + k, v.y);
  _mm_store_pd(to.z + k, v.z);
}

// glm::dot: (a.x b.x + a.y b.y) + a.z b.z.
inline __m128d dotTwo(const Two& a, const Two& b) {
  return _mm_add_pd(_mm_add_pd(_mm_mul_pd(a.x, b.x), _mm_mul_pd(a.y, b.y)), _mm_mul_pd(a.z, b.z));
}

// glm::normalize: v times one over the square root of dot(v, v).
inline Two normalizeTwo(const Two& v) {
  const __m128d scale = _mm_div_pd(_mm_set1_pd(1.0), _mm_sqrt_pd(dotTwo(v, v)));
  return {_mm_mul_pd(v.x, scale), _mm_mul_pd(v.y, scale), _mm_mul_pd(v.z, scale)};
}

void unitDirectionsAndFacingNormalsTwo(const LaneVectors& directions, const LaneVectors& normals,
                                       int count, LaneVectors& unit, LaneVectors& facing) {
  const __m128d sign = _mm_set1_pd(-0.0);
  const __m128d zero = _mm_setzero_pd();
  for (int k = 0; k < count; k += 2) {
    const Two u = normalizeTwo(loadTwo(directions, k));
    storeTwo(u, unit, k);
    const Two n = loadTwo(normals, k);
    // Negation flips the sign bit alone, as the scalar unary minus does.
    const __m128d flip = _mm_and_pd(_mm_cmpgt_pd(dotTwo(n, u), zero), sign);
    storeTwo({_mm_xor_pd(n.x, flip), _mm_xor_pd(n.y, flip), _mm_xor_pd(n.z, flip)}, facing, k);
  }
}

std::uint32_t lightCosinesTwo(const Point3& light, const LaneVectors& points, const LaneVectors& unit,
                              const LaneVectors& facing, int count, std::uint32_t highlightsWanted, double* lambert,
                              double* highlight) {
  const __m128d sign = _mm_set1_pd(-0.0);
  const __m128d least = _mm_set1_pd(minLightCosine);
  const Two position{_mm_set1_pd(light.x), _mm_set1_pd(light.y), _mm_set1_pd(light.z)};
  std::uint32_t lit = 0;
  for (int k = 0; k < count; k += 2) {
    const Two p = loadTwo(points, k);
    const Two toLight = normalizeTwo(
        {_mm_sub_pd(position.x, p.x), _mm_sub_pd(position.y, p.y), _mm_sub_pd(position.z, p.z)});
    const Two n = loadTwo(facing, k);
    const __m128d cosine = dotTwo(n, toLight);
    _mm_store_pd(lambert + k, cosine);
    lit |= std::uint32_t(_mm_movemask_pd(_mm_cmpge_pd(cosine, least))) << k;
    if (((highlightsWanted >> k) & 3u) == 0) continue;
    const Two u = loadTwo(unit, k);
    const Two half = normalizeTwo({_mm_add_pd(toLight.x, _mm_xor_pd(u.x, sign)),
                                   _mm_add_pd(toLight.y, _mm_xor_pd(u.y, sign)),
                                   _mm_add_pd(toLight.z, _mm_xor_pd(u.z, sign))});
    _mm_store_pd(highlight + k, dotTwo(n, half));
  }
  return lit & ((1u << count) - 1u);
}

// The same four lanes at a time (AVX). The target attribute enables AVX for these functions
// alone, not FMA, so nothing is contracted; _CMP_GT_OQ is _mm_cmpgt_pd's ordered comparison
// (false for NaN). Called only where widestLanes() found AVX.
struct Four {
  __m256d x, y, z;
};

__attribute__((target("avx"))) inline Four loadFour(const LaneVectors& v, int k) {
  return {_mm256_load_pd(v.x + k), _mm256_load_pd(v.y + k), _mm256_load_pd(v.z + k)};
}

__attribute__((target("avx"))) inline void storeFour(const Four& v, LaneVectors& to, int k) {
  _mm256_store_pd(to.x + k, v.x);
  _mm256_store_pd(to.y + k, v.y);
  _mm256_store_pd(to.z + k, v.z);
}

__attribute__((target("avx"))) inline __m256d dotFour(const Four& a, const Four& b) {
  return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(a.x, b.x), _mm256_mul_pd(a.y, b.y)),
                       _mm256_mul_pd(a.z, b.z));
}

__attribute__((target("avx"))) inline Four normalizeFour(const Four& v) {
  const __m256d scale = _mm256_div_pd(_mm256_set1_pd(1.0), _mm256_sqrt_pd(dotFour(v, v)));
  return {_mm256_mul_pd(v.x, scale), _mm256_mul_pd(v.y, scale), _mm256_mul_pd(v.z, scale)};
}

__attribute__((target("avx"))) void unitDirectionsAndFacingNormalsFour(const LaneVectors& directions,
                                                                       const LaneVectors& normals, int count,
                                                                       LaneVectors& unit, LaneVectors& facing) {
  const __m256d sign = _mm256_set1_pd(-0.0);
  const __m256d zero = _mm256_setzero_pd();
  for (int k = 0; k < count; k += 4) {
    const Four u = normalizeFour(loadFour(directions, k));
    storeFour(u, unit, k);
    const Four n = loadFour(normals, k);
    const __m256d flip = _mm256_and_pd(_mm256_cmp_pd(dotFour(n, u), zero, _CMP_GT_OQ), sign);
    storeFour({_mm256_xor_pd(n.x, flip), _mm256_xor_pd(n.y, flip), _mm256_xor_pd(n.z, flip)}, facing, k);
  }
}

__attribute__((target("avx"))) std::uint32_t lightCosinesFour(const Point3& light, const LaneVectors& points,
                                                              const LaneVectors& unit, const LaneVectors& facing,
                                                              int count, std::uint32_t highlightsWanted,
                                                              double* lambert, double* highlight) {
  const __m256d sign = _mm256_set1_pd(-0.0);
  const __m256d least = _mm256_set1_pd(minLightCosine);
  const Four position{_mm256_set1_pd(light.x), _mm256_set1_pd(light.y), _mm256_set1_pd(light.z)};
  std::uint32_t lit = 0;
  for (int k = 0; k < count; k += 4) {
    const Four p = loadFour(points, k);
    const Four toLight = normalizeFour(
        {_mm256_sub_pd(position.x, p.x), _mm256_sub_pd(position.y, p.y), _mm256_sub_pd(position.z, p.z)});
    const Four n = loadFour(facing, k);
    const __m256d cosine = dotFour(n, toLight);
    _mm256_store_pd(lambert + k, cosine);
    lit |= std::uint32_t(_mm256_movemask_pd(_mm256_cmp_pd(cosine, least, _CMP_GE_OQ))) << k;
    if (((highlightsWanted >> k) & 15u) == 0) continue;
    const Four u = loadFour(unit, k);
    const Four half = normalizeFour({_mm256_add_pd(toLight.x, _mm256_xor_pd(u.x, sign)),
                                     _mm256_add_pd(toLight.y, _mm256_xor_pd(u.y, sign)),
                                     _mm256_add_pd(toLight.z, _mm256_xor_pd(u.z, sign))});
    _mm256_store_pd(highlight + k, dotFour(n, half));
  }
  return lit & ((1u << count) - 1u);
}

// sharedFeelersTwo four lanes at a time.
__attribute__((target("avx"))) std::uint32_t sharedFeelersFour(const Point3& light, const LaneVectors& points,
                                                              const LaneVectors& geometricNormals,
                                                              const FeelerOrigins& shared, int count,
                                                              LaneVectors& origins, LaneVectors& directions) {
  const Four position{_mm256_set1_pd(light.x), _mm256_set1_pd(light.y), _mm256_set1_pd(light.z)};
  const __m256d zero = _mm256_setzero_pd();
  std::uint32_t behind = 0;
  for (int k = 0; k < count; k += 4) {
    const Four p = loadFour(points, k);
    const Four w{_mm256_sub_pd(position.x, p.x), _mm256_sub_pd(position.y, p.y), _mm256_sub_pd(position.z, p.z)};
    storeFour(w, directions, k);
    const __m256d against = _mm256_cmp_pd(dotFour(w, loadFour(geometricNormals, k)), zero, _CMP_LT_OQ);
    behind |= std::uint32_t(_mm256_movemask_pd(against)) << k;
    storeFour(loadFour(shared.origins, k), origins, k);
  }
  return behind;
}

}  // namespace

namespace {

// offsetRayOrigin for lanes k and k + 1 (p the points, n their unit geometric normals, e their
// error bounds), the offset turned against n in the lanes where `flip` is -0 (those whose
// direction w has dot(w, n) < 0) and kept in those where it is +0: the same arithmetic in the
// same order. The lanes whose origin has a zero, infinite or NaN coordinate to step are added
// to `unusual`, their origins left to offsetRayOrigin itself.
inline Two pushedOffTwo(const Two& p, const Two& n, const Two& e, __m128d flip, __m128d& unusual) {
  const __m128d sign = _mm_set1_pd(-0.0);
  const __m128d zero = _mm_setzero_pd();
  // The distance dot(abs(n), pError) along n; glm::abs is x >= 0 ? x : -x (so -0 stays -0).
  const auto abs = [&](__m128d x) { return _mm_xor_pd(x, _mm_andnot_pd(_mm_cmpge_pd(x, zero), sign)); };
  const Two absN{abs(n.x), abs(n.y), abs(n.z)};
  const __m128d distance = dotTwo(absN, e);
  const Two offset{_mm_xor_pd(_mm_mul_pd(distance, n.x), flip), _mm_xor_pd(_mm_mul_pd(distance, n.y), flip),
                   _mm_xor_pd(_mm_mul_pd(distance, n.z), flip)};
  // Where the offset is not zero the origin's bits step by one: up where the origin's sign
  // is the offset's, down where not (a finite non-zero origin; the lanes with any other are
  // marked unusual).
  const __m128i one = _mm_set1_epi64x(1);
  const auto axis = [&](__m128d pAxis, __m128d offsetAxis) {
    const __m128d o = _mm_add_pd(pAxis, offsetAxis);
    const __m128d moves = _mm_cmpneq_pd(offsetAxis, zero);  // NaN too
    const __m128d ordinary = _mm_and_pd(_mm_cmpneq_pd(o, zero),
                                        _mm_cmplt_pd(_mm_andnot_pd(sign, o), _mm_set1_pd(infinity)));
    unusual = _mm_or_pd(unusual, _mm_andnot_pd(ordinary, moves));
    const __m128i differ = _mm_shuffle_epi32(
        _mm_srai_epi32(_mm_castpd_si128(_mm_xor_pd(o, offsetAxis)), 31), _MM_SHUFFLE(3, 3, 1, 1));
    const __m128i delta = _mm_and_si128(_mm_castpd_si128(moves), _mm_or_si128(differ, one));
    return _mm_castsi128_pd(_mm_add_epi64(_mm_castpd_si128(o), delta));
  };
  return {axis(p.x, offset.x), axis(p.y, offset.y), axis(p.z, offset.z)};
}

// The lanes where a direction w (lanes of `towards`) has dot(w, n) < 0, as the sign bit.
inline __m128d againstTwo(const Two& towards, const Two& n) {
  return _mm_and_pd(_mm_cmplt_pd(dotTwo(towards, n), _mm_setzero_pd()), _mm_set1_pd(-0.0));
}

// The lanes of a light's feelers whose origin is not the shared one: those of `wanted` on the
// other side of the surface (bit k of `lightBehind`: dot(w, n) < 0 for the light's w), and
// the unusual ones, made by offsetRayOrigin itself.
void originsOfTheOthers(const LaneVectors& points, const LaneVectors& pointErrors,
                        const LaneVectors& geometricNormals, const FeelerOrigins& shared, std::uint32_t wanted,
                        std::uint32_t lightBehind, LaneVectors& origins, const LaneVectors& directions) {
  for (std::uint32_t left = wanted & ((lightBehind ^ shared.behind) | shared.unusual); left != 0; left &= left - 1) {
    const int i = std::countr_zero(left);
    origins.set(i, offsetRayOrigin(points[i], pointErrors[i], geometricNormals[i], directions[i]));
  }
}

std::uint32_t sharedFeelersTwo(const Point3& light, const LaneVectors& points, const LaneVectors& geometricNormals,
                               const FeelerOrigins& shared, int count, LaneVectors& origins,
                               LaneVectors& directions) {
  const Two position{_mm_set1_pd(light.x), _mm_set1_pd(light.y), _mm_set1_pd(light.z)};
  std::uint32_t behind = 0;
  for (int k = 0; k < count; k += 2) {
    const Two p = loadTwo(points, k);
    const Two w{_mm_sub_pd(position.x, p.x), _mm_sub_pd(position.y, p.y), _mm_sub_pd(position.z, p.z)};
    storeTwo(w, directions, k);
    behind |= std::uint32_t(_mm_movemask_pd(againstTwo(w, loadTwo(geometricNormals, k)))) << k;
    storeTwo(loadTwo(shared.origins, k), origins, k);
  }
  return behind;
}

}  // namespace

void feelersTowards(const Point3& light, const LaneVectors& points, const LaneVectors& pointErrors,
                    const LaneVectors& geometricNormals, int count, LaneVectors& origins,
                    LaneVectors& directions) {
  const Two position{_mm_set1_pd(light.x), _mm_set1_pd(light.y), _mm_set1_pd(light.z)};
  for (int k = 0; k < count; k += 2) {
    const Two p = loadTwo(points, k);
    const Two n = loadTwo(geometricNormals, k);
    const Two w{_mm_sub_pd(position.x, p.x), _mm_sub_pd(position.y, p.y), _mm_sub_pd(position.z, p.z)};
    storeTwo(w, directions, k);
    __m128d unusual = _mm_setzero_pd();
    storeTwo(pushedOffTwo(p, n, loadTwo(pointErrors, k), againstTwo(w, n), unusual), origins, k);
    const int odd = _mm_movemask_pd(unusual);
    for (int lane = 0; lane < 2; ++lane) {
      if (((odd >> lane) & 1) == 0) continue;
      const int i = k + lane;
      origins.set(i, offsetRayOrigin(points[i], pointErrors[i], geometricNormals[i], directions[i]));
    }
  }
}

void feelerOriginsFacing(const LaneVectors& points, const LaneVectors& pointErrors,
                         const LaneVectors& geometricNormals, const LaneVectors& facing, int count,
                         FeelerOrigins& shared, LaneWidth width) {
  const int lanes = width == LaneWidth::four ? filledLanes(count) : count;
  std::uint32_t behind = 0, unusualLanes = 0;
  for (int k = 0; k < lanes; k += 2) {
    const Two n = loadTwo(geometricNormals, k);
    const __m128d flip = againstTwo(loadTwo(facing, k), n);
    __m128d unusual = _mm_setzero_pd();
    storeTwo(pushedOffTwo(loadTwo(points, k), n, loadTwo(pointErrors, k), flip, unusual), shared.origins, k);
    behind |= std::uint32_t(_mm_movemask_pd(flip)) << k;
    unusualLanes |= std::uint32_t(_mm_movemask_pd(unusual)) << k;
  }
  shared.behind = behind;
  shared.unusual = unusualLanes;
}

// ---- a packet's local colours, eight hits to an AVX-512 register ----
//
// GCC 12's AVX-512 intrinsics pass an undefined register as the unused pass-through operand
// of their masked built-ins and then warn that it may be used uninitialized, a false report:
// silenced for this section. The target attribute enables AVX-512 Foundation (and the AVX2 it
// implies), not FMA, so no product and sum is fused: each lane's operations are the scalar
// code's, correctly rounded.
#if defined(__GNUC__) && !defined(__clang__)  // a GCC warning; clang has no such group
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace {

struct RowsEight {
  __m512d x, y, z;
};

__attribute__((target("avx512f"), always_inline)) inline RowsEight broadcastEight(const Color& c) {
  return {_mm512_set1_pd(c.r), _mm512_set1_pd(c.g), _mm512_set1_pd(c.b)};
}

// c in the lanes of `lanes`, `rows` elsewhere.
__attribute__((target("avx512f"), always_inline)) inline RowsEight blendEight(__mmask8 lanes, const RowsEight& rows,
                                                                            const Color& c) {
  return {_mm512_mask_blend_pd(lanes, rows.x, _mm512_set1_pd(c.r)),
          _mm512_mask_blend_pd(lanes, rows.y, _mm512_set1_pd(c.g)),
          _mm512_mask_blend_pd(lanes, rows.z, _mm512_set1_pd(c.b))};
}

// to + a * b in the lanes of `lanes`, `to` elsewhere (a the per-lane rows, b one lane's row).
__attribute__((target("avx512f"), always_inline)) inline RowsEight addProductEight(__mmask8 lanes,
                                                                                 const RowsEight& to,
                                                                                 const RowsEight& a, __m512d b) {
  return {_mm512_mask_add_pd(to.x, lanes, to.x, _mm512_mul_pd(a.x, b)),
          _mm512_mask_add_pd(to.y, lanes, to.y, _mm512_mul_pd(a.y, b)),
          _mm512_mask_add_pd(to.z, lanes, to.z, _mm512_mul_pd(a.z, b))};
}

// Hits g .. g + 7 of localColours (those below count set in `inPacket`).
__attribute__((target("avx512f"))) void localColoursEight(const Material* const* materials, int g, __mmask8 inPacket,
                                                          const Material* const* distinct, const Color* bases,
                                                          const std::uint32_t* lanesOf, int distinctCount,
                                                          std::span<const PointLight> lights, const double* lamberts,
                                                          const double* highlights, std::size_t stride,
                                                          const std::uint32_t* lit, std::uint32_t highlightsWanted,
                                                          LaneVectors& colours) {
  // The materials' rows: the first material's in every lane, the others' in their lanes.
  RowsEight colour = broadcastEight(bases[0]);
  RowsEight diffuse = broadcastEight(distinct[0]->diffuse);
  RowsEight specular = broadcastEight(distinct[0]->specular);
  for (int d = 1; d < distinctCount; ++d) {
    const __mmask8 lanes = __mmask8(lanesOf[d] >> g);
    if (lanes == 0) continue;
    colour = blendEight(lanes, colour, bases[d]);
    diffuse = blendEight(lanes, diffuse, distinct[d]->diffuse);
    specular = blendEight(lanes, specular, distinct[d]->specular);
  }
  const __mmask8 wanted = __mmask8(highlightsWanted >> g) & inPacket;
  const __m512d least = _mm512_set1_pd(minLightCosine);
  const __m512d zero = _mm512_setzero_pd();
  for (std::size_t j = 0; j < lights.size(); ++j) {
    const double* lambertRow = lamberts + j * stride + g;
    const __m512d lambert = _mm512_maskz_loadu_pd(inPacket, lambertRow);
    // !(lambert >= minLightCosine) skips the light (NaN too: an ordered comparison).
    __mmask8 active = _mm512_mask_cmp_pd_mask(inPacket, lambert, least, _CMP_GE_OQ);
    if (lit != nullptr) active &= __mmask8(lit[j] >> g);
    if (active == 0) continue;
    RowsEight reflected{_mm512_mul_pd(diffuse.x, lambert), _mm512_mul_pd(diffuse.y, lambert),
                        _mm512_mul_pd(diffuse.z, lambert)};
    const __mmask8 asked = active & wanted;
    if (asked != 0) {
      const double* highlightRow = highlights + j * stride + g;
      const __m512d highlight = _mm512_maskz_loadu_pd(asked, highlightRow);
      const __mmask8 positive = _mm512_mask_cmp_pd_mask(asked, highlight, zero, _CMP_GT_OQ);
      if (positive != 0) {
        alignas(64) double powers[8];
        for (unsigned left = positive; left != 0; left &= left - 1) {
          const int i = std::countr_zero(left);
          powers[i] = std::pow(highlightRow[i], materials[g + i]->specularExponent);
        }
        reflected = addProductEight(positive, reflected, specular, _mm512_maskz_load_pd(positive, powers));
      }
    }
    // (shadow * light colour) * reflected, the shadow factor 1.
    const Color lightColour = 1.0 * lights[j].color;
    colour = {_mm512_mask_add_pd(colour.x, active, colour.x, _mm512_mul_pd(_mm512_set1_pd(lightColour.r), reflected.x)),
              _mm512_mask_add_pd(colour.y, active, colour.y, _mm512_mul_pd(_mm512_set1_pd(lightColour.g), reflected.y)),
              _mm512_mask_add_pd(colour.z, active, colour.z, _mm512_mul_pd(_mm512_set1_pd(lightColour.b), reflected.z))};
  }
  _mm512_storeu_pd(colours.x + g, colour.x);
  _mm512_storeu_pd(colours.y + g, colour.y);
  _mm512_storeu_pd(colours.z + g, colour.z);
}

}  // namespace

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

bool localColoursInLanes() {
  static const bool lanes = processorHasAvx512();
  return lanes;
}

void localColours(const Material* const* materials, int count, const Color& globalAmbient,
                  std::span<const PointLight> lights, const double* lamberts, const double* highlights,
                  std::size_t stride, const std::uint32_t* lit, std::uint32_t highlightsWanted,
                  LaneVectors& colours) {
  if (count <= 0) return;
  assert(count <= LaneVectors::capacity);
  // The packet's materials, each with the lanes it covers and its colour before the lights.
  constexpr int capacity = LaneVectors::capacity;
  const Material* distinct[capacity];
  Color bases[capacity];
  std::uint32_t lanesOf[capacity];
  int distinctCount = 0;
  for (int k = 0, d = -1; k < count; ++k) {
    const Material* m = materials[k];
    if (d < 0 || distinct[d] != m) {  // most often the previous hit's
      d = 0;
      while (d < distinctCount && distinct[d] != m) ++d;
      if (d == distinctCount) {
        distinct[d] = m;
        bases[d] = m->emissive + m->ambient * globalAmbient;
        lanesOf[d] = 0;
        ++distinctCount;
      }
    }
    lanesOf[d] |= 1u << k;
  }
  const std::uint32_t inPacket = (1u << count) - 1u;
  if (!localColoursInLanes()) {  // the same, hit by hit
    for (int k = 0; k < count; ++k) {
      const Material& m = *materials[k];
      Color colour = m.emissive + m.ambient * globalAmbient;
      for (std::size_t j = 0; j < lights.size(); ++j) {
        const double lambert = lamberts[j * stride + std::size_t(k)];
        if (!(lambert >= minLightCosine) || (lit != nullptr && ((lit[j] >> k) & 1u) == 0)) continue;
        Color reflected = m.diffuse * lambert;
        const double highlight = highlights[j * stride + std::size_t(k)];
        if (((highlightsWanted >> k) & 1u) != 0 && highlight > 0.0)
          reflected += m.specular * std::pow(highlight, m.specularExponent);
        colour += (1.0 * lights[j].color) * reflected;
      }
      colours.set(k, colour);
    }
    return;
  }
  for (int g = 0; g < count; g += 8)
    localColoursEight(materials, g, __mmask8(inPacket >> g), distinct, bases, lanesOf, distinctCount, lights,
                      lamberts, highlights, stride, lit, highlightsWanted, colours);
}

LaneWidth widestLanes() {
  static const LaneWidth width = processorHasAvx() ? LaneWidth::four : LaneWidth::two;
  return width;
}

void unitDirectionsAndFacingNormals(const LaneVectors& directions, const LaneVectors& normals, int count,
                                    LaneVectors& unit, LaneVectors& facing, LaneWidth width) {
  if (width == LaneWidth::four) unitDirectionsAndFacingNormalsFour(directions, normals, count, unit, facing);
  else unitDirectionsAndFacingNormalsTwo(directions, normals, count, unit, facing);
}

void feelersTowards(const Point3& light, const LaneVectors& points, const LaneVectors& pointErrors,
                    const LaneVectors& geometricNormals, const FeelerOrigins& shared, std::uint32_t wanted,
                    int count, LaneVectors& origins, LaneVectors& directions, LaneWidth width) {
  const std::uint32_t behind =
      width == LaneWidth::four ? sharedFeelersFour(light, points, geometricNormals, shared, count, origins, directions)
                               : sharedFeelersTwo(light, points, geometricNormals, shared, count, origins, directions);
  originsOfTheOthers(points, pointErrors, geometricNormals, shared, wanted, behind, origins, directions);
}

std::uint32_t lightCosines(const Point3& light, const LaneVectors& points, const LaneVectors& unit,
                           const LaneVectors& facing, int count, std::uint32_t highlightsWanted, double* lambert,
                           double* highlight, LaneWidth width) {
  return width == LaneWidth::four
             ? lightCosinesFour(light, points, unit, facing, count, highlightsWanted, lambert, highlight)
             : lightCosinesTwo(light, points, unit, facing, count, highlightsWanted, lambert, highlight);
}

}  // namespace hillray
