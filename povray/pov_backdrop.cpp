#include "povray/pov_backdrop.hpp"

#include "povray/pov_format.hpp"
#include "povray/pov_image_map.hpp"

#include <sstream>

namespace hillray::pov {

std::string backdropBlock(const Backdrop& backdrop, const std::string& path) {
  const Point3& c = backdrop.corner();
  const Vec3& a = backdrop.across();
  const Vec3& u = backdrop.upwards();
  const Vec3 normal = glm::normalize(glm::cross(a, u));
  std::string type = povImageFileType(path);
  if (type.empty()) type = "png";
  std::string quotedPath = "\"";
  for (char ch : path) {
    if (ch == '"' || ch == '\\') quotedPath += '\\';
    quotedPath += ch;
  }
  quotedPath += "\"";
  std::ostringstream out;
  out << "// backgroundImage: the picture on a rectangle filling the frame behind the scene\n"
      << "polygon { 5, " << vector(c) << ", " << vector(c + a) << ", " << vector(c + a + u) << ", "
      << vector(c + u) << ", " << vector(c) << "\n"
      << "  texture {\n"
      << "    pigment { image_map { " << type << " " << quotedPath << " gamma 1.0 map_type 0 } "
      << "matrix <" << number(a.x) << ", " << number(a.y) << ", " << number(a.z) << ", "
      << number(u.x) << ", " << number(u.y) << ", " << number(u.z) << ", " << number(normal.x)
      << ", " << number(normal.y) << ", " << number(normal.z) << ", " << number(c.x) << ", "
      << number(c.y) << ", " << number(c.z) << "> }\n"
      << "    finish { ambient 1 diffuse 0 phong 0 specular 0 }\n"
      << "  }\n"
      << "  no_shadow\n"
      << "  no_reflection\n"
      << "}\n\n";
  return out.str();
}

}  // namespace hillray::pov
