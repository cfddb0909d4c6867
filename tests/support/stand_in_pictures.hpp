#pragma once
// Stand-ins for room2.dat's two bitmaps (../shared/corpus/hill/scenes), neat.bmp and cool.bmp,
// which were never published: 24-bit BMP files of 12 x 9 texels, no two texels alike and no
// symmetry (red grows along x, green falls along y), so that a flipped or transposed picture
// shows. The seed shifts the colours, so that two stand-ins differ.

#include "image/image.hpp"
#include "image/image_io.hpp"

#include <cstdint>
#include <filesystem>

namespace hillray::testing_support {

inline void writeStandInPicture(const std::filesystem::path& path, int seed) {
  Image8 picture;
  picture.width = 12;
  picture.height = 9;
  for (int y = 0; y < picture.height; ++y) {
    for (int x = 0; x < picture.width; ++x) {
      picture.values.push_back(static_cast<std::uint8_t>(30 + 18 * x + seed));
      picture.values.push_back(static_cast<std::uint8_t>(220 - 22 * y));
      picture.values.push_back(static_cast<std::uint8_t>((seed * 37 + 11 * x * y) % 256));
    }
  }
  writeImage8(path, picture);
}

// room2.dat's pictures as the corpus tests make them: neat.bmp (the wall) and cool.bmp (the
// two cubes) in `directory`, for -I.
inline void writeRoom2StandIns(const std::filesystem::path& directory) {
  writeStandInPicture(directory / "neat.bmp", 0);
  writeStandInPicture(directory / "cool.bmp", 90);
}

}  // namespace hillray::testing_support
