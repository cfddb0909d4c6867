#include "render/shapes/triangle_mesh.hpp"

#include "render/cpu_features.hpp"
#include "render/float_error.hpp"
#include "render/shapes/triangle_edge_filter.hpp"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

// The watertightness of the edge test below rests on a*b - c*d being evaluated as two rounded
// products and one rounded difference: then e(a, b) = -e(b, a) exactly, and the computed sign
// is the exact sign of the (already rounded) sheared coordinates or zero. A fused multiply-add
// breaks the antisymmetry. GCC contracts a*b - c*d wherever the target has FMA, ISO C++
// mode or not; the project is compiled with -ffp-contract=off (CMakeLists.txt), so nothing is
// fused that the source does not spell out.

namespace hillray {

namespace {

Vec3 toDouble(const glm::vec3& v) { return Vec3(v.x, v.y, v.z); }

// POV-Ray turns a smooth triangle whose three normals agree this closely into a flat one
// (squared difference of unit normals, source/core/shape/mesh.cpp). Kept for pixel parity,
// not for robustness.
constexpr double povNormalsEqualTolerance = 1e-10;

}  // namespace

// The test's bound on t's error (pbrt-v4's, testTriangle) takes the direction to be about unit
// length. A direction whose largest component has a magnitude inside this range is used as it
// is, so what the test gave before stays the same bits by construction (not only as measured);
// there the bound's shear term (testTriangle) is off by the factor 1 / |d[kz]|, at most 2^16
// either way: larger for a short direction (lost hits would need a triangle of fair shape some
// 10^9 times smaller than its distance), smaller for a long one. Outside it the direction is
// rescaled by a power of two first (RayPrecomputation), so the factor is in (1, 2].
constexpr double shortestUnscaledDirection = 0x1p-16;
constexpr double longestUnscaledDirection = 0x1p16;

struct TriangleMesh::RayPrecomputation {
  double origin[3];
  int axes[3];  // kx, ky, kz
  // The shear of the direction d' = 2^-exponent d: exponent 0 inside the range above, else the
  // one that puts |d'[kz]| in [1/2, 1). The test computes t' of d', and t = 2^-exponent t'
  // (o + t' d' = o + t d). Both scalings only change an exponent, so they are exact, and every
  // value computed from sx, sy, sz is the same bits (sx, sy, the sheared x, y, the edge
  // functions) or scaled by that power of two (sz, z, t'): t is the bits d itself gives, unless
  // a value for d would have overflowed or lost bits below double's normal range (d' does
  // better there). Only the bound on t's error, computed in t' units, changes: it becomes the
  // bound for a direction of about unit length. directionError is d''s too (exactly scaled),
  // so closedEdges' E = originError + t' directionError is the same bits.
  double sx, sy, sz;
  int exponent = 0;
  TriangleEdgeFilter filter;  // the float pre-test of the edge stage (triangle_edge_filter.hpp)
  // The ray's own error bound (Ray::originError, directionError): a triangle within it counts
  // as met (closedEdges). None for a world ray.
  Vec3 originError{0.0}, directionError{0.0};
  bool hasError = false;
  // For a ray with error: no triangle of the mesh (inside `box`) has an edge slack above this
  // (closedEdges' slack with the largest t and sheared coordinates any point of the box can
  // have), so an edge function farther from zero cannot be closed: one test per triangle
  // instead of the slack's arithmetic. The float pre-test widens its threshold by as much.
  double slackBound = 0.0;

  RayPrecomputation() = default;
  RayPrecomputation(const Ray& ray, double largestVertexCoordinate, const Bounds3& box)
      : originError(ray.originError), directionError(ray.directionError),
        hasError(ray.originError != Vec3(0.0) || ray.directionError != Vec3(0.0)) {
    // z is the axis of the largest direction component; shear the ray onto +z.
    const Vec3 a = glm::abs(ray.direction);
    const int kz = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
    const int kx = (kz + 1) % 3;
    const int ky = (kx + 1) % 3;
    axes[0] = kx;
    axes[1] = ky;
    axes[2] = kz;
    double d[3] = {ray.direction.x, ray.direction.y, ray.direction.z};
    if (std::isfinite(a[kz]) && (a[kz] < shortestUnscaledDirection || a[kz] > longestUnscaledDirection)) {
      std::frexp(a[kz], &exponent);  // a[kz] = m 2^exponent, 1/2 <= m < 1
      for (int i = 0; i < 3; ++i) {
        d[i] = std::ldexp(d[i], -exponent);
        directionError[i] = std::ldexp(directionError[i], -exponent);
      }
    }
    origin[0] = ray.origin.x;
    origin[1] = ray.origin.y;
    origin[2] = ray.origin.z;
    sz = 1.0 / d[kz];
    sx = -d[kx] * sz;
    sy = -d[ky] * sz;
    if (hasError && !box.empty()) {
      double tFar = 0.0, lx = 0.0, ly = 0.0;
      // The largest of |sz| q[kz], q[kx] + |sx| q[kz], q[ky] + |sy| q[kz] over the box's
      // corners c, q = |c - origin|. The corners are every choice of lower or upper per axis
      // and each term grows with each q[a] (rounding is monotone), so the corner taking the
      // larger q[a] on every axis gives all three: three axes instead of eight corners, the
      // same bits. (Unless something is not finite, where a NaN could pick otherwise: then
      // the eight corners.)
      Vec3 far;
      for (int a = 0; a < 3; ++a)
        far[a] = std::max(std::abs(box.lower[a] - ray.origin[a]), std::abs(box.upper[a] - ray.origin[a]));
      if (std::isfinite(far.x + far.y + far.z + sx + sy + sz)) {
        tFar = std::abs(sz) * far[kz];
        lx = far[kx] + std::abs(sx) * far[kz];
        ly = far[ky] + std::abs(sy) * far[kz];
      } else {
        for (int corner = 0; corner < 8; ++corner) {
          const Point3 c((corner & 1) ? box.upper.x : box.lower.x, (corner & 2) ? box.upper.y : box.lower.y,
                         (corner & 4) ? box.upper.z : box.lower.z);
          const Vec3 q = glm::abs(c - ray.origin);
          tFar = std::max(tFar, std::abs(sz) * q[kz]);
          lx = std::max(lx, q[kx] + std::abs(sx) * q[kz]);
          ly = std::max(ly, q[ky] + std::abs(sy) * q[kz]);
        }
      }
      const Vec3 e = originError + tFar * directionError;
      const double dx = e[kx] + std::abs(sx) * e[kz];
      const double dy = e[ky] + std::abs(sy) * e[kz];
      const double rounding = (1.0 + gamma(4)) * (1.0 + gamma(4)) * (1.0 + gamma(4));
      slackBound = 2.0 * (dx * ly + dy * lx) * rounding;
    }
    filter.set(origin, axes, sx, sy, largestVertexCoordinate, slackBound);
  }
};

TriangleMesh::TriangleMesh(MeshData data, ShapeKind kind, TriangleAcceleratorChoice accelerator)
    : Shape(kind), positions_(std::move(data.positions)), normals_(std::move(data.normals)) {
  if (!isTriangleMesh(kind)) {
    throw std::invalid_argument("a triangle mesh cannot be a " + std::string(shapeKindName(kind)));
  }
  const std::size_t vertexCount = positions_.size();
  const std::size_t normalCount = normals_.size();

  // Normalise the normals; remember which are unusable (zero, or not finite).
  std::vector<bool> usable(normalCount, false);
  for (std::size_t i = 0; i < normalCount; ++i) {
    const Vec3 n = toDouble(normals_[i]);
    const double length = glm::length(n);
    if (length > 0.0 && std::isfinite(length)) {
      normals_[i] = glm::vec3(n / length);
      usable[i] = true;
    }
  }

  // The triangles kept are compacted in place, into the array the data came in: a second
  // array of them was 24 bytes a triangle of fresh memory, and on this project's machine the
  // first touch of a fresh page costs about 10 us (a million-triangle mesh: about 6000 pages).
  // Triangle i is read before any triangle at or after it is written (kept <= i).
  triangles_ = std::move(data.triangles);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < triangles_.size(); ++i) {
    MeshData::Triangle tri = triangles_[i];
    for (int c = 0; c < 3; ++c) {
      if (tri.vertex[c] >= vertexCount)
        throw std::invalid_argument("TriangleMesh: vertex index out of range");
      if (tri.normal[c] < -1 || (tri.normal[c] >= 0 && std::size_t(tri.normal[c]) >= normalCount))
        throw std::invalid_argument("TriangleMesh: normal index out of range");
    }
    const Vec3 p0 = toDouble(positions_[tri.vertex[0]]);
    const Vec3 p1 = toDouble(positions_[tri.vertex[1]]);
    const Vec3 p2 = toDouble(positions_[tri.vertex[2]]);
    const Vec3 cross = glm::cross(p1 - p0, p2 - p0);
    if (cross == Vec3(0.0) || !std::isfinite(cross.x + cross.y + cross.z)) {
      ++dropped_;
      continue;
    }
    bool smooth = true;
    for (int c = 0; c < 3; ++c)
      if (tri.normal[c] < 0 || !usable[tri.normal[c]]) smooth = false;
    Vec3 reference(0.0);  // the direction the geometric normal should agree with
    if (smooth) {
      const Vec3 n0 = toDouble(normals_[tri.normal[0]]);
      const Vec3 n1 = toDouble(normals_[tri.normal[1]]);
      const Vec3 n2 = toDouble(normals_[tri.normal[2]]);
      const Vec3 d01 = n0 - n1, d12 = n1 - n2;
      reference = n0 + n1 + n2;
      if (glm::dot(d01, d01) < povNormalsEqualTolerance && glm::dot(d12, d12) < povNormalsEqualTolerance)
        smooth = false;
    } else {
      // A flat triangle orients itself by whatever normals it has (Hill's per-face normals).
      for (int c = 0; c < 3; ++c)
        if (tri.normal[c] >= 0 && usable[tri.normal[c]]) reference += toDouble(normals_[tri.normal[c]]);
    }
    if (glm::dot(cross, reference) < 0.0) {
      std::swap(tri.vertex[1], tri.vertex[2]);
      std::swap(tri.normal[1], tri.normal[2]);
    }
    if (!smooth) tri.normal[0] = tri.normal[1] = tri.normal[2] = -1;
    triangles_[kept++] = tri;
  }
  triangles_.resize(kept);
  for (const MeshData::Triangle& t : triangles_)
    for (int c = 0; c < 3; ++c) bounds_.include(Point3(toDouble(positions_[t.vertex[c]])));
  if (!triangles_.empty()) {
    for (int a = 0; a < 3; ++a)
      largestCoordinate_ = std::max({largestCoordinate_, std::abs(bounds_.lower[a]), std::abs(bounds_.upper[a])});
  }
  // A mesh without smooth triangles needs no normals at all.
  bool anySmooth = false;
  for (const MeshData::Triangle& t : triangles_) anySmooth = anySmooth || t.normal[0] >= 0;
  if (!anySmooth) normals_ = {};

  static_assert(sizeof(glm::vec3) == 3 * sizeof(float));
  static_assert(offsetof(MeshData::Triangle, vertex) == 0);
  auto arrays = [&] {
    // (No member access through the null data() of an empty mesh.)
    return TriangleArrays{positions_.empty() ? nullptr : &positions_.front().x, triangles_.data(),
                          sizeof(MeshData::Triangle), triangles_.size()};
  };
  TriangleGrouping grouping = EmbreeTriangles::group(arrays());
  if (!grouping.order.empty()) {
    std::vector<MeshData::Triangle> ordered(triangles_.size());
    for (std::size_t i = 0; i < ordered.size(); ++i) ordered[i] = triangles_[grouping.order[i]];
    triangles_ = std::move(ordered);
  }
  triangles_.shrink_to_fit();
  accelerator_ = makeTriangleAccelerator(arrays(), std::move(grouping.starts), accelerator);
}

std::size_t TriangleMesh::groupCount() const {
  return std::visit([](const auto& a) { return a.groupCount(); }, accelerator_);
}

double TriangleMesh::margin() const {
  return std::visit([](const auto& a) { return a.margin(); }, accelerator_);
}

std::size_t TriangleMesh::memoryBytes() const {
  return sizeof(*this) + positions_.capacity() * sizeof(glm::vec3) +
         normals_.capacity() * sizeof(glm::vec3) +
         triangles_.capacity() * sizeof(MeshData::Triangle) +
         std::visit([](const auto& a) { return a.memoryBytes(); }, accelerator_);
}

// Whether the edge functions are all within `bound` of one sign (closedEdges can only then
// close the triangle).
inline bool nearAnEdge(double bound, double e0, double e1, double e2) {
  return !((e0 < -bound || e1 < -bound || e2 < -bound) && (e0 > bound || e1 > bound || e2 > bound));
}

// Closed under the ray's own error bound, as the cube's faces (render/shapes/cube.cpp): whether
// a ray the edge test missed passes within that bound of the triangle, so that two meshes
// sharing a face, each seeing the world ray through its own inverse transform, overlap by their
// bounds instead of letting a ray along the seam slip between (docs/robustness.md). Near the
// triangle (t at most the largest of its corners' t, |z_c|) the ray's point is known to within
// E = originError + t directionError per coordinate; moving the ray by that moves the sheared
// origin by dx = E[kx] + |sx| E[kz], dy = E[ky] + |sy| E[kz], and edge function e_i =
// p_j x p_k by at most dx |p_j.y - p_k.y| + dy |p_j.x - p_k.x| (the change is linear in the
// move). The triangle is met when every e_i is within that slack of one sign, and the slack is
// less than the determinant: a ray within its bound of the triangle's plane (edge-on) has no
// well-defined crossing, and the faces it runs into decide.
bool TriangleMesh::closedEdges(const RayPrecomputation& r, const Vec3 p[3], double e0, double e1,
                               double e2) {
  const int kx = r.axes[0], ky = r.axes[1], kz = r.axes[2];
  const double tNear = std::max({std::abs(r.sz * p[0].z), std::abs(r.sz * p[1].z), std::abs(r.sz * p[2].z)});
  const Vec3 e = r.originError + tNear * r.directionError;
  const double dx = (e[kx] + std::abs(r.sx) * e[kz]) * (1.0 + gamma(4));
  const double dy = (e[ky] + std::abs(r.sy) * e[kz]) * (1.0 + gamma(4));
  const auto slack = [&](const Vec3& a, const Vec3& b) {
    return (dx * std::abs(a.y - b.y) + dy * std::abs(a.x - b.x)) * (1.0 + gamma(4));
  };
  const double s0 = slack(p[1], p[2]), s1 = slack(p[2], p[0]), s2 = slack(p[0], p[1]);
  const bool within = (e0 >= -s0 && e1 >= -s1 && e2 >= -s2) || (e0 <= s0 && e1 <= s1 && e2 <= s2);
  return within && s0 + s1 + s2 < std::abs(e0 + e1 + e2);
}

bool TriangleMesh::testTriangle(std::uint32_t triangle, const RayPrecomputation& r, double tMin,
                                double tMax, double& tOut, double b[3]) const {
  const MeshData::Triangle& tri = triangles_[triangle];
  // Translate to the ray origin, permute so the ray runs along +z, shear it onto the z axis.
  // (TriangleEdgeFilter repeats these formulas in float: change them together.)
  Vec3 p[3];
  for (int c = 0; c < 3; ++c) {
    const float* v = &positions_[tri.vertex[c]].x;
    double q[3];
    for (int a = 0; a < 3; ++a) q[a] = double(v[a]) - r.origin[a];
    const double qx = q[r.axes[0]], qy = q[r.axes[1]], qz = q[r.axes[2]];
    p[c] = Vec3(qx + r.sx * qz, qy + r.sy * qz, qz);
  }
  // Edge functions: is the origin of the xy plane inside the projected triangle? Zero counts
  // as inside on both sides of a shared edge, so no ray slips between two triangles.
  const double e0 = p[1].x * p[2].y - p[1].y * p[2].x;
  const double e1 = p[2].x * p[0].y - p[2].y * p[0].x;
  const double e2 = p[0].x * p[1].y - p[0].y * p[1].x;
  if ((e0 < 0.0 || e1 < 0.0 || e2 < 0.0) && (e0 > 0.0 || e1 > 0.0 || e2 > 0.0) &&
      !(r.hasError && nearAnEdge(r.slackBound, e0, e1, e2) && closedEdges(r, p, e0, e1, e2))) {
    return false;
  }
  const double det = e0 + e1 + e2;
  if (det == 0.0) return false;

  const double z0 = r.sz * p[0].z, z1 = r.sz * p[1].z, z2 = r.sz * p[2].z;
  const double invDet = 1.0 / det;
  // t' of the rescaled direction (RayPrecomputation), and t of the ray's own.
  const double tScaled = (e0 * z0 + e1 * z1 + e2 * z2) * invDet;
  const double t = r.exponent == 0 ? tScaled : std::ldexp(tScaled, -r.exponent);
  if (!(t > tMin && t < tMax)) return false;

  if (tMin >= 0.0) {
    // pbrt-v4's bound on the error of t: reject hits that are not certainly in front of the
    // origin (a ray leaving this very triangle). Its shear term bounds the error of the
    // sheared x and y, lengths, by gamma(5) (maxXt + maxZt); but maxZt = |sz| max |q_z| is a
    // distance over |d[kz]|, in units of t: it stands for the length max |q_z| the derivation
    // needs only while |sz| is about 1. For a direction of length 1e-20 (a mesh scaled by
    // 1e20) it was 1e20 times too large and rejected every hit; with d' (RayPrecomputation),
    // |sz| is in (1, 2]. All of it in t' and its units.
    const double maxZt = std::max({std::abs(z0), std::abs(z1), std::abs(z2)});
    const double maxXt = std::max({std::abs(p[0].x), std::abs(p[1].x), std::abs(p[2].x)});
    const double maxYt = std::max({std::abs(p[0].y), std::abs(p[1].y), std::abs(p[2].y)});
    const double deltaZ = gamma(3) * maxZt;
    const double deltaX = gamma(5) * (maxXt + maxZt);
    const double deltaY = gamma(5) * (maxYt + maxZt);
    const double deltaE = 2.0 * (gamma(2) * maxXt * maxYt + deltaY * maxXt + deltaX * maxYt);
    const double maxE = std::max({std::abs(e0), std::abs(e1), std::abs(e2)});
    const double deltaT =
        3.0 * (gamma(3) * maxE * maxZt + deltaE * maxZt + deltaZ * maxE) * std::abs(invDet);
    if (tScaled <= deltaT) return false;
  }
  tOut = t;
  b[0] = e0 * invDet;
  b[1] = e1 * invDet;
  b[2] = e2 * invDet;
  return true;
}

void TriangleMesh::fillHit(std::uint32_t triangle, double t, const double b[3], ShapeHit& out) const {
  const MeshData::Triangle& tri = triangles_[triangle];
  const Vec3 p0 = toDouble(positions_[tri.vertex[0]]);
  const Vec3 p1 = toDouble(positions_[tri.vertex[1]]);
  const Vec3 p2 = toDouble(positions_[tri.vertex[2]]);
  // The point from the barycentric coordinates, with pbrt-v4's bound (6.8.5).
  out.t = t;
  out.point = b[0] * p0 + b[1] * p1 + b[2] * p2;
  out.pointError = gamma(7) * (glm::abs(b[0] * p0) + glm::abs(b[1] * p1) + glm::abs(b[2] * p2));
  // The exact point lies in the triangle's box: clamped into it, a coordinate only comes
  // nearer (within the same bound), and a face in a coordinate plane (an extrusion's walls
  // and ends) gets its plane's coordinate exactly, inside the mesh's bounds.
  out.point = glm::clamp(out.point, glm::min(p0, glm::min(p1, p2)), glm::max(p0, glm::max(p1, p2)));
  out.normal = out.geometricNormal = glm::normalize(glm::cross(p1 - p0, p2 - p0));
  if (tri.normal[0] >= 0) {
    const Vec3 n = b[0] * toDouble(normals_[tri.normal[0]]) + b[1] * toDouble(normals_[tri.normal[1]]) +
                   b[2] * toDouble(normals_[tri.normal[2]]);
    const double length = glm::length(n);
    if (length > 0.0) out.normal = n / length;
  }
}

void TriangleMesh::fillHit(std::uint32_t triangle, double t, const double b[3], MeshHit& out) const {
  fillHit(triangle, t, b, out.hit);
  out.geometricNormal = out.hit.geometricNormal;
  for (int c = 0; c < 3; ++c) out.barycentric[c] = b[c];
  out.triangle = triangle;
}

// The corners of the run of triangles Embree offered last to a packet's rays, gathered for
// the first of them and read by the others: Embree's packet traversal offers a run to several
// rays at once (on the bench's sphere 4 of a camera packet, 8 of a feeler packet, on
// average), and the gather through the index and vertex arrays was most of the pre-test.
// Keyed by the run's first triangle (a run's triangles follow from it); one packet's rays,
// one thread.
struct TriangleMesh::SharedRun {
  std::uint32_t first = ~std::uint32_t(0);
  TriangleEdgeFilter::Corners corners;
};

// The exact test of Embree's candidates for one ray: a group's triangles through the float
// pre-test, the ones it keeps through the exact test.
// The best hit it found is kept with its barycentric coordinates: the nearest Embree reports
// is the least (t, triangle) of all hits found, which is that one.
class TriangleMesh::RayTest final : public ExactTriangleTest {
 public:
  RayTest() = default;
  // `shared`: the corners gathered for a packet's rays (SharedRun); none for a lone ray.
  RayTest(const TriangleMesh& mesh, const Ray& ray, SharedRun* shared = nullptr)
      : mesh_(&mesh), ray_(&ray), shared_(shared) {}

  bool nearest(std::uint32_t first, std::uint32_t end, double tMin, double tMax, double& t,
               std::uint32_t& triangle) const override {
    return nearestAmong(candidates(first, end), first, tMin, tMax, t, triangle);
  }

  bool any(std::uint32_t first, std::uint32_t end, double tMin, double tMax) const override {
    return anyAmong(candidates(first, end), first, tMin, tMax);
  }

  // nearest and any for the triangles first + k of the bits k of `candidates` (what
  // candidates() gives, or the two-ray pre-test: PacketTest).
  bool nearestAmong(unsigned candidates, std::uint32_t first, double tMin, double tMax, double& t,
                    std::uint32_t& triangle) const {
    bool found = false;
    for (unsigned left = candidates; left != 0; left &= left - 1) {
      const std::uint32_t candidate = first + std::uint32_t(__builtin_ctz(left));
      double hitT, b[3];
      if (!mesh_->testTriangle(candidate, *pre_, tMin, tMax, hitT, b)) continue;
      if (!found || hitT < t) {  // ascending indices: of equal t the first is the lowest
        found = true;
        t = hitT;
        triangle = candidate;
      }
      if (!best_.found || hitT < best_.t || (hitT == best_.t && candidate < best_.triangle)) {
        best_ = Best{true, candidate, hitT, {b[0], b[1], b[2]}};
      }
    }
    return found;
  }

  bool anyAmong(unsigned candidates, std::uint32_t first, double tMin, double tMax) const {
    for (unsigned left = candidates; left != 0; left &= left - 1) {
      double t, b[3];
      if (mesh_->testTriangle(first + std::uint32_t(__builtin_ctz(left)), *pre_, tMin, tMax, t, b))
        return true;
    }
    return false;
  }

  struct Best {
    bool found = false;
    std::uint32_t triangle = 0;
    double t = 0.0;
    double b[3] = {};
  };
  const Best& best() const { return best_; }

  // Bit k: triangle first + k is worth the exact test. The ray's set-up is made on the first
  // group Embree offers (many rays meet none).
  unsigned candidates(std::uint32_t first, std::uint32_t end) const {
    static_assert(EmbreeTriangles::groupSize <= TriangleEdgeFilter::width);
    if (!readsSharedCorners()) {
      const float* positions = &mesh_->positions_.data()->x;
      return pre_->filter.mayPass(positions, &mesh_->triangles_[first], sizeof(MeshData::Triangle), end - first);
    }
    return pre_->filter.mayPass(sharedCorners(first, end), end - first);
  }
  // Whether the pre-test reads the packet's shared corners (a packet's ray whose filter is
  // active); makes the ray's set-up.
  bool readsSharedCorners() const {
    if (!pre_) pre_.emplace(*ray_, mesh_->largestCoordinate_, mesh_->bounds_);
    return shared_ != nullptr && pre_->filter.active();
  }
  // The packet's shared corners of the run [first, end), gathered unless they are there.
  const TriangleEdgeFilter::Corners& sharedCorners(std::uint32_t first, std::uint32_t end) const {
    if (shared_->first != first) {
      TriangleEdgeFilter::gather(&mesh_->positions_.data()->x, &mesh_->triangles_[first],
                                 sizeof(MeshData::Triangle), end - first, shared_->corners);
      shared_->first = first;
    }
    return shared_->corners;
  }
  // The ray's filter (after readsSharedCorners).
  const TriangleEdgeFilter& filter() const { return pre_->filter; }

 private:
  const TriangleMesh* mesh_ = nullptr;
  const Ray* ray_ = nullptr;
  SharedRun* shared_ = nullptr;
  mutable std::optional<RayPrecomputation> pre_;  // made in place, on the first group
  mutable Best best_;
};

// A packet's RayTests taken together: all the lanes Embree offers a group to in one callback
// in one call (EmbreeTriangles' ExactTrianglePacketTest), each lane through its own RayTest
// (called directly: RayTest is final), so each lane's answer is the one it gives alone.
// The pre-test goes two lanes at a time where both read the packet's shared corners
// (TriangleEdgeFilter::mayPassTwo: the bits each lane's own pre-test gives).
class TriangleMesh::PacketTest final : public ExactTrianglePacketTest {
 public:
  explicit PacketTest(const RayTest* tests) : tests_(tests), twoAtATime_(processorHasAvx()) {}

  std::uint32_t nearest(std::uint32_t first, std::uint32_t end, const unsigned* lanes, unsigned count,
                        double tMin, const double* tMax, double* t, std::uint32_t* triangle) const override {
    unsigned candidates[PrimitivePacketTest::maxLanes];
    candidatesOfLanes(first, end, lanes, count, candidates);
    std::uint32_t found = 0;
    for (unsigned k = 0; k < count; ++k)
      if (tests_[lanes[k]].nearestAmong(candidates[k], first, tMin, tMax[k], t[k], triangle[k])) found |= 1u << k;
    return found;
  }

  std::uint32_t any(std::uint32_t first, std::uint32_t end, const unsigned* lanes, unsigned count,
                    double tMin, const double* tMax) const override {
    unsigned candidates[PrimitivePacketTest::maxLanes];
    candidatesOfLanes(first, end, lanes, count, candidates);
    std::uint32_t blocked = 0;
    for (unsigned k = 0; k < count; ++k)
      if (tests_[lanes[k]].anyAmong(candidates[k], first, tMin, tMax[k])) blocked |= 1u << k;
    return blocked;
  }

 private:
  // RayTest::candidates of each lane: pairs of lanes that read the shared corners through
  // the two-ray pre-test, any other lane alone.
  void candidatesOfLanes(std::uint32_t first, std::uint32_t end, const unsigned* lanes, unsigned count,
                         unsigned* out) const {
    const unsigned none = ~0u;
    unsigned waiting = none;  // a lane for the two-ray pre-test, without its pair yet
    for (unsigned k = 0; k < count; ++k) {
      const RayTest& test = tests_[lanes[k]];
      if (!twoAtATime_ || !test.readsSharedCorners()) {
        out[k] = test.candidates(first, end);
      } else if (waiting == none) {
        waiting = k;
      } else {
        TriangleEdgeFilter::mayPassTwo(test.sharedCorners(first, end), end - first, tests_[lanes[waiting]].filter(),
                                       test.filter(), out[waiting], out[k]);
        waiting = none;
      }
    }
    if (waiting != none) out[waiting] = tests_[lanes[waiting]].candidates(first, end);
  }

  const RayTest* tests_;  // lane i's test at tests_[i] (made for the lanes traced)
  bool twoAtATime_;
};

bool TriangleMesh::intersect(const Ray& ray, double tMin, double tMax, MeshHit& hit) const {
  if (ray.direction == Vec3(0.0)) return false;
  const RayTest test(*this, ray);
  const EmbreeTriangles::Nearest nearest =
      std::visit([&](const auto& a) { return a.nearest(ray, tMin, tMax, test); }, accelerator_);
  if (!nearest.found) return false;
  // The winner's barycentric coordinates, from the same test that chose it.
  const RayTest::Best& best = test.best();
  if (!best.found || best.triangle != nearest.triangle || best.t != nearest.t) {
    throw std::logic_error("TriangleMesh: the accelerator's nearest hit is not the exact test's");
  }
  fillHit(nearest.triangle, best.t, best.b, hit);
  return true;
}

std::uint32_t TriangleMesh::intersectPacket(std::span<const Ray> rays, double tMin,
                                            std::span<const double> tMax, std::uint32_t lanes,
                                            std::span<ShapeHit> hits) const {
  // Made for the lanes traced only (a test is a few hundred bytes: an array of optionals was
  // zeroed whole, 8 kB a packet).
  UnsetLanes<RayTest, 32> tests;
  SharedRun shared;
  std::uint32_t traced = 0;
  for (std::uint32_t left = lanes; left != 0; left &= left - 1) {
    const int i = std::countr_zero(left);
    if (rays[std::size_t(i)].direction == Vec3(0.0)) continue;  // as intersect()
    std::construct_at(&tests[std::size_t(i)], *this, rays[std::size_t(i)], &shared);
    traced |= 1u << i;
  }
  if (traced == 0) return 0;
  UnsetLanes<EmbreeTriangles::Nearest, 32> nearest;  // the lanes found only
  const PacketTest packet(tests.lanes);
  const std::uint32_t found = std::visit(
      [&](const auto& a) {
        return a.nearestPacket(rays, tMin, tMax, traced, packet, std::span(nearest.lanes, rays.size()));
      },
      accelerator_);
  for (std::uint32_t left = found; left != 0; left &= left - 1) {
    const int i = std::countr_zero(left);
    const RayTest::Best& best = tests[std::size_t(i)].best();
    if (!best.found || best.triangle != nearest[i].triangle || best.t != nearest[i].t) {
      throw std::logic_error("TriangleMesh: the accelerator's nearest hit is not the exact test's");
    }
    // Straight into the caller's hit: a MeshHit filled and copied out was read back while its
    // stores were in flight (no store forwarding to the copy's wider loads).
    fillHit(nearest[i].triangle, best.t, best.b, hits[std::size_t(i)]);
  }
  return found;
}

bool TriangleMesh::occludes(const Ray& ray, double tMin, double tMax) const {
  if (ray.direction == Vec3(0.0)) return false;
  const RayTest test(*this, ray);
  return std::visit([&](const auto& a) { return a.any(ray, tMin, tMax, test); }, accelerator_);
}

std::uint32_t TriangleMesh::occludesPacket(std::span<const Ray> rays, double tMin,
                                           std::span<const double> tMax, std::uint32_t lanes) const {
  UnsetLanes<RayTest, 32> tests;  // made for the lanes traced only, as intersectPacket's
  SharedRun shared;  // as intersectPacket's
  std::uint32_t traced = 0;
  for (std::uint32_t left = lanes; left != 0; left &= left - 1) {
    const int i = std::countr_zero(left);
    if (rays[std::size_t(i)].direction == Vec3(0.0)) continue;  // as occludes()
    std::construct_at(&tests[std::size_t(i)], *this, rays[std::size_t(i)], &shared);
    traced |= 1u << i;
  }
  if (traced == 0) return 0;
  const PacketTest packet(tests.lanes);
  return std::visit([&](const auto& a) { return a.anyPacket(rays, tMin, tMax, traced, packet); }, accelerator_);
}

bool TriangleMesh::intersect(const Ray& ray, double tMin, double tMax, ShapeHit& hit) const {
  MeshHit full;
  if (!intersect(ray, tMin, tMax, full)) return false;
  hit = full.hit;
  return true;
}

bool TriangleMesh::intersectTriangle(std::uint32_t triangle, const Ray& ray, double tMin, double tMax,
                                     MeshHit& hit) const {
  if (ray.direction == Vec3(0.0)) return false;
  const RayPrecomputation pre(ray, largestCoordinate_, bounds_);
  double t, b[3];
  if (!testTriangle(triangle, pre, tMin, tMax, t, b)) return false;
  fillHit(triangle, t, b, hit);
  return true;
}

}  // namespace hillray
