#pragma once
// The perspective camera of povray-reference.md section 1.2: gluLookAt(eye, look, up) with
// gluPerspective(viewAngle, W/H), rays through pixel centres, row 0 at the top. Built the way
// POV-Ray builds its camera from `look_at`, `sky`, `right -x*W/H` and `angle`, so that the
// two tracers' primary rays agree to the last bits.

#include "render/camera_spec.hpp"
#include "render/cpu_features.hpp"
#include "render/geometry.hpp"

#include <cstddef>

namespace hillray {

struct LaneVectors;     // render/lane_vectors.hpp
struct SamplePosition;  // render/antialiasing/antialiaser.hpp

class PerspectiveCamera {
 public:
  // Throws std::invalid_argument for a degenerate spec (eye at look, up along the view).
  PerspectiveCamera(const CameraSpec& spec, int width, int height);

  // The primary ray through continuous image position (x, y): pixel (i, j) covers
  // [i, i+1] x [j, j+1] with j counted from the top, so its centre is (i + 0.5, j + 0.5).
  // The direction is unit length. Inline, so that a batch of camera rays is made straight
  // into its array: called through a function, each ray came back in a stack slot written in
  // 8- and 16-byte pieces and read again in others, a store-forwarding stall per ray.
  Ray generateRay(double x, double y) const { return rayThrough(screenX(x), screenY(y)); }

  // generateRay in its parts, for a batch whose samples share a row (one division less per
  // ray, the same bits): the offsets from the view's centre across and up, in units of right
  // and up, and the ray through them.
  double screenX(double x) const { return x / width_ - 0.5; }
  double screenY(double y) const { return 0.5 - y / height_; }
  Ray rayThrough(double screenX, double screenY) const { return Ray{eye_, directionThrough(screenX, screenY)}; }
  Vec3 directionThrough(double screenX, double screenY) const {
    return glm::normalize(direction_ + screenX * right_ + screenY * up_);
  }

  // rayThrough for n offsets at once, into rays[0..n): the same bits, ray by ray (the
  // directions' normalisation, glm's dot, square root, division and product in glm's order,
  // two rays at a time). A batch's rays, written field by field straight into its array.
  void raysThrough(const double* screenXs, const double* screenYs, std::size_t n, Ray* rays) const;
  // raysThrough's directions alone, laid out by coordinate (render/lane_vectors.hpp): lane i
  // is rays[i].direction's bits for i below n (at most LaneVectors::capacity), and the lanes
  // from n up to filledLanes(n) copy lane 0. A camera packet in the layout the scene's packet
  // tests read (SceneIntersector::intersectCameraPacket), each row written in whole pairs.
  // Four lanes to an AVX register where the processor has AVX (each row's four stored whole,
  // as the packet's box test loads them), two to an SSE2 register otherwise.
  void directionsThrough(const double* screenXs, const double* screenYs, std::size_t n,
                         LaneVectors& directions) const;
  // directionsThrough for n image positions at once (a packet's samples), lane i the
  // direction generateRay(positions[i].x, positions[i].y) makes, the lanes laid out as
  // directionsThrough lays them out: the screen offsets, screenX(x) and screenY(y), worked out
  // in the same lanes, their divisions four at a time where `fourWide` (AVX: only where the
  // processor has it), with no arrays of offsets in between; two at a time otherwise.
  void directionsThroughPositions(const SamplePosition* positions, std::size_t n, LaneVectors& directions,
                                  bool fourWide = processorHasAvx()) const;
  // directionsThrough as if the processor had no AVX: for tests.
  void directionsTwoAtATime(const double* screenXs, const double* screenYs, std::size_t n,
                            LaneVectors& directions) const;

  // The range of each coordinate of the unit direction directionThrough gives for any screen
  // offsets x in [xLow, xHigh] and y in [yLow, yHigh]: every such direction's coordinate a lies
  // in [low[a], high[a]] (NaN ends where the range holds a direction of zero length). Exact,
  // not padded: each of directionThrough's rounded operations is monotone in each operand, so
  // the sum's coordinates take their extremes at the rectangle's corners, the squared length
  // at the coordinates' least and greatest magnitudes, and the product with the reciprocal
  // length at its ranges' ends; worked out with the same operations. For the camera rays of a
  // tile (RayRegionBoxTest, render/accel/ray_region.hpp).
  struct DirectionRanges {
    Vec3 low{0.0};
    Vec3 high{0.0};
  };
  DirectionRanges directionRangesThrough(double xLow, double xHigh, double yLow, double yHigh) const;

  // Where every primary ray starts.
  const Point3& eye() const { return eye_; }
  // The ray through (x, y) goes along direction + (x/W - 1/2) right + (1/2 - y/H) up.
  const Vec3& direction() const { return direction_; }
  const Vec3& right() const { return right_; }
  const Vec3& up() const { return up_; }

 private:
  Point3 eye_;
  Vec3 direction_;  // POV's Direction: towards look, length |right| / (2 tan(hfov/2))
  Vec3 right_;      // POV's Right: W/H long, towards screen-right
  Vec3 up_;         // POV's Up: unit length, towards screen-top
  double width_;
  double height_;

  // directionsThrough where the processor has AVX.
  void directionsFourAtATime(const double* screenXs, const double* screenYs, std::size_t n,
                             LaneVectors& directions) const;
  // directionsThroughPositions where the processor has AVX.
  void positionsFourAtATime(const SamplePosition* positions, std::size_t n, LaneVectors& directions) const;
  // Writes lanes i and j (the directions through offsets i and j) by store(i, j, x, y, z), the
  // three coordinates' pairs, for i = 0, 2, 4, ... below `lanes` (j = i + 1, or i where that is
  // n; an index from n on reads offset 0).
  template <typename Store>
  void through(const double* screenXs, const double* screenYs, std::size_t n, std::size_t lanes,
               Store&& store) const;
};

// The horizontal field of view, in degrees, that POV-Ray's `angle` needs to give the vertical
// field of view `verticalDegrees` at aspect ratio width/height.
double horizontalFieldOfView(double verticalDegrees, int width, int height);

}  // namespace hillray
