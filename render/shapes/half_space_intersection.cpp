#include "render/shapes/half_space_intersection.hpp"

#include "render/float_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>

namespace hillray {
namespace {

// 2^40: see the header.
constexpr double startingBoxMultiple = 1099511627776.0;

struct Corner {
  int planes[3];
  Point3 p;
  Vec3 error;  // bound on the error of each coordinate of p
};

// One step along a face's loop: the corner, and the plane of the face across the edge from it
// to the next corner of the loop. Loops run counter-clockwise seen from outside.
struct LoopStep {
  int corner;
  int across;
};

struct Face {
  int plane;
  std::vector<LoopStep> loop;
};

class Clipper {
 public:
  explicit Clipper(const std::vector<HalfSpace>& faces) : planes_(faces) {
    double reach = 0.0;
    for (const HalfSpace& face : faces) reach = std::max(reach, std::abs(face.offset));
    if (reach == 0.0) reach = 1.0;  // every plane through the origin: any box will do
    const double half = startingBoxMultiple * reach;
    firstBoxPlane_ = int(planes_.size());
    for (int axis = 0; axis < 3; ++axis) {
      for (double sign : {1.0, -1.0}) {
        HalfSpace side;
        side.normal[axis] = sign;
        side.offset = half;
        planes_.push_back(side);
      }
    }
    startWithTheBox();
  }

  // false once nothing is left.
  bool clip(int h) {
    const HalfSpace& plane = planes_[std::size_t(h)];
    side_.assign(corners_.size(), 0);
    bool anyIn = false, anyOut = false;
    for (const Face& face : faces_) {
      for (const LoopStep& step : face.loop) {
        signed char& s = side_[std::size_t(step.corner)];
        if (s != 0) continue;
        s = classify(corners_[std::size_t(step.corner)], plane);
        anyIn = anyIn || s == in;
        anyOut = anyOut || s == out;
      }
    }
    if (!anyOut) return true;  // nothing to cut (the plane is redundant so far)
    if (!anyIn) {
      // Every corner outside or on the plane: what is left lies in it, or nothing is.
      bool anyOn = false;
      for (signed char s : side_) anyOn = anyOn || s == on;
      if (!anyOn) {
        faces_.clear();
        return false;
      }
    }
    cuts_.clear();
    capEdges_.clear();
    std::vector<Face> kept;
    kept.reserve(faces_.size() + 1);
    for (Face& face : faces_) {
      bool cut = false;
      for (const LoopStep& step : face.loop) cut = cut || side_[std::size_t(step.corner)] == out;
      if (!cut) {  // wholly inside: kept as it is (only its neighbours may change, below)
        kept.push_back(std::move(face));
        continue;
      }
      Face clipped{face.plane, {}};
      const std::size_t m = face.loop.size();
      for (std::size_t i = 0; i < m; ++i) {
        const LoopStep& step = face.loop[i];
        const int next = face.loop[(i + 1) % m].corner;
        const signed char sCur = side_[std::size_t(step.corner)];
        const signed char sNext = side_[std::size_t(next)];
        if (sCur != out && sNext != out) {
          clipped.loop.push_back(step);
        } else if (sCur != out) {  // leaving the half-space along this edge
          if (sCur == on) {
            clipped.loop.push_back({step.corner, h});
          } else {
            clipped.loop.push_back(step);
            clipped.loop.push_back({cutCorner(step.corner, next, face.plane, step.across, h), h});
          }
        } else if (sNext != out) {  // entering it
          if (sNext != on) clipped.loop.push_back({cutCorner(step.corner, next, face.plane, step.across, h), step.across});
        }
      }
      if (clipped.loop.size() < 3) continue;
      // The edges along the cut: the cap (the new face on plane h) runs each the other way.
      const std::size_t k = clipped.loop.size();
      for (std::size_t i = 0; i < k; ++i) {
        if (clipped.loop[i].across == h) {
          capEdges_[clipped.loop[(i + 1) % k].corner] = {clipped.loop[i].corner, face.plane};
        }
      }
      kept.push_back(std::move(clipped));
    }
    // An edge of a kept face whose neighbour was cut away entirely lies in plane h.
    std::vector<bool> alive(planes_.size(), false);
    for (const Face& face : kept) alive[std::size_t(face.plane)] = true;
    for (Face& face : kept) {
      const std::size_t k = face.loop.size();
      for (std::size_t i = 0; i < k; ++i) {
        LoopStep& step = face.loop[i];
        if (step.across != h && !alive[std::size_t(step.across)]) {
          step.across = h;
          capEdges_[face.loop[(i + 1) % k].corner] = {step.corner, face.plane};
        }
      }
    }
    faces_ = std::move(kept);
    addCap(h);
    compact();
    return !faces_.empty();
  }

  HalfSpaceIntersection result() const {
    HalfSpaceIntersection result;
    if (faces_.empty()) return result;  // empty
    for (const Face& face : faces_) {
      if (face.plane >= firstBoxPlane_) {
        result.outcome = HalfSpaceIntersection::Outcome::unbounded;
        return result;
      }
    }
    // Each corner once: corners that agree within their error bounds are one.
    std::vector<int> order(corners_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return corners_[std::size_t(a)].p.x < corners_[std::size_t(b)].p.x; });
    Vec3 largestError(0.0);
    for (const Corner& c : corners_) largestError = glm::max(largestError, c.error);
    std::vector<Point3> unique;
    std::vector<Vec3> uniqueError;
    for (int index : order) {
      const Corner& c = corners_[std::size_t(index)];
      bool known = false;
      for (std::size_t j = unique.size(); j-- > 0;) {
        if (c.p.x - unique[j].x > c.error.x + largestError.x) break;
        const Vec3 apart = glm::abs(c.p - unique[j]);
        const Vec3 within = c.error + uniqueError[j];
        if (apart.x <= within.x && apart.y <= within.y && apart.z <= within.z) {
          known = true;
          break;
        }
      }
      if (!known) {
        unique.push_back(c.p);
        uniqueError.push_back(c.error);
      }
    }
    result.corners = std::move(unique);
    result.cornerError = largestError;
    // Flat: every corner within its rounding of some face's plane.
    for (const Face& face : faces_) {
      const HalfSpace& plane = planes_[std::size_t(face.plane)];
      double thickness = 0.0, error = 0.0;
      bool flat = true;
      for (const Corner& c : corners_) {
        const double depth = plane.offset - glm::dot(plane.normal, c.p);
        const double bound = sideError(c, plane);
        thickness = std::max(thickness, depth);
        error = std::max(error, bound);
        if (depth > bound) flat = false;
      }
      if (flat) {
        result.outcome = HalfSpaceIntersection::Outcome::flat;
        result.flatAgainst = std::size_t(face.plane);
        result.thickness = thickness;
        result.thicknessError = error;
        return result;
      }
    }
    result.outcome = HalfSpaceIntersection::Outcome::solid;
    return result;
  }

 private:
  static constexpr signed char in = -1, on = 2, out = 1;

  // How far off plane's side value for corner c can be: the corner's own error along the
  // normal, and the rounding of n.p - offset.
  static double sideError(const Corner& c, const HalfSpace& plane) {
    const Vec3 n = glm::abs(plane.normal);
    return glm::dot(n, c.error) * (1.0 + gamma(4)) +
           gamma(4) * (glm::dot(n, glm::abs(c.p)) + std::abs(plane.offset));
  }

  static signed char classify(const Corner& c, const HalfSpace& plane) {
    const double s = glm::dot(plane.normal, c.p) - plane.offset;
    const double bound = sideError(c, plane);
    return s > bound ? out : s < -bound ? in : on;
  }

  // The point where planes a, b, c meet, with its error bound; false if they meet in no point.
  bool solve(int a, int b, int c, Corner& corner) const {
    const HalfSpace& pa = planes_[std::size_t(a)];
    const HalfSpace& pb = planes_[std::size_t(b)];
    const HalfSpace& pc = planes_[std::size_t(c)];
    const Vec3 bc = glm::cross(pb.normal, pc.normal);
    const Vec3 ca = glm::cross(pc.normal, pa.normal);
    const Vec3 ab = glm::cross(pa.normal, pb.normal);
    const double det = glm::dot(ab, pc.normal);
    if (!(det != 0.0)) return false;
    corner.planes[0] = a;
    corner.planes[1] = b;
    corner.planes[2] = c;
    corner.p = (pa.offset * bc + pb.offset * ca + pc.offset * ab) / det;
    if (!std::isfinite(corner.p.x) || !std::isfinite(corner.p.y) || !std::isfinite(corner.p.z)) return false;
    // Per coordinate k: a cross product's coordinate u_i v_j - u_j v_i errs by gamma(2) of
    // |u_i v_j| + |u_j v_i|; the numerator sum_i d_i c_ik, a sum of three products of those, by
    // gamma(5) of sum_i |d_i| (|c_ik| + that), and the determinant likewise by gamma(5) of its
    // own terms; the division adds one rounding:
    //   |error of p_k| <= (numerator error + |p_k| determinant error) / |det| + u |p_k|.
    // Per coordinate, so that a corner far out along one axis (on the starting box) keeps the
    // precision of its other coordinates.
    const auto crossMagnitude = [](const Vec3& u, const Vec3& v) {
      return Vec3(std::abs(u.y * v.z) + std::abs(u.z * v.y), std::abs(u.z * v.x) + std::abs(u.x * v.z),
                  std::abs(u.x * v.y) + std::abs(u.y * v.x));
    };
    const Vec3 numeratorMagnitude = std::abs(pa.offset) * (glm::abs(bc) + crossMagnitude(pb.normal, pc.normal)) +
                                    std::abs(pb.offset) * (glm::abs(ca) + crossMagnitude(pc.normal, pa.normal)) +
                                    std::abs(pc.offset) * (glm::abs(ab) + crossMagnitude(pa.normal, pb.normal));
    const double determinantMagnitude =
        glm::dot(glm::abs(ab) + crossMagnitude(pa.normal, pb.normal), glm::abs(pc.normal));
    const Vec3 size = glm::abs(corner.p);
    corner.error = (gamma(5) * numeratorMagnitude + gamma(5) * determinantMagnitude * size) / std::abs(det) +
                   gamma(1) * size;
    return true;
  }

  // The corner where the edge from corner u to corner w (on faces f and g) crosses plane h.
  int cutCorner(int u, int w, int f, int g, int h) {
    const auto key = std::minmax(u, w);
    const std::uint64_t id = (std::uint64_t(std::uint32_t(key.first)) << 32) | std::uint32_t(key.second);
    const auto found = cuts_.find(id);
    if (found != cuts_.end()) return found->second;
    Corner corner;
    bool solved = solve(f, g, h, corner);
    // f and g meet in no line when they are back to back (a flat solid: its two faces on one
    // plane). The edge then lies on another plane both its ends are on: solve with that one.
    const Corner& cu = corners_[std::size_t(u)];
    const Corner& cw = corners_[std::size_t(w)];
    for (int i = 0; i < 3 && !solved; ++i) {
      const int q = cu.planes[i];
      const bool shared = q == cw.planes[0] || q == cw.planes[1] || q == cw.planes[2];
      if (shared && q != f && q != g) solved = solve(f, q, h, corner);
    }
    if (!solved) {
      // No plane pins the edge down (only a degenerate, flat solid gets here): the point along
      // the edge where the side values interpolate to 0, its error bound the ends' and the
      // rounding of the interpolation.
      const double su = glm::dot(planes_[std::size_t(h)].normal, cu.p) - planes_[std::size_t(h)].offset;
      const double sw = glm::dot(planes_[std::size_t(h)].normal, cw.p) - planes_[std::size_t(h)].offset;
      const double lambda = su / (su - sw);
      corner = cu;
      corner.p = cu.p + lambda * (cw.p - cu.p);
      corner.error = cu.error + cw.error + gamma(8) * (glm::abs(cu.p) + glm::abs(cw.p));
    }
    corners_.push_back(corner);
    side_.push_back(on);
    const int index = int(corners_.size() - 1);
    cuts_.emplace(id, index);
    return index;
  }

  void addCap(int h) {
    if (capEdges_.empty()) return;
    Face cap{h, {}};
    const int start = capEdges_.begin()->first;
    int corner = start;
    for (std::size_t guard = 0; guard <= capEdges_.size(); ++guard) {
      const auto found = capEdges_.find(corner);
      if (found == capEdges_.end()) break;
      cap.loop.push_back({corner, found->second.second});
      corner = found->second.first;
      if (corner == start) break;
    }
    if (cap.loop.size() >= 3) faces_.push_back(std::move(cap));
  }

  // Renumber the corners still in some loop, dropping the rest.
  void compact() {
    std::vector<int> renumbered(corners_.size(), -1);
    std::vector<Corner> kept;
    for (Face& face : faces_) {
      for (LoopStep& step : face.loop) {
        int& target = renumbered[std::size_t(step.corner)];
        if (target < 0) {
          target = int(kept.size());
          kept.push_back(corners_[std::size_t(step.corner)]);
        }
        step.corner = target;
      }
    }
    corners_ = std::move(kept);
  }

  void startWithTheBox() {
    // Corner (sx, sy, sz) of the box, s = +1 or -1: on box planes 2 axis + (s < 0).
    const auto cornerOf = [&](int sx, int sy, int sz) {
      const int signs[3] = {sx, sy, sz};
      Corner corner;
      for (int axis = 0; axis < 3; ++axis) {
        corner.planes[axis] = firstBoxPlane_ + 2 * axis + (signs[axis] < 0 ? 1 : 0);
        corner.p[axis] = signs[axis] * planes_[std::size_t(corner.planes[axis])].offset;
      }
      corner.error = Vec3(0.0);  // exact
      return corner;
    };
    for (int i = 0; i < 8; ++i) corners_.push_back(cornerOf(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
    const auto index = [](int sx, int sy, int sz) { return (sx > 0 ? 1 : 0) + (sy > 0 ? 2 : 0) + (sz > 0 ? 4 : 0); };
    for (int axis = 0; axis < 3; ++axis) {
      for (int sign : {1, -1}) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        // Counter-clockwise about sign * e_axis: (u, v) = (-,-), (+,-), (+,+), (-,+), reversed
        // for the negative side.
        const int around[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        Face face{firstBoxPlane_ + 2 * axis + (sign < 0 ? 1 : 0), {}};
        int loopCorners[4];
        int acrossPlanes[4];
        for (int c = 0; c < 4; ++c) {
          const int k = sign > 0 ? c : 3 - c;
          int s[3];
          s[axis] = sign;
          s[u] = around[k][0];
          s[v] = around[k][1];
          loopCorners[c] = index(s[0], s[1], s[2]);
        }
        for (int c = 0; c < 4; ++c) {
          // The edge from corner c to c + 1 keeps one of u, v fixed: the face across is that
          // axis's side.
          const Corner& a = corners_[std::size_t(loopCorners[c])];
          const Corner& b = corners_[std::size_t(loopCorners[(c + 1) % 4])];
          const int fixedAxis = a.p[u] == b.p[u] ? u : v;
          acrossPlanes[c] = firstBoxPlane_ + 2 * fixedAxis + (a.p[fixedAxis] < 0 ? 1 : 0);
        }
        for (int c = 0; c < 4; ++c) face.loop.push_back({loopCorners[c], acrossPlanes[c]});
        faces_.push_back(std::move(face));
      }
    }
  }

  std::vector<HalfSpace> planes_;  // the given faces, then the box's six
  int firstBoxPlane_ = 0;
  std::vector<Corner> corners_;
  std::vector<Face> faces_;
  std::vector<signed char> side_;
  std::unordered_map<std::uint64_t, int> cuts_;
  std::unordered_map<int, std::pair<int, int>> capEdges_;  // start corner -> (end corner, face)
};

}  // namespace

HalfSpaceIntersection intersectHalfSpaces(const std::vector<HalfSpace>& faces) {
  Clipper clipper(faces);
  for (std::size_t h = 0; h < faces.size(); ++h) {
    if (!clipper.clip(int(h))) return HalfSpaceIntersection{};
  }
  return clipper.result();
}

}  // namespace hillray
