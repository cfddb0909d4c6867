#include "image/image.hpp"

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

Image linearImage(const Image8& image8) {
  Image image(image8.width, image8.height);
  const bool grey = image8.channels < 3;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      for (int c = 0; c < 3; ++c) image.at(x, y)[c] = image8.value(x, y, grey ? 0 : c) / 255.0;
    }
  }
  return image;
}

}  // namespace hillray
