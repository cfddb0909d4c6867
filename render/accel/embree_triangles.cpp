#include "render/accel/embree_triangles.hpp"


#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <utility>

namespace hillray {
namespace {

constexpr float floatInfinity = std::numeric_limits<float>::infinity();

struct FloatBox {
  float lower[3] = {floatInfinity, floatInfinity, floatInfinity};
  float upper[3] = {-floatInfinity, -floatInfinity, -floatInfinity};

  void include(const float* p) {
    for (int a = 0; a < 3; ++a) {
      lower[a] = std::min(lower[a], p[a]);
      upper[a] = std::max(upper[a], p[a]);
    }
  }
  void include(const FloatBox& b) {
    include(b.lower);
    include(b.upper);
  }
  double diagonal() const {
    double sum = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double e = double(upper[a]) - double(lower[a]);
      sum += e * e;
    }
    return std::sqrt(sum);
  }
};

FloatBox triangleBox(const TriangleArrays& triangles, std::size_t triangle) {
  FloatBox box;
  const std::uint32_t* corners = triangles.corners(triangle);
  for (int c = 0; c < 3; ++c) box.include(triangles.positions + 3 * std::size_t(corners[c]));
  return box;
}

// A run grows while the next triangle's box at most doubles its diagonal (the next face is a
// neighbour, not a jump across the mesh).
constexpr double runGrowthLimit = 2.0;
// Runs shorter than this on average mean the order is not spatial: sort first.
constexpr double shortestUsefulRuns = 2.5;

std::vector<std::uint32_t> runStarts(const TriangleArrays& triangles,
                                     const std::vector<std::uint32_t>* order) {
  std::vector<std::uint32_t> starts;
  FloatBox run;
  std::uint32_t inRun = 0;
  for (std::size_t i = 0; i < triangles.triangleCount; ++i) {
    const FloatBox box = triangleBox(triangles, order != nullptr ? (*order)[i] : i);
    FloatBox merged = run;
    merged.include(box);
    const bool fresh =
        inRun == 0 || inRun == EmbreeTriangles::groupSize ||
        merged.diagonal() > runGrowthLimit * std::max(run.diagonal(), box.diagonal());
    if (fresh) {
      starts.push_back(static_cast<std::uint32_t>(i));
      run = box;
      inRun = 1;
    } else {
      run = merged;
      ++inRun;
    }
  }
  starts.push_back(static_cast<std::uint32_t>(triangles.triangleCount));
  return starts;
}

// Spreads the low 10 bits of x to every third bit.
std::uint32_t spreadBits(std::uint32_t x) {
  x &= 0x3ffu;
  x = (x | (x << 16)) & 0x030000ffu;
  x = (x | (x << 8)) & 0x0300f00fu;
  x = (x | (x << 4)) & 0x030c30c3u;
  x = (x | (x << 2)) & 0x09249249u;
  return x;
}

// The triangles along a Morton curve over their box centres (10 bits an axis); ties keep the
// given order.
std::vector<std::uint32_t> mortonOrder(const TriangleArrays& triangles) {
  FloatBox all;
  for (std::size_t i = 0; i < triangles.triangleCount; ++i) all.include(triangleBox(triangles, i));
  std::vector<std::uint64_t> keys(triangles.triangleCount);
  for (std::size_t i = 0; i < triangles.triangleCount; ++i) {
    const FloatBox box = triangleBox(triangles, i);
    std::uint32_t code = 0;
    for (int a = 0; a < 3; ++a) {
      const double extent = double(all.upper[a]) - double(all.lower[a]);
      const double centre = 0.5 * (double(box.lower[a]) + double(box.upper[a]));
      const double unit = extent > 0.0 ? (centre - double(all.lower[a])) / extent : 0.0;
      const auto cell = static_cast<std::uint32_t>(std::clamp(unit * 1024.0, 0.0, 1023.0));
      code |= spreadBits(cell) << a;
    }
    keys[i] = (std::uint64_t(code) << 32) | i;
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::uint32_t> order(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) order[i] = static_cast<std::uint32_t>(keys[i]);
  return order;
}

}  // namespace

TriangleGrouping EmbreeTriangles::group(const TriangleArrays& triangles) {
  TriangleGrouping grouping;
  grouping.starts = runStarts(triangles, nullptr);
  const std::size_t runs = grouping.starts.size() - 1;
  if (runs > 0 && double(triangles.triangleCount) / double(runs) < shortestUsefulRuns) {
    grouping.order = mortonOrder(triangles);
    grouping.starts = runStarts(triangles, &grouping.order);
  }
  return grouping;
}

namespace {

std::atomic<std::uint64_t> meshBuilds{0};

// std::nextafter(x, +infinity), inline (the library call was a call per lane and callback):
// +infinity and a NaN stay, a zero becomes the least subnormal, any other value moves one step
// up (its bits one up above zero, one down below).
inline double stepUp(double x) {
  if (!(x < infinity)) return x;
  if (x == 0.0) return std::numeric_limits<double>::denorm_min();
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits += x > 0.0 ? 1u : ~std::uint64_t(0);
  std::memcpy(&x, &bits, sizeof bits);
  return x;
}

// The exact test's open limit for a query's limit: past it by an ulp where a hit at the
// limit itself may still win (on its id), the limit otherwise.
inline double exactLimit(double limit, bool included) { return included ? stepUp(limit) : limit; }

// A group's triangles through the owner's exact test.
class GroupTest final : public PrimitiveTest {
 public:
  GroupTest() = default;
  GroupTest(const std::vector<std::uint32_t>& starts, const ExactTriangleTest& exact)
      : starts_(&starts), exact_(&exact) {}

  bool test(std::uint32_t group, double tMin, double tMax, bool includeTMax, double& t,
            std::uint32_t& id) const override {
    const double limit = exactLimit(tMax, includeTMax);
    return exact_->nearest((*starts_)[group], (*starts_)[group + 1], tMin, limit, t, id);
  }

  bool any(std::uint32_t group, double tMin, double tMax) const override {
    return exact_->any((*starts_)[group], (*starts_)[group + 1], tMin, tMax);
  }

 private:
  const std::vector<std::uint32_t>* starts_ = nullptr;
  const ExactTriangleTest* exact_ = nullptr;
};

// A packet's groups through the owner's exact tests of all the lanes of a callback at once;
// each lane's limit as GroupTest makes it.
class GroupPacketTest final : public PrimitivePacketTest {
 public:
  GroupPacketTest(const std::vector<std::uint32_t>& starts, const ExactTrianglePacketTest& exact)
      : starts_(&starts), exact_(&exact) {}

  std::uint32_t test(std::uint32_t group, const unsigned* lanes, unsigned count, double tMin,
                     const double* limit, std::uint32_t includeLimit, double* t,
                     std::uint32_t* id) const override {
    double tMax[maxLanes];
    for (unsigned k = 0; k < count; ++k)
      tMax[k] = exactLimit(limit[k], (includeLimit >> k & 1) != 0);
    return exact_->nearest((*starts_)[group], (*starts_)[group + 1], lanes, count, tMin, tMax, t, id);
  }

  std::uint32_t any(std::uint32_t group, const unsigned* lanes, unsigned count, double tMin,
                    const double* tMax) const override {
    return exact_->any((*starts_)[group], (*starts_)[group + 1], lanes, count, tMin, tMax);
  }

 private:
  const std::vector<std::uint32_t>* starts_;
  const ExactTrianglePacketTest* exact_;
};

}  // namespace

EmbreeTriangles::EmbreeTriangles(const TriangleArrays& triangles, std::vector<std::uint32_t> starts)
    : starts_(std::move(starts)) {
  if (triangles.triangleCount == 0 || starts_.size() < 2) return;
  auto boxOf = [&](std::uint32_t group) {
    FloatBox box;
    for (std::uint32_t t = starts_[group]; t < starts_[group + 1]; ++t)
      box.include(triangleBox(triangles, t));
    return Bounds3{Point3(box.lower[0], box.lower[1], box.lower[2]),
                   Point3(box.upper[0], box.upper[1], box.upper[2])};
  };
  bvh_ = EmbreeBvh(starts_.size() - 1, boxOf, "building a triangle mesh's BVH");
  meshBuilds.fetch_add(1, std::memory_order_relaxed);
}

std::uint64_t EmbreeTriangles::buildCount() { return meshBuilds.load(std::memory_order_relaxed); }

EmbreeTriangles::Nearest EmbreeTriangles::nearest(const Ray& ray, double tMin, double tMax,
                                                  const ExactTriangleTest& exact) const {
  const EmbreeBvh::Nearest hit = bvh_.nearest(ray, tMin, tMax, GroupTest(starts_, exact));
  return Nearest{hit.found, hit.id, hit.t};
}

std::uint32_t EmbreeTriangles::nearestPacket(std::span<const Ray> rays, double tMin,
                                             std::span<const double> tMax, std::uint32_t lanes,
                                             const ExactTrianglePacketTest& exact,
                                             std::span<Nearest> out) const {
  UnsetLanes<EmbreeBvh::Nearest, 32> hits;  // the lanes found only
  const std::uint32_t found =
      bvh_.nearestPacket(rays, tMin, tMax, lanes, GroupPacketTest(starts_, exact), std::span(hits.lanes, rays.size()));
  for (std::uint32_t left = found; left != 0; left &= left - 1) {
    const int i = std::countr_zero(left);
    out[std::size_t(i)] = Nearest{true, hits[i].id, hits[i].t};
  }
  return found;
}

std::uint32_t EmbreeTriangles::anyPacket(std::span<const Ray> rays, double tMin,
                                         std::span<const double> tMax, std::uint32_t lanes,
                                         const ExactTrianglePacketTest& exact) const {
  return bvh_.anyPacket(rays, tMin, tMax, lanes, GroupPacketTest(starts_, exact));
}

bool EmbreeTriangles::any(const Ray& ray, double tMin, double tMax,
                          const ExactTriangleTest& exact) const {
  return bvh_.any(ray, tMin, tMax, GroupTest(starts_, exact));
}

}  // namespace hillray
