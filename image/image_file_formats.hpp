#pragma once
// The image file formats: a closed family. Each member is a back end (image_files_png.cpp,
// image_files_pnm.cpp, image_files_bmp.cpp, and OpenImageIO through image_files_oiio_loader.cpp for everything else)
// and one row of the table in image_file_formats.cpp; image_io.cpp reaches the back ends only
// through that table. A member added to FileFormat without its row is a build error (the
// static_assert beside the table).

#include "image/image_files.hpp"

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace hillray::image_files {

// In the order a file's content is tried against them when it is read. openImageIO, which
// takes whatever no other member does, stays last.
enum class FileFormat { png, pnm, bmp, openImageIO };

// What a format can write under one file name.
struct OutputSupport {
  bool writable = false;      // there is a writer for the name's extension
  bool alpha = false;         // ... which can hold an alpha channel
  bool floatSamples = false;  // ... which holds floating-point samples (written unclamped)
  bool sixteenBits = false;   // ... which holds 16-bit integer samples
  // For float samples: the largest magnitude the file holds as a finite value (larger ones are
  // written as it, never as infinity; docs/robustness.md, "Colours").
  double largestFloat = 0.0;
};

struct FileFormatInfo {
  FileFormat format;
  // The file extension (lower case, with its dot) written in this format; empty for the
  // catch-all (openImageIO), which writes every extension no other member names.
  std::string_view extension;
  // Whether a file's content is in this format (false if it cannot be read); nullptr for the
  // catch-all, tried when no other member recognises the content.
  bool (*recognises)(const std::filesystem::path& path);
  // What the format can write at `path` (by its extension); may load OpenImageIO.
  OutputSupport (*outputSupport)(const std::filesystem::path& path);
  // Writes `raster` as it is. Throws std::runtime_error with the back end's message, not
  // prefixed with the file name; `path` may then be partly written.
  void (*write)(const std::filesystem::path& path, const Raster& raster);
  // Reads the samples; `type` is the sample type to convert to, honoured only by the formats
  // that can convert (openImageIO); the others return the samples as stored. Throws like write.
  Raster (*read)(const std::filesystem::path& path, std::optional<SampleType> type);
};

// Every format, in FileFormat's order: fileFormats()[i].format == FileFormat(i).
std::span<const FileFormatInfo> fileFormats();
const FileFormatInfo& fileFormat(FileFormat format);

// `path`'s extension in lower case, with its dot ("" if it has none): ".png", ".tif".
std::string lowercaseExtension(const std::filesystem::path& path);

// The member that writes files with this extension (lower case, with its dot): the one that
// names it, else the catch-all.
const FileFormatInfo& formatForExtension(std::string_view extension);

}  // namespace hillray::image_files
