#pragma once
// A conservative float pre-test of the edge stage of the mesh's exact triangle test
// (triangle_mesh.cpp), for up to four triangles at once (one SSE lane each): it clears a
// triangle's bit only when the exact test in double certainly rejects it at its edge
// functions, so which triangles the exact test accepts, and what it computes for them, do not
// change; it only spares the double test of the triangles a ray clearly passes beside (most
// of those Embree's boxes offer: a feeler leaving the surface visits two runs of four).
//
// What it must not get wrong. The exact test computes, in double, from the float vertex v
// (exact in double) and the ray origin o (double): q = v - o, the sheared p.x = q[kx] +
// sx q[kz], p.y = q[ky] + sy q[kz] (sx, sy the ray's shear, double), and the edge functions
// e0 = p1.x p2.y - p1.y p2.x (and cyclically); it rejects when some e is < 0 and some > 0.
// The filter computes the same formulas in float from o_f = float(o), sx_f = float(sx), and
// rejects only when some float e is below -C and some above +C, C bounding the distance
// between the float e and the double one. With u = 2^-24 (float's unit roundoff), R = max|o|
// + max|v| (max norms: the mesh's bounds) and E the exact real value of the double test's
// formulas on its own inputs (q = v - o exactly, sx, sy as given):
//   |q_f - (v - o)| <= (2 + u) u R                     (the rounding of o, then of v - o_f),
//   |p_f.x - P.x| <= 6.11 u R + 1.01 u |p_f.x| <= eps_X = 7 u R + 2 u X,
// where X = max over the three corners of |p_f.x| (likewise eps_Y, Y); then, with two rounded
// products and one rounded difference,
//   |e_f - E| <= B + 1.01 u |e_f|,  B = 2 u X Y + 2 (X eps_Y + Y eps_X + eps_X eps_Y);
// and the double test's own e is within 2^-44 R^2 + 2^-52 |e_f| of E (the same analysis with
// 2^-53, every magnitude at most 2.1 R). So |e_f| (1 - 2^-23) > B + T, T = 2^-44 R^2 + 2^-100
// (the last for float underflow, which only happens below 2^-126, while R >= 2^-30 keeps every
// bound term normal), gives the double e the sign of e_f, and nonzero. B is computed in float
// from non-negative terms in at most 12 roundings (relative error < 2^-20), so C = (B + T)
// (1 + 2^-16), rounded, is at least (B + T) / (1 - 2^-23). Outside 2^-30 <= R <= 2^40 (no
// overflow anywhere below 2^83) the filter keeps every triangle; a NaN never rejects.

#include <cstdint>

namespace hillray {

class TriangleEdgeFilter {
 public:
  static constexpr int width = 4;  // triangles per call

  TriangleEdgeFilter() = default;
  // For the ray of the exact test: its origin, axis permutation and shear as that test has
  // them, and the largest vertex coordinate magnitude of the mesh (max norm of its bounds).
  // `closingSlack` widens the threshold: the exact test closes a triangle whose edge functions
  // are within its slack of one sign (a ray with an error bound, triangle_mesh.cpp's
  // closedEdges, never more than this), so the filter keeps those too.
  TriangleEdgeFilter(const double origin[3], const int axes[3], double sx, double sy,
                     double largestVertexCoordinate, double closingSlack = 0.0) {
    set(origin, axes, sx, sy, largestVertexCoordinate, closingSlack);
  }
  // The same, made in place (a filter built elsewhere and copied in was a store-forwarding
  // stall on every ray's set-up).
  void set(const double origin[3], const int axes[3], double sx, double sy,
           double largestVertexCoordinate, double closingSlack = 0.0);

  // The corners of up to `width` consecutive triangles, gathered once for every ray that
  // tests them (Embree offers a run to several rays of a packet at a time): corner c's
  // coordinate a of triangle k at coordinate[c][a][k], lanes past the count repeating
  // triangle 0. The gather through the index and vertex arrays is most of the pre-test's
  // work; what follows it depends on the ray.
  struct Corners {
    alignas(16) float coordinate[3][3][width];
  };
  // For `count` (1 to width) consecutive triangles, the first's three uint32 corner indices
  // at `corners` and each next one `stride` bytes on, vertex i at positions[3i..3i+2].
  static void gather(const float* positions, const void* corners, unsigned stride, unsigned count,
                     Corners& out);

  // Bit k set when triangle k of those `count` may pass the exact test's edge stage, clear
  // when it certainly fails. The same bits whether the corners were gathered for this ray or
  // for another (the same floats, the same operations after them).
  unsigned mayPass(const Corners& corners, unsigned count) const;
  // gather, then mayPass (nothing gathered when the filter keeps everything anyway).
  unsigned mayPass(const float* positions, const void* corners, unsigned stride,
                   unsigned count) const;

  // mayPass of two rays over the same corners at once, ray a's in the low half of an AVX
  // register and b's in the high half (two rays of a packet offered the same run: Embree's
  // packet traversal offers a run to several at a time): lane by lane the same float
  // operations as mayPass, none fused, so passA and passB are the bits mayPass gives each.
  // Both filters active; the processor runs AVX (processorHasAvx).
  static void mayPassTwo(const Corners& corners, unsigned count, const TriangleEdgeFilter& a,
                         const TriangleEdgeFilter& b, unsigned& passA, unsigned& passB);

  bool active() const { return active_; }

 private:
  bool active_ = false;
  int axes_[3] = {0, 1, 2};
  float origin_[3] = {};  // float(o), permuted: x, y, z of the sheared frame
  float sx_ = 0.0f, sy_ = 0.0f;
  float errorOfQ_ = 0.0f;   // 7 u R, rounded up
  float threshold_ = 0.0f;  // T = 2^-44 R^2 + 2^-100, rounded up
};

}  // namespace hillray
