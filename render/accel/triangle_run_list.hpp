#pragma once
// A small mesh's triangles without Embree: the mesh's runs of triangles (the groups Embree
// would hold, embree_triangles.hpp) as a flat list of boxes in double, each ray tested against
// every box (four boxes to an AVX register where the processor has AVX), and the owner's exact
// test in double on the triangles of the runs whose box the ray meets. Opening Embree costs a
// process some 8 ms of CPU and 300 fresh pages (its library and TBB loaded and relocated, its
// device and threads), which a mesh of a few dozen runs never earns back: an extrusion's 84
// triangles cost a whole render more than a cube in the same place (docs/tracing-speed-meshes.md).
// Which meshes take this list and which Embree: triangle_accelerator.hpp.
//
// Why the answer is the one testing every triangle gives, and so Embree's. Each run's box is its
// triangles' exact box widened by Embree's margin, 2^-18 (S + L) (S the largest coordinate of
// the box of all runs, L its diagonal; embree_bvh.hpp). Embree's argument (embree_bvh.hpp, "Why
// no hit is lost") is that a triangle the exact test accepts for a ray holds a point within the
// ray's own error reach e of a point X of the exact ray, and that the primitive's widened box
// holds the ball of radius margin - 3 e >= 5/8 margin round X when e <= margin / 8; a float
// copy of the ray within rho of the exact one, and Embree's float box tests, then pass through
// that ball. Here no copy is made: the exact ray itself is tested, in double, by RayBoxTest's
// slab test (ray_box.hpp), which never rejects a box the ray meets, over t in [0, infinity).
// The exact ray passes through X, so it meets the box, whatever t(X)'s sign within the ball
// (an X behind the origin by less than the ball's radius puts the origin inside the box). So
// every run Embree's argument has Embree visit is visited here, with rho = 0 and no float
// rounding in the box test: a strictly stronger position than Embree's. A ray whose own error
// reach exceeds margin / 8 (ownErrorFits, the formula of embree_bvh.cpp) is tested against
// every run, as Embree answers it (notRepresentable). Of the runs met, the exact tests are
// asked in ascending order with each ray's limit lowered to its best t so far: a hit at that
// very t in a later run has a higher triangle index and loses the tie anyway, so the answer is
// the least (t, triangle) over all the triangles the exact test accepts, which is what Embree's
// path and the brute-force reference give (of equal t the lowest index).
//
// Packets. Each lane is its own ray with its own runs met (its own box tests), its own limit
// and its own exact test; the lanes that meet a run go to the exact tests together (the
// packet's tests share the run's gathered corners), which never changes a lane's answer.

#include "render/accel/embree_triangles.hpp"
#include "render/accel/ray_box.hpp"
#include "render/geometry.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace hillray {

class TriangleRunList {
 public:
  // Runs are box-tested 64 at a time (a 64-bit mask of the runs met), in ascending order.
  static constexpr std::size_t runsPerMask = 64;

  TriangleRunList() = default;
  // Over the triangles of `triangles` in runs as `starts` gives them (EmbreeTriangles::group:
  // the first triangle of each run, then the triangle count). The arrays are read during the
  // build only.
  TriangleRunList(const TriangleArrays& triangles, std::vector<std::uint32_t> starts);

  using Nearest = EmbreeTriangles::Nearest;
  // As EmbreeTriangles' (the file comment): the same answers.
  Nearest nearest(const Ray& ray, double tMin, double tMax, const ExactTriangleTest& exact) const;
  bool any(const Ray& ray, double tMin, double tMax, const ExactTriangleTest& exact) const;
  std::uint32_t nearestPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                              std::uint32_t lanes, const ExactTrianglePacketTest& exact,
                              std::span<Nearest> out) const;
  std::uint32_t anyPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                          std::uint32_t lanes, const ExactTrianglePacketTest& exact) const;

  std::size_t groupCount() const { return runCount_; }
  double margin() const { return margin_; }
  // Bytes of the boxes and the run table.
  std::size_t memoryBytes() const {
    return boxes_.capacity() * sizeof(double) + starts_.capacity() * sizeof(std::uint32_t);
  }
  // How a ray is tested against the runs' boxes: not at all (no direction, or a NaN one:
  // nothing to meet), every run (its own error reach does not fit the margin), or by its box
  // tests.
  struct RayRuns {
    enum class Kind { none, every, boxes } kind = Kind::none;
    RayBoxTest boxTest;
  };
  RayRuns rayRuns(const Ray& ray) const;
  // Bit k: the ray may meet run runsPerMask * mask + k.
  std::uint64_t runsMet(const RayRuns& ray, std::size_t mask) const;
  // The box tests of runsMet one run at a time through RayBoxTest::meets (for tests: what the
  // four-wide form must give bit for bit).
  std::uint64_t runsMetOneByOne(const RayBoxTest& ray, std::size_t mask) const;
  std::size_t maskCount() const { return (runCount_ + runsPerMask - 1) / runsPerMask; }

 private:
  // The runs' widened boxes by coordinate, in blocks of four runs: block b holds lower x, y, z
  // and upper x, y, z of runs 4b .. 4b + 3 as six groups of four doubles (a block's places
  // past the count repeat the last run's box and are never reported: runsMet masks them off).
  std::vector<double> boxes_;
  std::vector<std::uint32_t> starts_;
  std::size_t runCount_ = 0;
  double margin_ = 0.0;
  double extent_ = 0.0;  // S
  bool fourWide_ = false;

  std::uint64_t runsOfMask(std::size_t mask) const;  // the bits of the runs that exist
};

}  // namespace hillray
