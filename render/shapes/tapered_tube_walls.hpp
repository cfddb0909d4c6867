#pragma once
// The tapered tube's two walls along a ray (render/shapes/tapered_tube.hpp): for each wall
// x^2 + y^2 = (r0 + k z)^2, with A t^2 + 2 B t + C = 0 along the ray o + t d and A != 0, the
// stable pair of roots c/q and q/a (q = -(b + sign(b) sqrt(b^2 - a c))), each polished by one
// Newton step on the wall's function along the ray. A ray crossing the thin wall obliquely has
// b^2 - a c cancel; the step restores the digits the pair lost.
//
// Each wall's roots are a chain of a square root and four divisions, and the two walls do not
// depend on each other: taperedWallRootsTogether solves both at once, the quadratics in the
// two lanes of an SSE2 register and the four roots and their polishing in the four lanes of an
// AVX register, with the one-wall function's operations in its order on the same doubles
// (IEEE's square root and division in the lanes are the correctly rounded scalar ones; no
// fused multiply-adds: AVX has none), so every root has the one-wall function's bits.

#include "render/geometry.hpp"

namespace hillray {

// One wall's two polished roots into t[0] (from c/q, 0 where q = 0) and t[1] (from q/a);
// false, t untouched, when the discriminant is negative. a = d.x^2 + d.y^2 - k^2 d.z^2, not 0.
bool taperedWallRoots(const Point3& o, const Vec3& d, double k, double a, double r0,
                      double t[2]);

// Both walls at once where the processor has AVX (render/cpu_features.hpp): the outer wall's
// (r0 = 1) roots into t[0], t[1] and the inner wall's (r0 = innerBase) into t[2], t[3], each
// bit for bit taperedWallRoots'. Bit 0 of the result says the outer wall's discriminant is
// not negative, bit 1 the inner's; a wall whose bit is clear has unspecified roots.
unsigned taperedWallRootsTogether(const Point3& o, const Vec3& d, double k, double a,
                                  double innerBase, double t[4]);

// taperedWallRootsTogether for two rays at once (both a not 0), the four quadratics in the
// four lanes of one AVX register: ray 0's roots into t0 and ray 1's into t1, each as
// taperedWallRootsTogether lays them out and bit for bit its; bits 0 and 1 of the result are
// ray 0's mask, bits 2 and 3 ray 1's. Only where the processor has AVX.
unsigned taperedWallRootsOfTwoRays(const Point3& o0, const Vec3& d0, double a0, const Point3& o1,
                                   const Vec3& d1, double a1, double k, double innerBase,
                                   double t0[4], double t1[4]);

}  // namespace hillray
