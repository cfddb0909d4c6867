#include "image/quantised_frame.hpp"

#include <cstddef>
#include <stdexcept>

namespace hillray {

namespace {

template <typename Sample>
void quantiseSamplesInto(std::span<const Color> pixels, std::span<const double> alpha, bool withAlpha,
                         Sample* out) {
  if (!withAlpha) {
    // The common case (every PNG or PPM render without alpha) in lanes: the same values.
    if constexpr (sizeof(Sample) == 1) quantise8(pixels, out);
    else quantise16(pixels, out);
    return;
  }
  const auto quantise = [](double v) {
    if constexpr (sizeof(Sample) == 1) return quantise8(v);
    else return quantise16(v);
  };
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const Color& colour = pixels[i];
    Sample* const samples = out + 4 * i;
    samples[0] = quantise(colour.r);
    samples[1] = quantise(colour.g);
    samples[2] = quantise(colour.b);
    samples[3] = quantise(alpha.empty() ? 1.0 : alpha[i]);
  }
}

}  // namespace

void quantiseSamples(std::span<const Color> pixels, std::span<const double> alpha, bool withAlpha,
                     std::uint8_t* out) {
  quantiseSamplesInto(pixels, alpha, withAlpha, out);
}

void quantiseSamples(std::span<const Color> pixels, std::span<const double> alpha, bool withAlpha,
                     std::uint16_t* out) {
  quantiseSamplesInto(pixels, alpha, withAlpha, out);
}

QuantisedFrame::QuantisedFrame(int width, int height, int originX, int originY, int bits, bool alpha)
    : originX_(originX), originY_(originY) {
  if (bits != 8 && bits != 16) throw std::invalid_argument("a quantised frame holds 8 or 16 bits a channel");
  if (width <= 0 || height <= 0) throw std::invalid_argument("a quantised frame's size must be positive");
  raster_.width = width;
  raster_.height = height;
  raster_.channels = alpha ? 4 : 3;
  raster_.type = bits == 16 ? image_files::SampleType::uint16 : image_files::SampleType::uint8;
  raster_.allocate();
}

void QuantisedFrame::store(const ImageWindow& colours, std::span<const double> alpha) {
  const std::size_t channels = static_cast<std::size_t>(raster_.channels);
  const bool sixteen = raster_.type == image_files::SampleType::uint16;
  const std::size_t windowWidth = static_cast<std::size_t>(colours.x1() - colours.x0());
  for (int y = colours.y0(); y < colours.y1(); ++y) {
    const std::span<const Color> row = colours.row(y);
    const std::size_t first =
        (static_cast<std::size_t>(y - originY_) * static_cast<std::size_t>(raster_.width) +
         static_cast<std::size_t>(colours.x0() - originX_)) * channels;
    const std::span<const double> rowAlpha =
        alpha.empty() ? alpha : alpha.subspan(static_cast<std::size_t>(y - colours.y0()) * windowWidth, row.size());
    if (sixteen) quantiseSamples(row, rowAlpha, channels == 4, raster_.u16.data() + first);
    else quantiseSamples(row, rowAlpha, channels == 4, raster_.u8.data() + first);
  }
}

double QuantisedFrame::linearSample(int x, int y, int channel) const {
  const std::size_t at = (static_cast<std::size_t>(y - originY_) * static_cast<std::size_t>(raster_.width) +
                          static_cast<std::size_t>(x - originX_)) * static_cast<std::size_t>(raster_.channels) +
                         static_cast<std::size_t>(channel);
  return raster_.type == image_files::SampleType::uint16 ? raster_.u16[at] / 65535.0 : raster_.u8[at] / 255.0;
}

Color QuantisedFrame::linearColour(int x, int y) const {
  return Color(linearSample(x, y, 0), linearSample(x, y, 1), linearSample(x, y, 2));
}

double QuantisedFrame::linearAlpha(int x, int y) const { return hasAlpha() ? linearSample(x, y, 3) : 1.0; }

}  // namespace hillray
