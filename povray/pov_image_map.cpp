#include "povray/pov_image_map.hpp"

#include "image/image_file_formats.hpp"
#include "povray/pov_format.hpp"

#include <sstream>

namespace hillray::pov {
namespace {

// A point of a wall within this height of z = 0 or z = 1 lies on a disk (the base or the
// cap): the object-space point POV-Ray evaluates the pattern at carries rounding errors of
// about 1e-16 of the object's size, and a band of wall this thin is never a whole pixel.
constexpr const char* kDiskHeightTolerance = "1e-9";

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string matrixText(const Mat4& m) {
  std::ostringstream out;
  out << "matrix <";
  for (int column = 0; column < 4; ++column) {
    if (column > 0) out << ", ";
    out << number(m[column][0]) << ", " << number(m[column][1]) << ", " << number(m[column][2]);
  }
  out << ">";
  return out.str();
}

}  // namespace

std::string povImageFileType(const std::string& path) {
  const std::string extension = image_files::lowercaseExtension(path);
  if (extension == ".png") return "png";
  if (extension == ".bmp") return "bmp";
  if (extension == ".jpg" || extension == ".jpeg") return "jpeg";
  if (extension == ".tif" || extension == ".tiff") return "tiff";
  if (extension == ".tga") return "tga";
  if (extension == ".gif") return "gif";
  if (extension == ".ppm") return "ppm";
  if (extension == ".pgm") return "pgm";
  if (extension == ".exr") return "exr";
  if (extension == ".hdr") return "hdr";
  if (extension == ".iff") return "iff";
  return "";
}

std::string imageMapPigmentBody(const PovPicture& picture, ImagePart part, double transmitAll) {
  const ImageWindow window = ImageWindow::fromParameters(picture.projection, picture.parameters);
  std::string type = povImageFileType(picture.path);
  if (type.empty()) type = "png";  // the exporter notes that POV-Ray cannot read the file
  std::string body = "image_map { " + type + " " + quoted(picture.path) +
                     " gamma 1.0 map_type " +
                     std::to_string(static_cast<int>(imageMapTypeOf(picture.projection)));
  // No `interpolate`: POV-Ray's default is none, the nearest texel (it accepts only 2 and 4).
  if (transmitAll != 0.0) body += " transmit all " + number(transmitAll);
  return body + " } " + matrixText(patternToObject(picture.projection, window, part));
}

int imagePartCount(ImageProjection projection) {
  return projection == ImageProjection::cubeFaces ? static_cast<int>(cubeFaces().size()) : 1;
}

std::string imagePartPattern(ImageProjection projection) {
  switch (projection) {
    case ImageProjection::square:
    case ImageProjection::sphere: return "";
    case ImageProjection::wall: {
      const std::string t = kDiskHeightTolerance;
      return "function { select(z - " + t + ", 1, select(z - (1 - " + t + "), 0, 1)) }";
    }
    case ImageProjection::cubeFaces: {
      // The face of the largest |coordinate| (x before y before z on ties, as imagePartAt),
      // on its side (a coordinate of 0 counts as positive).
      const auto value = [](int face) { return number((face + 0.5) / 6.0); };
      const auto side = [&](const char* axis, int face) {
        return std::string("select(") + axis + ", " + value(face + 1) + ", " + value(face) + ")";
      };
      return "function { select(abs(x) - max(abs(y), abs(z)), select(abs(y) - abs(z), " +
             side("z", 4) + ", " + side("y", 2) + "), " + side("x", 0) + ") }";
    }
  }
  return "";
}

}  // namespace hillray::pov
