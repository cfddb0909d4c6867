#include "render/textures/image_texture.hpp"

#include "render/textures/kept_parameters.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>

namespace hillray {
namespace {

// POV-Ray's EPSILON (configbackend.h), which map_pos adds to both texel coordinates.
constexpr double povTexelOffset = 1e-10;

// A tapered cylinder's base and cap disks have object normals along z; every wall normal has
// a radial part of at least 1/sqrt(1 + (s - 1)^2) of its length (s the small radius), while a
// disk's normal, taken back from world space, has a radial part of the order of the rounding
// error (1e-15 of its length). Below this fraction the point is on a disk: exact for walls of
// s < 1e6.
constexpr double diskNormalRadialFraction = 1e-6;

constexpr std::array<CubeFace, 6> kCubeFaces{{
    {0, +1.0, 2, -1.0, 1, +1.0},  // +x: u along -z, v along +y
    {0, -1.0, 2, +1.0, 1, +1.0},  // -x: u along +z
    {1, +1.0, 0, +1.0, 2, -1.0},  // +y (top): u along +x, v along -z
    {1, -1.0, 0, +1.0, 2, +1.0},  // -y (bottom): v along +z
    {2, +1.0, 0, +1.0, 1, +1.0},  // +z: x right, y up (the square's)
    {2, -1.0, 0, -1.0, 1, +1.0},  // -z: u along -x
}};
constexpr int squareFace = 4;  // the square is the cube's +z face

std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

double povWrap(double value, double limit) {
  double wrapped = std::fmod(value, limit);
  if (wrapped < 0.0) wrapped += limit;
  return wrapped;
}

// POV-Ray's angle of (x, z) from +x towards +z, as a fraction of a turn in [0, 1); the caller
// has made sure (x, z) is not zero.
double povTurn(double x, double z) {
  const double len = std::sqrt(x * x + z * z);
  double theta;
  if (z == 0.0) {
    theta = x > 0 ? 0.0 : std::numbers::pi;
  } else {
    theta = std::acos(x / len);
    if (z < 0.0) theta = 2.0 * std::numbers::pi - theta;
  }
  return theta / (2.0 * std::numbers::pi);
}

}  // namespace

std::optional<ImageProjection> imageProjectionOf(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::square: return ImageProjection::square;
    case ShapeKind::cube: return ImageProjection::cubeFaces;
    case ShapeKind::taperedCylinder:
    case ShapeKind::cylinder:
    case ShapeKind::cone: return ImageProjection::wall;
    case ShapeKind::sphere: return ImageProjection::sphere;
    case ShapeKind::taperedTube:
    case ShapeKind::plane:
    case ShapeKind::torus:
    case ShapeKind::teapot:
    case ShapeKind::tetrahedron:
    case ShapeKind::octahedron:
    case ShapeKind::dodecahedron:
    case ShapeKind::icosahedron:
    case ShapeKind::buckyball:
    case ShapeKind::diamond:
    case ShapeKind::polyhedron:
    case ShapeKind::mesh:
    case ShapeKind::extrude: return std::nullopt;
  }
  return std::nullopt;
}

ImageMapType imageMapTypeOf(ImageProjection projection) {
  switch (projection) {
    case ImageProjection::square:
    case ImageProjection::cubeFaces: return ImageMapType::planar;
    case ImageProjection::wall: return ImageMapType::cylindrical;
    case ImageProjection::sphere: return ImageMapType::spherical;
  }
  return ImageMapType::planar;
}

const char* imageProjectionName(ImageProjection projection) {
  switch (projection) {
    case ImageProjection::square: return "the square";
    case ImageProjection::cubeFaces: return "a cube face";
    case ImageProjection::wall: return "a cylinder's wall";
    case ImageProjection::sphere: return "the sphere";
  }
  return "?";
}

const char* shapesTakingPictures() {
  return "square, cube, cylinder, taperedCylinder, cone, sphere";
}

const std::array<CubeFace, 6>& cubeFaces() { return kCubeFaces; }

ImageWindow ImageWindow::defaults(ImageProjection projection) {
  switch (projection) {
    case ImageProjection::square:
    case ImageProjection::cubeFaces: return {-1.0, -1.0, 1.0, 1.0};
    case ImageProjection::wall: return {0.0, 0.0, 1.0, 360.0};
    case ImageProjection::sphere: return {0.0, -90.0, 90.0, 360.0};
  }
  return {-1.0, -1.0, 1.0, 1.0};
}

std::optional<std::string> ImageWindow::parametersProblem(ImageProjection projection,
                                                          const std::vector<double>& p) {
  if (p.empty()) return std::nullopt;
  if (p.size() != 4) {
    return "a picture reads 4 numbers (a b c d), not " + std::to_string(p.size());
  }
  for (double value : p) {
    if (!std::isfinite(value)) return formatNumber(value) + " is not a number";
  }
  const double a = p[0], b = p[1], c = p[2], d = p[3];
  switch (projection) {
    case ImageProjection::square:
    case ImageProjection::cubeFaces:
      if (a == d || b == c) return "the window " + formatNumber(a) + ".." + formatNumber(d) +
                                   " by " + formatNumber(b) + ".." + formatNumber(c) + " is empty";
      return std::nullopt;
    case ImageProjection::wall:
      if (d - a != 360.0) {
        return "on a wall the picture goes once around: d must be a + 360 (a the angle of its "
               "left edge in degrees), not " + formatNumber(d);
      }
      if (b == c) return "the height window " + formatNumber(b) + ".." + formatNumber(c) + " is empty";
      return std::nullopt;
    case ImageProjection::sphere:
      if (d - a != 360.0 || b != -90.0 || c != 90.0) {
        return "on a sphere the picture covers the whole sphere: only a (the longitude of its "
               "left edge) is free, b c d must be -90 90 a+360";
      }
      return std::nullopt;
  }
  return std::nullopt;
}

ImageWindow ImageWindow::fromParameters(ImageProjection projection, const std::vector<double>& p) {
  if (p.size() != 4 || parametersProblem(projection, p)) return defaults(projection);
  return {p[0], p[1], p[2], p[3]};
}

std::optional<ImagePart> imagePartAt(ImageProjection projection, const Point3& objectPoint,
                                     const Vec3& objectNormal) {
  switch (projection) {
    case ImageProjection::square:
    case ImageProjection::sphere: return 0;
    case ImageProjection::wall: {
      const double radial = std::hypot(objectNormal.x, objectNormal.y);
      if (radial <= diskNormalRadialFraction * glm::length(objectNormal)) return std::nullopt;
      return 0;
    }
    case ImageProjection::cubeFaces: {
      const Vec3 size = glm::abs(objectPoint);
      int axis = 0;
      if (size.y > size[axis]) axis = 1;
      if (size.z > size[axis]) axis = 2;
      const bool positive = objectPoint[axis] >= 0.0;
      return axis * 2 + (positive ? 0 : 1);
    }
  }
  return std::nullopt;
}

Mat4 patternToObject(ImageProjection projection, const ImageWindow& w, ImagePart part) {
  Mat4 m(0.0);  // m[column][row]
  m[3][3] = 1.0;
  switch (projection) {
    case ImageProjection::square:
    case ImageProjection::cubeFaces: {
      const CubeFace& face = kCubeFaces[projection == ImageProjection::square ? squareFace : part];
      m[0][face.uAxis] = face.uSign * (w.d - w.a);
      m[1][face.vAxis] = face.vSign * (w.c - w.b);
      m[2][face.normalAxis] = 1.0;
      m[3][face.uAxis] = face.uSign * w.a;
      m[3][face.vAxis] = face.vSign * w.b;
      return m;
    }
    case ImageProjection::wall:
    case ImageProjection::sphere: {
      // Pattern (X, Z) turned by a about z gives the object's (x, y); pattern y is the height.
      const double angle = w.a * std::numbers::pi / 180.0;
      const double cosine = w.a == 0.0 ? 1.0 : std::cos(angle);
      const double sine = w.a == 0.0 ? 0.0 : std::sin(angle);
      m[0][0] = cosine;
      m[0][1] = sine;
      m[2][0] = -sine;
      m[2][1] = cosine;
      if (projection == ImageProjection::wall) {
        m[1][2] = w.c - w.b;
        m[3][2] = w.b;
      } else {
        m[1][2] = 1.0;
      }
      return m;
    }
  }
  return Mat4(1.0);
}

Color imageMapTexel(const Image& picture, ImageMapType type, const Point3& p) {
  const double width = picture.width;
  const double height = picture.height;
  double u = 0.0;
  double v = 0.0;
  switch (type) {
    case ImageMapType::planar:
      u = std::fmod(p.x * width, width);
      v = std::fmod(p.y * height, height);
      break;
    case ImageMapType::cylindrical: {
      v = std::fmod(p.y * height, height);
      const double len = glm::length(p);
      if (len == 0.0 || (p.x == 0.0 && p.z == 0.0)) break;  // on the axis: POV's "off the map"
      u = povTurn(p.x / len, p.z / len) * width;
      break;
    }
    case ImageMapType::spherical: {
      const double len = glm::length(p);
      if (len == 0.0) break;
      const Point3 q = p / len;
      v = (0.5 + std::asin(q.y) / std::numbers::pi) * height;
      if (q.x != 0.0 || q.z != 0.0) u = povTurn(q.x, q.z) * width;
      break;
    }
  }
  const double column = povWrap(u + povTexelOffset, width);
  const double row = povWrap(-(v + povTexelOffset), height);
  const int x = std::min(picture.width - 1, std::max(0, static_cast<int>(column)));
  const int y = std::min(picture.height - 1, std::max(0, static_cast<int>(row)));
  // POV-Ray holds a texel as floats (an 8-bit value v as v / 255.0f): so does the texel here,
  // so that lit values round alike.
  const Color& texel = picture.at(x, y);
  return Color(static_cast<float>(texel.r), static_cast<float>(texel.g), static_cast<float>(texel.b));
}

Mat4 patternFromObject(ImageProjection projection, const std::vector<double>& parameters,
                       ImagePart part) {
  const ImageWindow window = ImageWindow::fromParameters(projection, parameters);
  return glm::inverse(patternToObject(projection, window, part));
}

namespace {

// The last patternFromObject of each part on this thread (kept_parameters.hpp): hits next to
// one another are mostly on the same picture and part, so each hit need not read its
// parameters, build the matrix and invert it again (2-3 % of examples/pictures.sdl's time).
struct PatternMatrixCache {
  static constexpr int parts = 6;  // the cube's faces; every other projection has one
  KeptFromParameters<ImageProjection, Mat4> entries[parts];

  const Mat4& lookUp(ImageProjection projection, const std::vector<double>& parameters,
                     ImagePart part) {
    const auto make = [&] { return patternFromObject(projection, parameters, part); };
    if (parameters.size() > KeptFromParameters<ImageProjection, Mat4>::maxCount || part < 0 ||
        part >= parts) {
      scratch = make();
      return scratch;
    }
    return entries[part].lookUp(projection, parameters, make);
  }
  Mat4 scratch{1.0};
};

}  // namespace

Color imageTextureColour(const Image& picture, ImageProjection projection,
                         const std::vector<double>& parameters, ImagePart part,
                         const Point3& objectPoint) {
  thread_local PatternMatrixCache cache;
  const Mat4& inverse = cache.lookUp(projection, parameters, part);
  const Point3 patternPoint = Point3(inverse * glm::dvec4(objectPoint, 1.0));
  return imageMapTexel(picture, imageMapTypeOf(projection), patternPoint);
}

}  // namespace hillray
