#include "render/shapes/teapot.hpp"

#include <algorithm>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>
#include <unordered_map>

namespace hillray {

namespace {

using teapot_data::patches;
using teapot_data::points;

Vec3 controlPoint(int index) { return Vec3(points[index][0], points[index][1], points[index][2]); }

// GLUT's placement: rotate 270 degrees about x after scaling by 0.5 and moving down by 1.5.
Point3 place(const Vec3& p) { return Point3(0.5 * p.x, 0.5 * (p.z - 1.5), -0.5 * p.y); }
Vec3 placeNormal(const Vec3& n) { return Vec3(n.x, n.z, -n.y); }

// Cubic Bernstein weights and the quadratic ones of the derivative, at t = k / n, formed from
// t and 1 - t = (n - k) / n symmetrically, so the reversed curve gets the mirrored weights.
struct Weights {
  double cubic[4];
  double quadratic[3];
};
Weights weights(double t, double s) {
  Weights w;
  w.cubic[0] = s * s * s;
  w.cubic[1] = 3.0 * s * s * t;
  w.cubic[2] = 3.0 * s * t * t;
  w.cubic[3] = t * t * t;
  w.quadratic[0] = s * s;
  w.quadratic[1] = 2.0 * s * t;
  w.quadratic[2] = t * t;
  return w;
}
Weights weights(int k, int n) { return weights(double(k) / n, double(n - k) / n); }

Vec3 curve(const int index[4], const Weights& w) {
  Vec3 p(0.0);
  for (int i = 0; i < 4; ++i) p += w.cubic[i] * controlPoint(index[i]);
  return p;
}

struct PatchDerivatives {
  Vec3 point, du, dv, duv;
};

// P, dP/du, dP/dv, d2P/dudv of a patch (rows: u, columns: v), from differences of control
// points, so a collapsed row gives an exactly zero derivative.
PatchDerivatives evaluate(const int* patch, const Weights& wu, const Weights& wv) {
  Vec3 cp[4][4];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) cp[i][j] = controlPoint(patch[4 * i + j]);
  PatchDerivatives d{Vec3(0.0), Vec3(0.0), Vec3(0.0), Vec3(0.0)};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) d.point += wu.cubic[i] * wv.cubic[j] * cp[i][j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) d.du += 3.0 * wu.quadratic[i] * wv.cubic[j] * (cp[i + 1][j] - cp[i][j]);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) d.dv += 3.0 * wu.cubic[i] * wv.quadratic[j] * (cp[i][j + 1] - cp[i][j]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      d.duv += 9.0 * wu.quadratic[i] * wv.quadratic[j] *
               ((cp[i + 1][j + 1] - cp[i + 1][j]) - (cp[i][j + 1] - cp[i][j]));
  return d;
}

// The outward normal, Pv x Pu for this data set's patch orientation (as freeglut forms it);
// where one derivative vanishes at a collapsed edge, its limit direction
// (the mixed derivative, signed by the side of the edge the patch lies on) replaces it.
Vec3 normalAt(const PatchDerivatives& d, bool uAtStart, bool uAtEnd, bool vAtStart, bool vAtEnd) {
  Vec3 du = d.du, dv = d.dv;
  if (dv == Vec3(0.0)) {
    if (uAtStart) dv = d.duv;
    else if (uAtEnd) dv = -d.duv;
  }
  if (du == Vec3(0.0)) {
    if (vAtStart) du = d.duv;
    else if (vAtEnd) du = -d.duv;
  }
  return glm::cross(dv, du);
}

// A point on the patch grid (k / n, l / n). On the patch boundary it is the boundary curve's
// point, evaluated in the curve's canonical direction (the lexicographically smaller of its
// index list and the reversed list), so both patches sharing the curve get the same bits.
Vec3 gridPoint(const int* patch, int k, int l, int n) {
  int curveIndex[4];
  int parameter;
  if (k == 0 || k == n) {
    for (int j = 0; j < 4; ++j) curveIndex[j] = patch[4 * (k == 0 ? 0 : 3) + j];
    parameter = l;
  } else if (l == 0 || l == n) {
    for (int i = 0; i < 4; ++i) curveIndex[i] = patch[4 * i + (l == 0 ? 0 : 3)];
    parameter = k;
  } else {
    return evaluate(patch, weights(k, n), weights(l, n)).point;
  }
  int reversed[4] = {curveIndex[3], curveIndex[2], curveIndex[1], curveIndex[0]};
  if (std::lexicographical_compare(reversed, reversed + 4, curveIndex, curveIndex + 4))
    return curve(reversed, weights(n - parameter, n));
  return curve(curveIndex, weights(parameter, n));
}

struct PositionHash {
  std::size_t operator()(const glm::vec3& p) const {
    std::uint32_t bits[3];
    std::memcpy(bits, &p, sizeof(bits));
    std::size_t h = bits[0];
    h = h * 0x9E3779B97F4A7C15ull ^ bits[1];
    h = h * 0x9E3779B97F4A7C15ull ^ bits[2];
    return h;
  }
};

std::shared_ptr<const TriangleMesh> build(int n) {
  MeshData data;
  std::unordered_map<glm::vec3, std::uint32_t, PositionHash> welded;
  std::vector<std::uint32_t> vertex((n + 1) * (n + 1));
  std::vector<std::int32_t> normal((n + 1) * (n + 1));
  for (int p = 0; p < teapot_data::patchCount; ++p) {
    const int* patch = patches[p];
    for (int k = 0; k <= n; ++k)
      for (int l = 0; l <= n; ++l) {
        // + 0 turns -0 into +0, so equal positions hash equally.
        const glm::vec3 position = glm::vec3(place(gridPoint(patch, k, l, n))) + 0.0f;
        const auto [it, inserted] = welded.try_emplace(position, std::uint32_t(data.positions.size()));
        if (inserted) data.positions.push_back(position);
        vertex[k * (n + 1) + l] = it->second;
        const PatchDerivatives d = evaluate(patch, weights(k, n), weights(l, n));
        const Vec3 nrm = normalAt(d, k == 0, k == n, l == 0, l == n);
        if (nrm == Vec3(0.0)) {
          normal[k * (n + 1) + l] = -1;
        } else {
          normal[k * (n + 1) + l] = std::int32_t(data.normals.size());
          data.normals.emplace_back(glm::normalize(placeNormal(nrm)));
        }
      }
    for (int k = 0; k < n; ++k)
      for (int l = 0; l < n; ++l) {
        const int a = k * (n + 1) + l, b = (k + 1) * (n + 1) + l, c = b + 1, d = a + 1;
        const int tris[2][3] = {{a, b, c}, {a, c, d}};
        for (const auto& t : tris) {
          MeshData::Triangle tri;
          for (int m = 0; m < 3; ++m) {
            tri.vertex[m] = vertex[t[m]];
            tri.normal[m] = normal[t[m]];
          }
          data.triangles.push_back(tri);
        }
      }
  }
  return std::make_shared<const TriangleMesh>(std::move(data), ShapeKind::teapot);
}

}  // namespace

TeapotSample teapotSurface(int patch, double u, double v) {
  if (patch < 0 || patch >= teapot_data::patchCount) throw std::invalid_argument("teapotSurface: no such patch");
  const PatchDerivatives d = evaluate(patches[patch], weights(u, 1.0 - u), weights(v, 1.0 - v));
  return TeapotSample{place(d.point), placeNormal(normalAt(d, u == 0.0, u == 1.0, v == 0.0, v == 1.0))};
}

std::shared_ptr<const TriangleMesh> makeTeapot(int tessellation) {
  if (tessellation < 1 || tessellation > maxTeapotTessellation)
    throw std::invalid_argument("makeTeapot: tessellation must be from 1 to " +
                                std::to_string(maxTeapotTessellation));
  static std::mutex mutex;
  static std::map<int, std::shared_ptr<const TriangleMesh>> cache;
  std::lock_guard lock(mutex);
  auto& slot = cache[tessellation];
  if (!slot) slot = build(tessellation);
  return slot;
}

}  // namespace hillray
