// Hill's image textures (render/textures/image_texture.hpp): the texel a hit takes with the
// pattern matrix kept from one hit to the next is the one the matrix made afresh gives.
#include "render/textures/image_texture.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <vector>

namespace hillray {
namespace {

bool sameBits(const Color& a, const Color& b) {
  return std::bit_cast<std::uint64_t>(a.r) == std::bit_cast<std::uint64_t>(b.r) &&
         std::bit_cast<std::uint64_t>(a.g) == std::bit_cast<std::uint64_t>(b.g) &&
         std::bit_cast<std::uint64_t>(a.b) == std::bit_cast<std::uint64_t>(b.b);
}

// What imageTextureColour computed before it kept the matrix: the window read, the matrix
// built and inverted at every hit.
Color texelMadeAfresh(const Image& picture, ImageProjection projection,
                      const std::vector<double>& parameters, ImagePart part, const Point3& p) {
  const ImageWindow window = ImageWindow::fromParameters(projection, parameters);
  const Mat4 objectFromPattern = patternToObject(projection, window, part);
  const Point3 patternPoint = Point3(glm::inverse(objectFromPattern) * glm::dvec4(p, 1.0));
  return imageMapTexel(picture, imageMapTypeOf(projection), patternPoint);
}

// Hits of several objects (each its projection and parameters: windows, defaults, lists that
// do not fit, -0 beside +0) and parts in random turns, so that the kept matrices are used,
// replaced and used again: every texel is the one made afresh, bit for bit.
TEST(ImageTextureTest, KeptPatternMatrixGivesTheTexelMadeAfreshBitForBit) {
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Image picture(7, 5);
  for (Color& c : picture.pixels) c = Color(std::abs(unit(random)), std::abs(unit(random)), std::abs(unit(random)));
  struct Textured {
    ImageProjection projection;
    std::vector<double> parameters;
  };
  const std::vector<Textured> objects = {
      {ImageProjection::cubeFaces, {}},
      {ImageProjection::cubeFaces, {-1, -1, 1, 1}},
      {ImageProjection::cubeFaces, {-0.0, -1, 1, 0.5}},
      {ImageProjection::cubeFaces, {0.0, -1, 1, 0.5}},
      {ImageProjection::square, {0.25, -2, 3, 1}},
      {ImageProjection::square, {1, 2}},  // does not fit: the defaults
      {ImageProjection::wall, {-90, 0, 0.5, 270}},
      {ImageProjection::wall, {}},
      {ImageProjection::sphere, {30, -90, 90, 390}},
      {ImageProjection::sphere, {}},
      {ImageProjection::cubeFaces, {1, 2, 3, 4, 5}},  // too many: the defaults, never kept
  };
  std::uniform_int_distribution<std::size_t> pickObject(0, objects.size() - 1);
  std::uniform_int_distribution<int> pickFace(0, 5);
  int compared = 0, differ = 0;
  for (int i = 0; i < 200000; ++i) {
    const Textured& object = objects[pickObject(random)];
    const ImagePart part = object.projection == ImageProjection::cubeFaces ? pickFace(random) : 0;
    const Point3 p(unit(random) * 1.5, unit(random) * 1.5, unit(random) * 1.5);
    // Several hits on the same object and part in a row, as neighbouring pixels are.
    const int run = 1 + i % 4;
    for (int r = 0; r < run; ++r) {
      const Point3 q = p + Vec3(0.01 * r, -0.02 * r, 0.005 * r);
      const Color kept = imageTextureColour(picture, object.projection, object.parameters, part, q);
      const Color fresh = texelMadeAfresh(picture, object.projection, object.parameters, part, q);
      if (!sameBits(kept, fresh)) ++differ;
      ++compared;
    }
  }
  EXPECT_EQ(differ, 0) << "of " << compared;
  EXPECT_GT(compared, 400000);
}

}  // namespace
}  // namespace hillray
