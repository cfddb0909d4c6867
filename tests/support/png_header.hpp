#pragma once
// What a PNG file's header says, read from its bytes, for the tests that check the size of an
// image hillray wrote without decoding it.

#include <string>

namespace hillray::testing_support {

// The width in the IHDR chunk (bytes 16-19, big-endian, after the 8-byte signature and the
// chunk's length and type); -1 when the bytes are too few to hold IHDR.
inline long pngWidth(const std::string& png) {
  if (png.size() < 24) return -1;
  long width = 0;
  for (int i = 16; i < 20; ++i) width = (width << 8) | static_cast<unsigned char>(png[i]);
  return width;
}

}  // namespace hillray::testing_support
