#pragma once
// Bit-for-bit comparisons for the tests that hold a faster path to the general one (packets
// against single rays, SIMD forms against scalar ones): doubles compared by their bits, so
// -0 differs from +0 and a NaN equals only itself.

#include "render/geometry.hpp"
#include "render/intersection.hpp"
#include "render/lane_vectors.hpp"
#include "render/render_statistics.hpp"
#include "render/shapes/shape.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <span>
#include <vector>

namespace hillray::testing_support {

inline bool sameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

inline bool sameBits(const Vec3& a, const Vec3& b) {
  return sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.z, b.z);
}

inline bool sameBits(const ShapeHit& a, const ShapeHit& b) {
  return sameBits(a.t, b.t) && sameBits(a.point, b.point) && sameBits(a.pointError, b.pointError) &&
         sameBits(a.normal, b.normal) && sameBits(a.geometricNormal, b.geometricNormal);
}

inline bool sameBits(const SurfaceInteraction& a, const SurfaceInteraction& b) {
  return sameBits(a.t, b.t) && sameBits(a.point, b.point) && sameBits(a.pointError, b.pointError) &&
         sameBits(a.normal, b.normal) && sameBits(a.geometricNormal, b.geometricNormal) &&
         a.object == b.object;
}

// The counters (threadCounters) a packet's query adds, set aside: run() makes the query and
// puts the counters back as they were before it, so that the same queries made next ray by ray
// can be held to the packet's count of intersection tests and hits, kind by kind.
class PacketCounters {
 public:
  template <class Query>
  auto run(const Query& query) {
    before_ = threadCounters();
    const auto answer = query();
    afterPacket_ = threadCounters();
    threadCounters() = before_;
    return answer;
  }
  // The counters as they were before the packet's query (and after it, once run() is done).
  const ThreadCounters& before() const { return before_; }
  // Whether the queries since run() counted the tests and hits of each kind the packet did.
  ::testing::AssertionResult sameTestsAndHits() const {
    const ThreadCounters& now = threadCounters();
    for (int k = 0; k < shapeKindIdCount; ++k) {
      if (afterPacket_.intersectionTests[k] != now.intersectionTests[k] ||
          afterPacket_.intersectionHits[k] != now.intersectionHits[k]) {
        return ::testing::AssertionFailure()
               << shapeKindIdName(ShapeKindId(k)) << ": the packet counted "
               << afterPacket_.intersectionTests[k] - before_.intersectionTests[k] << " tests and "
               << afterPacket_.intersectionHits[k] - before_.intersectionHits[k] << " hits, the rays one by one "
               << now.intersectionTests[k] - before_.intersectionTests[k] << " and "
               << now.intersectionHits[k] - before_.intersectionHits[k];
      }
    }
    return ::testing::AssertionSuccess();
  }

 private:
  ThreadCounters before_;
  ThreadCounters afterPacket_;
};

// Whether the packet's answer `found` and hits `viaPacket`, its statistics set aside by
// `counters` (PacketCounters::run), are each ray's own as intersect finds it alone: success
// when every ray hits or misses alike, every hit is the single ray's bit for bit, and the
// render statistics count the same tests and hits. `single` receives the single rays' hits,
// `hitLanes` the lanes that hit.
inline ::testing::AssertionResult packetHitsAreEachRaysOwn(const SceneIntersector& intersector,
                                                           std::span<const Ray> rays, std::uint32_t found,
                                                           const std::vector<SurfaceInteraction>& viaPacket,
                                                           const PacketCounters& counters,
                                                           std::vector<SurfaceInteraction>& single,
                                                           std::uint32_t& hitLanes) {
  single.assign(rays.size(), SurfaceInteraction{});
  hitLanes = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const bool alone = intersector.intersect(rays[i], infinity, single[i]);
    if (((found >> i) & 1u) != (alone ? 1u : 0u)) {
      return ::testing::AssertionFailure() << "ray " << i << (alone ? " hits alone, not in the packet"
                                                                    : " hits in the packet, not alone");
    }
    if (!alone) continue;
    hitLanes |= 1u << i;
    if (!sameBits(viaPacket[i], single[i])) {
      return ::testing::AssertionFailure() << "ray " << i << ": the packet's hit is not the single ray's";
    }
  }
  if (rays.size() < 32 && (found >> rays.size()) != 0u) {
    return ::testing::AssertionFailure() << "hits reported for lanes past the packet";
  }
  return counters.sameTestsAndHits();
}

// Traces `rays` as one packet (SceneIntersector::intersectPacket) and each alone
// (intersect): packetHitsAreEachRaysOwn.
inline ::testing::AssertionResult packetIsEachRaysOwn(const SceneIntersector& intersector,
                                                      std::span<const Ray> rays,
                                                      std::vector<SurfaceInteraction>& single,
                                                      std::uint32_t& hitLanes) {
  std::vector<SurfaceInteraction> viaPacket(rays.size());
  PacketCounters counters;
  const std::uint32_t found = counters.run([&] { return intersector.intersectPacket(rays, viaPacket); });
  return packetHitsAreEachRaysOwn(intersector, rays, found, viaPacket, counters, single, hitLanes);
}

// The same for camera rays (each from rays[0]'s origin, carrying no error) through the camera's
// entry, laid out by coordinate (SceneIntersector::intersectCameraPacket), with `candidates`
// (made for a region holding the rays) or without (the BVH's walk). The lanes past the rays
// hold the first ray reversed, which no answer may take in.
inline ::testing::AssertionResult cameraPacketIsEachRaysOwn(const SceneIntersector& intersector,
                                                            std::span<const Ray> rays,
                                                            std::vector<SurfaceInteraction>& single,
                                                            std::uint32_t& hitLanes,
                                                            const SceneIntersector::CameraCandidates* candidates) {
  const int count = int(rays.size());
  LaneVectors eye, directions;
  for (int i = 0; i < filledLanes(count); ++i) {
    eye.set(i, rays[0].origin);
    directions.set(i, i < count ? rays[std::size_t(i)].direction : -rays[0].direction);
  }
  std::vector<SurfaceInteraction> viaPacket(rays.size());
  PacketCounters counters;
  const std::uint32_t found =
      counters.run([&] { return intersector.intersectCameraPacket(eye, directions, count, viaPacket, candidates); });
  return packetHitsAreEachRaysOwn(intersector, rays, found, viaPacket, counters, single, hitLanes);
}

}  // namespace hillray::testing_support
