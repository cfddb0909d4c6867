#pragma once
// The samples of an image file as its format stores them, shared by the format back ends
// (image_files_png.cpp, image_files_pnm.cpp, the OpenImageIO module behind
// image_files_oiio_loader.cpp; the list is image_file_formats.hpp). image_io.cpp converts
// between these and Image / Image8.

#include "platform/large_buffer.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hillray::image_files {

enum class SampleType { uint8, uint16, float32 };

// Interleaved channels (grey; grey + alpha; RGB; RGB + alpha), row 0 at the top. Exactly one
// of the vectors holds width * height * channels samples, the one `type` names.
struct Raster {
  // A file's samples are filled once, often a frame's worth at a time: in huge pages where
  // they are large enough (platform/large_buffer.hpp).
  template <typename T>
  using Samples = std::vector<T, platform::LargeBufferAllocator<T>>;

  int width = 0;
  int height = 0;
  int channels = 0;
  SampleType type = SampleType::uint8;
  Samples<std::uint8_t> u8;
  Samples<std::uint16_t> u16;
  Samples<float> f32;

  std::size_t sampleCount() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
           static_cast<std::size_t>(channels);
  }
  // Sizes the vector `type` names for width * height * channels samples.
  void allocate() {
    switch (type) {
      case SampleType::uint8: u8.assign(sampleCount(), 0); break;
      case SampleType::uint16: u16.assign(sampleCount(), 0); break;
      case SampleType::float32: f32.assign(sampleCount(), 0.0f); break;
    }
  }
  const void* data() const {
    switch (type) {
      case SampleType::uint8: return u8.data();
      case SampleType::uint16: return u16.data();
      case SampleType::float32: return f32.data();
    }
    return nullptr;
  }
  void* data() { return const_cast<void*>(static_cast<const Raster&>(*this).data()); }
};

}  // namespace hillray::image_files
