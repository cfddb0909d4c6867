#include "render/image.hpp"

namespace hillray {

Image8 quantise(const Image& image) {
  Image8 result;
  result.width = image.width;
  result.height = image.height;
  result.channels = 3;
  result.values.reserve(image.pixels.size() * 3);
  for (const Color& pixel : image.pixels) {
    result.values.push_back(quantise8(pixel.r));
    result.values.push_back(quantise8(pixel.g));
    result.values.push_back(quantise8(pixel.b));
  }
  return result;
}

}  // namespace hillray
