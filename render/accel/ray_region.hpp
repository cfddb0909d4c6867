#pragma once
// A region of rays known only by ranges: one origin, and each coordinate of the directions
// between two values (the camera rays of a tile: PerspectiveCamera::directionRangesThrough).
// It answers, once for the whole region, whether any of its rays can meet a box by the one
// ray-box test (ray_box.hpp), so the object level can list the objects a tile's camera rays
// may meet before any of them is made (SceneIntersector::cameraCandidates).
//
// Why the answer is exact, not a guess: a ray's test computes, per axis, t = (plane - o) * r
// * scale with r = 1 / d, each operation rounded. Where the directions' range of a coordinate
// excludes 0 and its ends' reciprocals are finite and nonzero, every ray's r lies between
// those reciprocals (IEEE division is correctly rounded, so monotone in d on either side of 0),
// and each rounded step is monotone in each operand (no NaN, r of one sign): every ray's t
// for a plane lies between the two values the range's ends give. So each ray's entry
// (the largest of 0 and the near planes' t) is at least `entry` below, and its exit (the
// smallest of its tMax and the far planes' t) at most `exit`; entry > exit means that no ray of
// the region meets the box, whatever its tMax. (RayPacketBoxTest's whole-packet verdict is
// the same argument over a packet's lanes.)

#include "render/accel/ray_box.hpp"
#include "render/geometry.hpp"

#include <cmath>

namespace hillray {

class RayRegionBoxTest {
 public:
  // The rays from `origin` whose direction's coordinate a lies in [directionLow[a],
  // directionHigh[a]] for each axis.
  RayRegionBoxTest(const Point3& origin, const Vec3& directionLow, const Vec3& directionHigh)
      : origin_(origin) {
    bounded_ = std::isfinite(origin.x) && std::isfinite(origin.y) && std::isfinite(origin.z);
    for (int a = 0; a < 3; ++a) {
      const double low = directionLow[a], high = directionHigh[a];
      // One sign over the whole range (a NaN end fails both), so every ray's r has it too.
      if (!(low > 0.0 || high < 0.0) || !(low <= high)) bounded_ = false;
      const double ra = 1.0 / low, rb = 1.0 / high;
      reciprocalLow_[a] = ra < rb ? ra : rb;
      reciprocalHigh_[a] = ra < rb ? rb : ra;
      if (!(std::abs(reciprocalLow_[a]) < infinity && std::abs(reciprocalHigh_[a]) < infinity &&
            reciprocalLow_[a] != 0.0 && reciprocalHigh_[a] != 0.0)) {
        bounded_ = false;
      }
      negative_[a] = high < 0.0;
    }
  }

  // Whether the ranges decide anything: the origin finite, every range one-signed, its ends'
  // reciprocals finite and nonzero. The region's rays then share their signs (RayPacketBoxTest
  // sameSigns), those of negative().
  bool bounded() const { return bounded_; }
  bool negative(int axis) const { return negative_[axis]; }
  // Where every ray of the region starts.
  const Point3& origin() const { return origin_; }

  // False only where no ray of the region meets the box for any tMax (RayBoxTest::meets of each
  // is false); true otherwise, and always where not bounded() or a plane is NaN.
  bool mayMeet(const Bounds3& box) const {
    if (!bounded_) return true;
    double entry = 0.0, exit = infinity;
    for (int a = 0; a < 3; ++a) {
      const double nearPlane = negative_[a] ? box.upper[a] : box.lower[a];
      const double farPlane = negative_[a] ? box.lower[a] : box.upper[a];
      if (std::isnan(nearPlane) || std::isnan(farPlane)) return true;
      const double toNear = nearPlane - origin_[a], toFar = farPlane - origin_[a];
      const double n0 = toNear * reciprocalLow_[a] * RayBoxTest::shrink;
      const double n1 = toNear * reciprocalHigh_[a] * RayBoxTest::shrink;
      const double f0 = toFar * reciprocalLow_[a] * RayBoxTest::grow;
      const double f1 = toFar * reciprocalHigh_[a] * RayBoxTest::grow;
      const double lowestNear = n0 < n1 ? n0 : n1;
      const double highestFar = f0 < f1 ? f1 : f0;
      entry = lowestNear > entry ? lowestNear : entry;
      exit = highestFar < exit ? highestFar : exit;
    }
    return !(entry > exit);
  }

 private:
  Point3 origin_;
  Vec3 reciprocalLow_{0.0};
  Vec3 reciprocalHigh_{0.0};
  bool negative_[3] = {};
  bool bounded_ = false;
};

}  // namespace hillray
