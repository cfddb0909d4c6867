#pragma once
// Triangles through Embree: Embree's BVH (embree_bvh.hpp) over small groups of a mesh's
// triangles, each group one primitive whose box is the group's; the owner's exact test in
// double decides every triangle of every group Embree visits (ExactTriangleTest: the mesh's
// watertight test), so the nearest hit is exactly the one testing every triangle finds (the
// argument is in embree_bvh.hpp), and hit points keep their error bounds. Of equal t the
// lowest triangle index wins.
//
// Groups are runs of at most groupSize consecutive triangles, cut where the next triangle is
// far from the run (its box would more than double the run's diagonal): meshes read from
// files list neighbouring faces together, so the file order is kept when its runs average at
// least 2.5 triangles; otherwise (a shuffled soup) triangles are sorted along a Morton curve
// first (TriangleGrouping::order).

#include "render/accel/embree_bvh.hpp"
#include "render/geometry.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace hillray {

class ExactTriangleTest {
 public:
  // The exact test of the triangles [first, end) of one group for the query's ray: the
  // nearest hit with tMin < t < tMax, its t and triangle (of equal t the lowest index).
  virtual bool nearest(std::uint32_t first, std::uint32_t end, double tMin, double tMax,
                       double& t, std::uint32_t& triangle) const = 0;
  // Whether one of them has a hit with tMin < t < tMax.
  virtual bool any(std::uint32_t first, std::uint32_t end, double tMin, double tMax) const = 0;

 protected:
  ~ExactTriangleTest() = default;
};

// The exact tests of a packet's rays taken together (EmbreeTriangles::nearestPacket,
// anyPacket): one call for all the lanes Embree offers a group to at once. Lane by lane the
// answers of that lane's own ExactTriangleTest.
class ExactTrianglePacketTest {
 public:
  // For k < count (at most PrimitivePacketTest::maxLanes), lane lanes[k]: its exact test of
  // the triangles [first, end): the nearest hit with tMin < t < tMax[k], its t into t[k] and
  // triangle into triangle[k] (of equal t the lowest index), and bit k of the answer set;
  // the entries of lanes without a hit are left alone.
  virtual std::uint32_t nearest(std::uint32_t first, std::uint32_t end, const unsigned* lanes, unsigned count,
                                double tMin, const double* tMax, double* t,
                                std::uint32_t* triangle) const = 0;
  // For k < count: bit k when lane lanes[k] has a hit in them with tMin < t < tMax[k].
  virtual std::uint32_t any(std::uint32_t first, std::uint32_t end, const unsigned* lanes, unsigned count,
                            double tMin, const double* tMax) const = 0;

 protected:
  ~ExactTrianglePacketTest() = default;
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

  // How to store and group the triangles (the file comment).
  static TriangleGrouping group(const TriangleArrays& triangles);

  EmbreeTriangles() = default;
  // Over shared arrays, which must outlive this and not move, the triangles in the order
  // group() asked for and `starts` as it gave them.
  EmbreeTriangles(const TriangleArrays& triangles, std::vector<std::uint32_t> starts);

  struct Nearest {
    bool found = false;
    std::uint32_t triangle = 0;
    double t = 0.0;
  };
  // The exact nearest hit with tMin < t < tMax (tMin >= 0).
  Nearest nearest(const Ray& ray, double tMin, double tMax, const ExactTriangleTest& exact) const;
  // Whether there is any exact hit with tMin < t < tMax.
  bool any(const Ray& ray, double tMin, double tMax, const ExactTriangleTest& exact) const;
  // The nearest hits of the rays of `lanes` (bit i: rays[i], lane i of `exact` its test),
  // through Embree's packets (EmbreeBvh::nearestPacket): out[i] bit for bit nearest(rays[i],
  // tMin, tMax[i], that lane's own test). Returns the lanes found.
  std::uint32_t nearestPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                              std::uint32_t lanes, const ExactTrianglePacketTest& exact,
                              std::span<Nearest> out) const;
  // Whether each ray of `lanes` has any exact hit, through Embree's occlusion packets
  // (EmbreeBvh::anyPacket): bit i is any(rays[i], tMin, tMax[i], that lane's own test).
  std::uint32_t anyPacket(std::span<const Ray> rays, double tMin, std::span<const double> tMax,
                          std::uint32_t lanes, const ExactTrianglePacketTest& exact) const;

  std::size_t groupCount() const { return bvh_.size(); }
  double margin() const { return bvh_.margin(); }
  // Meshes' Embree structures built in this process so far.
  static std::uint64_t buildCount();
  // Bytes of Embree's structure and of the group table.
  std::size_t memoryBytes() const {
    return bvh_.memoryBytes() + starts_.capacity() * sizeof(std::uint32_t);
  }

 private:
  std::vector<std::uint32_t> starts_;
  EmbreeBvh bvh_;
};

}  // namespace hillray
