#pragma once
// Hill's image textures (`makePixmap i FILE`, `texture i`, i > 0): a picture laid on a shape's
// surface in its own (generic) space, so it moves with the object. The texel's colour replaces
// the material's ambient and diffuse colours; emissive, specular, reflection and transmission
// are untouched.
//
// Each shape kind that takes a picture has one projection (imageProjectionOf, a switch the
// compiler checks), and each projection is one of POV-Ray 3.7's image_map map types, so the
// exporter writes `image_map { ... map_type m }` (no `interpolate`: the nearest texel) with the same pattern-space
// matrix (patternToObject) and `hillray compare` stays exact:
//
//   square        planar (0): the face's x, y                       window a b c d
//   cube          planar (0) on each face, by cubeFaces() below     window a b c d
//   taperedCylinder, cylinder, cone
//                 cylindrical (2) on the wall: the angle around z (from +x towards +y) and
//                 the height z; the base and cap disks stay untextured
//   sphere        spherical (1): longitude around z (from +x towards +y) and latitude
//
// Every other shape takes no picture (the interpreter warns; it is drawn untextured).
//
// The picture's orientation: seen from outside the face or wall, with the picture's up along
// the face's second coordinate (+z on walls and the sphere), it is not mirrored. On a square
// and the cube's +z face that is x to the right, y up; the other faces are in cubeFaces().
//
// `parameters 4 a b c d` picks the window the whole picture covers (Hill's course code,
// Cube::imageTexture): on a face, u runs from a to d along the first coordinate and v from b
// to c along the second, default -1 -1 1 1 (the whole face); outside it the picture repeats.
// On a wall, the picture goes once around, its left edge at a degrees, d = a + 360, and v runs
// from height b to c: default 0 0 1 360. On the sphere the picture covers the whole sphere,
// its left edge at longitude a degrees: 0 -90 90 360 with only a free (POV-Ray's spherical map
// cannot stretch latitude nor longitude). A list not of this form gives the defaults and a
// warning (parametersProblem).
//
// Texels: nearest, no filtering, exactly as POV-Ray's image_map without `interpolate` picks them
// (imageutil.cpp's map_pos and no_interpolation, POV-Ray 3.7.0.10): column
// int(wrap(u*w + 1e-10, w)), row int(wrap(-(v*h + 1e-10), h)) counted from the top.

#include "image/image.hpp"
#include "render/geometry.hpp"
#include "render/shapes/shape.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace hillray {

enum class ImageProjection { square, cubeFaces, wall, sphere };

// POV-Ray's image_map map_type numbers.
enum class ImageMapType { planar = 0, spherical = 1, cylindrical = 2 };

// The projection the shape kind takes a picture by; nothing for a kind that takes none.
std::optional<ImageProjection> imageProjectionOf(ShapeKind kind);
ImageMapType imageMapTypeOf(ImageProjection projection);
// "the square", "a cube face", ...: for messages.
const char* imageProjectionName(ImageProjection projection);
// The shapes that take pictures, for messages: "square, cube, cylinder, taperedCylinder, cone, sphere".
const char* shapesTakingPictures();

// One face of the generic cube: its outward normal is +-axis `normalAxis`; the picture's u runs
// along uSign * axis uAxis and v along vSign * axis vAxis (so the picture is upright and not
// mirrored seen from outside; the top and bottom faces have v along -z and +z).
struct CubeFace {
  int normalAxis;
  double normalSign;
  int uAxis;
  double uSign;
  int vAxis;
  double vSign;
};
const std::array<CubeFace, 6>& cubeFaces();

struct ImageWindow {
  double a, b, c, d;
  static ImageWindow defaults(ImageProjection projection);
  // `parameters` read for the projection: the defaults where they do not fit.
  static ImageWindow fromParameters(ImageProjection projection, const std::vector<double>& p);
  static std::optional<std::string> parametersProblem(ImageProjection projection,
                                                      const std::vector<double>& p);
};

// The part of a shape the picture is on: a cube face (0..5, cubeFaces()'s order), or the
// whole surface (0) for the square, the wall and the sphere.
using ImagePart = int;

// Which part the object-space hit point and outward normal lie on: nothing for a tapered
// cylinder's base and cap disks, which take no picture.
std::optional<ImagePart> imagePartAt(ImageProjection projection, const Point3& objectPoint,
                                     const Vec3& objectNormal);

// The affine map from the image map's pattern space to the object's space on that part, as
// the exporter writes it (`matrix`) and the renderer inverts: planar maps take u, v from the
// pattern's x, y; cylindrical and spherical maps the angle from x towards z around y, and the
// height y.
Mat4 patternToObject(ImageProjection projection, const ImageWindow& window, ImagePart part);

// Its inverse, which takes an object-space point into the pattern space: the window read from
// `parameters` (the defaults where they do not fit).
Mat4 patternFromObject(ImageProjection projection, const std::vector<double>& parameters,
                       ImagePart part);

// The texel POV-Ray's image_map (no `interpolate`, no `once`) shows at the pattern-space point.
Color imageMapTexel(const Image& picture, ImageMapType type, const Point3& patternPoint);

// The picture's colour at the object-space point of the part, with the `parameters`: the texel
// at patternFromObject times the point (the matrix kept per thread and part from one hit to
// the next while the parameters are the same).
Color imageTextureColour(const Image& picture, ImageProjection projection,
                         const std::vector<double>& parameters, ImagePart part,
                         const Point3& objectPoint);

}  // namespace hillray
