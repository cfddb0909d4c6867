#include "render/image_io.hpp"

#include <OpenImageIO/imageio.h>

#include <atomic>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <unistd.h>

namespace hillray {
namespace {

namespace fs = std::filesystem;

// Distinguishes temporary files of concurrent writes within one process; the process id
// distinguishes processes.
std::atomic<unsigned> temporaryCounter{0};

// The temporary file a write goes to before it is renamed onto `target`: hidden, in the same
// directory (so the rename is atomic and never crosses file systems), and ending in the
// target's own extension, so that anything keyed on the name sees the same format:
// `dir/out.png` -> `dir/.out.png.tmp-<pid>-<n>.png`.
fs::path temporaryPathFor(const fs::path& target) {
  const std::string name = "." + target.filename().string() + ".tmp-" +
                           std::to_string(::getpid()) + "-" +
                           std::to_string(temporaryCounter.fetch_add(1)) +
                           target.extension().string();
  return target.parent_path() / name;
}

// Removes the temporary file unless released; never throws.
class TemporaryFileGuard {
 public:
  explicit TemporaryFileGuard(fs::path path) : path_(std::move(path)) {}
  ~TemporaryFileGuard() {
    if (!released_) {
      std::error_code ignored;
      fs::remove(path_, ignored);
    }
  }
  TemporaryFileGuard(const TemporaryFileGuard&) = delete;
  TemporaryFileGuard& operator=(const TemporaryFileGuard&) = delete;
  void release() { released_ = true; }

 private:
  fs::path path_;
  bool released_ = false;
};

std::runtime_error writeError(const fs::path& path, const std::string& what) {
  return std::runtime_error("cannot write image '" + path.string() + "': " + what);
}

// An OpenImageIO writer for the format `path`'s extension names; throws if there is none.
std::unique_ptr<OIIO::ImageOutput> outputFor(const fs::path& path) {
  const std::string extension = path.extension().string();
  if (extension.empty()) {
    throw writeError(path, "no file extension to choose an image format from "
                           "(use .png, .ppm, .tif, .jpg, ...)");
  }
  auto output = OIIO::ImageOutput::create(path.string());
  if (!output) {
    OIIO::geterror();  // clear OIIO's global error so it does not leak into a later call
    throw writeError(path, "unknown image file extension '" + extension + "'");
  }
  return output;
}

}  // namespace

void checkImageOutputPath(const fs::path& path) {
  outputFor(path);
  const fs::path directory = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::error_code error;
  if (!fs::is_directory(directory, error)) {
    throw writeError(path, "directory '" + directory.string() + "' does not exist");
  }
}

void writeImage(const fs::path& path, const Image& image) { writeImage8(path, quantise(image)); }

void writeImage8(const fs::path& path, const Image8& image) {
  if (image.width <= 0 || image.height <= 0 || image.channels <= 0) {
    throw writeError(path, "empty image (" + std::to_string(image.width) + "x" +
                               std::to_string(image.height) + ")");
  }
  const size_t expectedValues =
      static_cast<size_t>(image.width) * image.height * image.channels;
  if (image.values.size() != expectedValues) {
    throw writeError(path, "image holds " + std::to_string(image.values.size()) +
                               " values, expected " + std::to_string(expectedValues));
  }

  // The format is chosen from the target's extension before anything touches the disk.
  auto output = outputFor(path);

  const fs::path temporary = temporaryPathFor(path);
  TemporaryFileGuard guard(temporary);

  OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::UINT8);
  // The values are linear (File_Gamma=1.0, as POV-Ray writes them): formats that record a
  // gamma (PNG's gAMA chunk) say so, as POV-Ray's own PNGs do.
  spec.attribute("oiio:ColorSpace", "Linear");
  if (!output->open(temporary.string(), spec)) {
    throw writeError(path, output->geterror());
  }
  if (!output->write_image(OIIO::TypeDesc::UINT8, image.values.data())) {
    const std::string message = output->geterror();
    output->close();
    throw writeError(path, message);
  }
  if (!output->close()) {
    throw writeError(path, output->geterror());
  }
  output.reset();

  std::error_code renameError;
  fs::rename(temporary, path, renameError);
  if (renameError) {
    throw writeError(path, "cannot rename temporary file '" + temporary.string() +
                               "' onto it: " + renameError.message());
  }
  guard.release();
}

Image8 readImage8(const fs::path& path) {
  auto input = OIIO::ImageInput::open(path.string());
  if (!input) {
    throw std::runtime_error("cannot read image '" + path.string() + "': " + OIIO::geterror());
  }
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
    throw std::runtime_error("cannot read image '" + path.string() + "': empty image");
  }
  const int fileChannels = spec.nchannels;
  std::vector<std::uint8_t> fileValues(static_cast<size_t>(spec.width) * spec.height *
                                       fileChannels);
  if (!input->read_image(/*subimage=*/0, /*miplevel=*/0, /*chbegin=*/0, /*chend=*/fileChannels,
                         OIIO::TypeDesc::UINT8, fileValues.data())) {
    const std::string message = input->geterror();
    throw std::runtime_error("cannot read image '" + path.string() + "': " + message);
  }
  input->close();

  // RGB from the first three channels (alpha and extra channels dropped); one or two
  // channels are grey (+ alpha): the grey value is repeated in R, G and B.
  constexpr int kRgbChannels = 3;
  const bool grey = fileChannels < kRgbChannels;
  Image8 image;
  image.width = spec.width;
  image.height = spec.height;
  image.channels = kRgbChannels;
  image.values.resize(static_cast<size_t>(image.width) * image.height * kRgbChannels);
  const size_t pixelCount = static_cast<size_t>(image.width) * image.height;
  for (size_t p = 0; p < pixelCount; ++p) {
    for (int c = 0; c < kRgbChannels; ++c) {
      image.values[p * kRgbChannels + c] = fileValues[p * fileChannels + (grey ? 0 : c)];
    }
  }
  return image;
}

}  // namespace hillray
