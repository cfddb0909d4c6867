#pragma once
// Triangles through Embree: Embree's BVH (built in parallel, traversed with its SIMD float
// kernels) over small groups of a mesh's triangles, each group an Embree user primitive whose
// box is the group's, widened by `margin`. Embree decides which groups a ray can meet; the
// owner's exact test in double decides every triangle in them (ExactTriangleTest: the mesh's
// watertight test), so the nearest hit is exactly the one testing every triangle finds, and
// hit points keep their error bounds.
//
// Why no hit is lost. Embree traces a float copy of the ray, parameterised by distance s: its
// origin is the exact ray's point at tMin, rounded to float (or, when that point is farther
// out than S + L in max norm, the point where the ray enters the mesh's box), its direction
// the exact one normalised and rounded. Let S = max |box coordinate| and L = the box's
// diagonal. Within the box the float copy lies within rho = 3 sqrt(3) u (S + L) of the exact
// ray (u = 2^-24: the rounding of its origin, of max norm at most S + L, and of its direction
// over a distance up to 2 (S + L)), and Embree's box tests err by a few u of the coordinates
// (at most 8 u (S + L)). margin = 2^-18 (S + L) = 64 u (S + L) is several times their sum. A
// triangle the exact ray meets at X, with tMin < t < tMax, lies in a group whose widened box
// holds the ball of radius margin round X; the float copy passes within rho of X, so it runs
// through that ball, and so through the box, over an interval of s round s(X) far longer than
// any error of Embree's test: Embree visits the group, provided its s interval holds
// s(X) +- margin. It does: the float copy starts 2 margin before tMin (or the box entry), runs
// to 2 margin past tMax (or the box exit), and each nearer exact hit found lowers its far end
// only to that hit's s plus 2 margin. The candidates are tested in Embree's order; the best is
// the least t, and of equal t the lowest triangle index, so the answer does not depend on that
// order (nor, so, on the BVH or the thread count).
//
// Groups are runs of at most groupSize consecutive triangles, cut where the next triangle is
// far from the run (its box would more than double the run's diagonal): meshes read from
// files list neighbouring faces together, so the file order is kept when its runs average at
// least 2.5 triangles; otherwise (a shuffled soup) triangles are sorted along a Morton curve
// first (TriangleGrouping::order).
//
// A ray whose float copy cannot be made within the margin (an origin some 10^9 mesh sizes
// away, whose start point's own rounding would exceed it) is answered by testing every
// triangle.

#include "render/geometry.hpp"

#include <embree3/rtcore.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace hillray {

class ExactTriangleTest {
 public:
  // The exact test of `triangle` for the query's ray: a hit with tMin < t < tMax, its t.
  virtual bool test(std::uint32_t triangle, double tMin, double tMax, double& t) const = 0;

 protected:
  ~ExactTriangleTest() = default;
};

// The shared arrays Embree's groups refer to: vertex i at positions[3i..3i+2]; triangle j's
// corner indices the first 3 uint32 at indices + j * indexStride bytes.
struct TriangleArrays {
  const float* positions = nullptr;
  const void* indices = nullptr;
  std::size_t indexStride = 0;
  std::size_t triangleCount = 0;

  const std::uint32_t* corners(std::size_t triangle) const {
    return reinterpret_cast<const std::uint32_t*>(static_cast<const unsigned char*>(indices) +
                                                  triangle * indexStride);
  }
};

struct TriangleGrouping {
  std::vector<std::uint32_t> order;   // empty: keep the given order; else the new order
  std::vector<std::uint32_t> starts;  // first triangle of each group (in the new order), then
                                      // the triangle count
};

class EmbreeTriangles {
 public:
  static constexpr std::uint32_t groupSize = 4;
  static constexpr double marginScale = 0x1p-18;  // margin = marginScale (S + L)

  // How to store and group the triangles (the file comment).
  static TriangleGrouping group(const TriangleArrays& triangles);

  EmbreeTriangles();
  // Over shared arrays, which must outlive this and not move, the triangles in the order
  // group() asked for and `starts` as it gave them. `bounds` holds every vertex.
  EmbreeTriangles(const TriangleArrays& triangles, std::vector<std::uint32_t> starts,
                  const Bounds3& bounds);
  ~EmbreeTriangles();
  EmbreeTriangles(EmbreeTriangles&& other) noexcept;
  EmbreeTriangles& operator=(EmbreeTriangles&& other) noexcept;
  EmbreeTriangles(const EmbreeTriangles&) = delete;
  EmbreeTriangles& operator=(const EmbreeTriangles&) = delete;

  struct Nearest {
    bool found = false;
    std::uint32_t triangle = 0;
    double t = 0.0;
  };
  // The exact nearest hit with tMin < t < tMax.
  Nearest nearest(const Ray& ray, double tMin, double tMax, const ExactTriangleTest& exact) const;
  // Whether there is any exact hit with tMin < t < tMax.
  bool any(const Ray& ray, double tMin, double tMax, const ExactTriangleTest& exact) const;

  std::size_t groupCount() const { return starts_.empty() ? 0 : starts_.size() - 1; }
  double margin() const { return margin_; }
  // Bytes Embree allocated for the structure (its memory monitor, counted over the build)
  // and of the group table.
  std::size_t memoryBytes() const { return embreeBytes_ + starts_.capacity() * sizeof(std::uint32_t); }
  // Embree scenes built in this process so far.
  static std::uint64_t buildCount();

  struct Query;   // one query's state, seen by Embree's callbacks (embree_triangles.cpp)
  struct Source;  // what the bounds callback reads at build time

 private:
  struct FloatRay;
  enum class Copy { made, nothingToMeet, notRepresentable };
  Copy floatRay(const Ray& ray, double tMin, double tMax, FloatRay& out) const;
  template <class Visit>
  void everyTriangle(Visit&& visit) const;

  RTCScene scene_ = nullptr;
  std::unique_ptr<Source> source_;
  std::vector<std::uint32_t> starts_;
  Bounds3 bounds_;
  double margin_ = 0.0;
  double reach_ = 0.0;  // S + L: float copies start no farther out (max norm)
  std::size_t embreeBytes_ = 0;
};

}  // namespace hillray
