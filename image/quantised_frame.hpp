#pragma once
// A frame of the samples an image file of integer samples holds (8 or 16 bits a channel, RGB
// or RGB + alpha), filled a window at a time from linear colours by the quantisers of
// image.hpp. A render whose file needs nothing more keeps 3 or 6 bytes a pixel (4 or 8 with
// alpha) this way instead of a frame of doubles (24 bytes a pixel): each tile is quantised as
// it is finished (render/renderer.hpp, TileSink). The samples are, bit for bit, those
// writeImage makes of an Image holding the same colours and alpha (image_io.hpp).

#include "image/image_files.hpp"
#include "image/image_window.hpp"

#include <span>

namespace hillray {

// The samples an 8- or 16-bit file holds for `pixels`: r, g, b of each pixel in order and,
// with `withAlpha`, its alpha after them (alpha[i], or 1 where `alpha` is empty). The one
// quantisation of both writeImage (an Image) and QuantisedFrame::store (a tile's rows), so
// the two write the same bytes by construction. out holds 3 or 4 samples a pixel.
void quantiseSamples(std::span<const Color> pixels, std::span<const double> alpha, bool withAlpha,
                     std::uint8_t* out);
void quantiseSamples(std::span<const Color> pixels, std::span<const double> alpha, bool withAlpha,
                     std::uint16_t* out);

class QuantisedFrame {
 public:
  // The samples of the pixels [originX, originX + width) x [originY, originY + height) of a
  // larger frame (all of it when the origin is 0 and the sizes are the frame's), `bits` 8 or
  // 16 a channel, four channels with alpha; black, alpha 0, until stored. Throws
  // std::invalid_argument for another number of bits or a non-positive size.
  QuantisedFrame(int width, int height, int originX, int originY, int bits, bool alpha);

  // Quantises the window's pixels into their samples; the window must lie in this frame.
  // `alpha` holds the window's alpha row by row ((x1 - x0) * (y1 - y0) values), or is empty:
  // alpha 1 (as writeImage writes an Image without alpha). Safe to call concurrently for
  // windows that share no pixel.
  void store(const ImageWindow& colours, std::span<const double> alpha);

  // Pixel (x, y)'s samples as linear values that quantise back to them exactly (sample / 255
  // or / 65535: the product by 255 or 65535 lies within an ulp of the integer, well inside the
  // half a unit the rounding allows), in the larger frame's coordinates.
  Color linearColour(int x, int y) const;
  double linearAlpha(int x, int y) const;  // 1 for a frame without alpha

  int width() const { return raster_.width; }
  int height() const { return raster_.height; }
  int originX() const { return originX_; }
  int originY() const { return originY_; }
  int bits() const { return raster_.type == image_files::SampleType::uint16 ? 16 : 8; }
  bool hasAlpha() const { return raster_.channels == 4; }
  // The samples as the file's format back ends take them.
  const image_files::Raster& raster() const { return raster_; }

 private:
  double linearSample(int x, int y, int channel) const;

  image_files::Raster raster_;
  int originX_ = 0, originY_ = 0;
};

}  // namespace hillray
