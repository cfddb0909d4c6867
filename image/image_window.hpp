#pragma once
// A window of a frame's pixels: the rectangle [x0, x1) x [y0, y1) of a frame of
// frameWidth x frameHeight pixels, addressed in the frame's coordinates, wherever its pixels
// are kept: in the frame itself (an Image is the window of its whole frame) or in a buffer of
// the window's own size. Antialiasing methods write a tile's pixels into one
// (render/antialiasing/antialiaser.hpp), so a tile can be rendered without the frame's memory.
//
// A view, like std::span: copying it copies no pixels, and the pixels must outlive it.

#include "image/image.hpp"

#include <cstddef>
#include <span>

namespace hillray {

class ImageWindow {
 public:
  // The whole frame, its pixels the image's own.
  ImageWindow(Image& frame)  // NOLINT(google-explicit-constructor): an Image is its own window
      : ImageWindow(frame.pixels.data(), frame.width, 0, 0, frame.width, frame.height, frame.width, frame.height) {}

  // [x0, x1) x [y0, y1) of a frameWidth x frameHeight frame, pixel (x, y) at
  // origin[(y - y0) * stride + (x - x0)].
  ImageWindow(Color* origin, int stride, int x0, int y0, int x1, int y1, int frameWidth, int frameHeight)
      : origin_(origin), stride_(stride), x0_(x0), y0_(y0), x1_(x1), y1_(y1),
        frameWidth_(frameWidth), frameHeight_(frameHeight) {}

  // Pixel (x, y) of the frame, which must lie in the window.
  Color& at(int x, int y) const {
    return origin_[static_cast<std::size_t>(y - y0_) * static_cast<std::size_t>(stride_) + (x - x0_)];
  }

  // Row y's pixels from x0 to x1.
  std::span<Color> row(int y) const { return {&at(x0_, y), static_cast<std::size_t>(x1_ - x0_)}; }

  // The part [x0, x1) x [y0, y1) of this window, which must lie in it: the same pixels.
  ImageWindow part(int x0, int y0, int x1, int y1) const {
    return ImageWindow(&at(x0, y0), stride_, x0, y0, x1, y1, frameWidth_, frameHeight_);
  }

  int x0() const { return x0_; }
  int y0() const { return y0_; }
  int x1() const { return x1_; }
  int y1() const { return y1_; }
  int frameWidth() const { return frameWidth_; }
  int frameHeight() const { return frameHeight_; }

 private:
  Color* origin_;  // pixel (x0, y0)
  int stride_;     // pixels from a row's start to the next's
  int x0_, y0_, x1_, y1_;
  int frameWidth_, frameHeight_;
};

}  // namespace hillray
