#include "povray/pov_material.hpp"

#include "render/textures.hpp"

#include "povray/pov_format.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hillray::pov {
namespace {

// Hill's exponent 0 makes every highlight max(0, n.h)^0 = 1; POV-Ray keeps 1/roughness as a
// float and rejects roughness 0, so the nearest it can do is a huge roughness: n.h^(1e-30)
// is 1 to float precision for every n.h > 0 (and n.h > 0 wherever n.l > 0 and the viewer is
// on the lit side, which is the only place highlights are added).
constexpr double kRoughnessForZeroExponent = 1e30;

// The layered recipe (povray-reference.md 3.6). The two upper layers transmit half each, so
// the layers below them see a quarter: L0 scales its ambient by 1/0.5, L1 its pigment by
// 1/(0.5*0.5) (its own alpha 0.5 times the 0.5 above), L2 its filter by 1/(0.5*0.5).
constexpr double kUpperLayerTransmit = 0.5;
constexpr double kAmbientLayerScale = 1.0 / kUpperLayerTransmit;
constexpr double kBelowUpperLayersScale = 1.0 / (kUpperLayerTransmit * kUpperLayerTransmit);

// A coloured specular with a zero channel cannot pass transparency through L4 (T/Ks); such a
// channel is raised to this, giving a highlight of 1e-6 of the light (invisible in 8 bits)
// in exchange for a correct transmitted colour and shadow.
constexpr double kSmallestLayeredSpecular = 1e-6;

bool isGrey(const Color& c) { return c.r == c.g && c.g == c.b; }

double roughnessFor(double exponent) {
  return exponent == 0.0 ? kRoughnessForZeroExponent : 1.0 / exponent;
}

// Hill's thresholds: strictly above them the secondary ray is traced.
double tracedReflectivity(const Material& m, const SceneSettings& s) {
  return tracesReflection(m, s) ? m.reflectivity : 0.0;
}
double tracedTransparency(const Material& m, const SceneSettings& s) {
  return tracesRefraction(m, s) ? m.transparency : 0.0;
}

// Every finish value is written: POV-Ray's defaults (ambient 0.1, diffuse 0.6) are not Hill's.
struct Finish {
  Color ambient{0.0};
  double diffuse = 0.0;
  double specular = 0.0;
  double exponent = 1.0;
  double reflection = 0.0;
};

std::string finishBlock(const Finish& f, const std::string& indent) {
  std::ostringstream out;
  out << indent << "finish {\n";
  out << indent << "  ambient rgb " << vector(f.ambient) << "\n";
  out << indent << "  diffuse " << number(f.diffuse) << " brilliance 1\n";
  out << indent << "  phong 0\n";
  out << indent << "  specular " << number(f.specular) << " roughness "
      << number(roughnessFor(f.exponent)) << "\n";
  if (f.reflection > 0.0) out << indent << "  reflection { " << number(f.reflection) << " }\n";
  out << indent << "}\n";
  return out.str();
}

// A colour with its fourth component: kind is "rgbt" or "rgbf", `last` the transmit or filter.
std::string colourValue(const std::string& kind, const Color& colour, double last) {
  return kind + " <" + number(colour.r) + ", " + number(colour.g) + ", " + number(colour.b) +
         ", " + number(last) + ">";
}

// A texture of the pigment `pigment` (what goes between its braces) and `finish`.
std::string textureBlock(const std::string& comment, const std::string& pigment,
                         const Finish& finish, const std::string& indent) {
  std::ostringstream out;
  out << indent << "texture {  // " << comment << "\n";
  out << indent << "  pigment { " << pigment << " }\n";
  out << finishBlock(finish, indent + "  ");
  out << indent << "}\n";
  return out.str();
}

std::string textureBlock(const std::string& comment, const std::string& kind,
                         const Color& colour, double last, const Finish& finish,
                         const std::string& indent) {
  return textureBlock(comment, colourValue(kind, colour, last), finish, indent);
}

// POV-Ray stores pigment transmit as a float and takes opacity as 1 - t in float; dividing by
// the same value cancels it exactly (povray-reference.md 3.6).
double povOpacity(double transmit) { return 1.0 - double(static_cast<float>(transmit)); }

std::string singleLayer(const Material& m, const Color& ambientTotal, double reflection,
                        double transmit, const std::string& indent) {
  const double opacity = povOpacity(transmit);
  Finish finish;
  for (int c = 0; c < 3; ++c) {
    finish.ambient[c] = m.diffuse[c] != 0.0 ? ambientTotal[c] / m.diffuse[c] : 0.0;
  }
  finish.diffuse = 1.0;
  finish.specular = m.specular.r;
  finish.exponent = m.specularExponent;
  finish.reflection = reflection;
  if (m.texture == checkerboardTexture) {
    // Hill's checkerboard scales ambient and diffuse alike (render/textures.hpp), which a
    // `checker` pigment does here, as the ambient follows the pigment; in object space, as the
    // texture is written before the object's matrix.
    const Checkerboard board = Checkerboard::fromParameters(m.textureParameters);
    const Color even = m.diffuse / opacity;
    const std::string pigment = "checker " + colourValue("rgbt", even, transmit) + ", " +
                                colourValue("rgbt", board.oddFactor * m.diffuse / opacity, transmit) +
                                " scale <" + number(board.cellSize.x) + ", " +
                                number(board.cellSize.y) + ", " + number(board.cellSize.z) + ">";
    return textureBlock("Hill material, single layer, checkerboard (texture -1)", pigment, finish,
                        indent);
  }
  return textureBlock("Hill material, single layer", "rgbt", m.diffuse / opacity, transmit,
                      finish, indent);
}

std::string layered(const Material& m, const Color& ambientTotal, double reflection,
                    double transmit, const std::string& indent,
                    std::vector<std::string>& notes) {
  if (m.texture == checkerboardTexture) {
    notes.push_back("checkerboard (texture -1) not written: it has no form in the layered "
                    "recipe, so POV-Ray shows this material untextured");
  }
  const Color white(1.0);
  std::string bottomLayers;  // written first: POV-Ray's last texture is the top layer
  const bool hasSpecular = m.specular != Color(0.0);
  if (!hasSpecular) {
    // No highlight: one layer passes the transmission straight through (0.25 * 4T = T).
    bottomLayers = textureBlock("L2: transmission T", "rgbt", white,
                                kBelowUpperLayersScale * transmit, Finish{}, indent);
  } else {
    Color specular = m.specular;
    if (transmit > 0.0) {
      for (int c = 0; c < 3; ++c) {
        if (specular[c] <= 0.0) {
          specular[c] = kSmallestLayeredSpecular;
          notes.push_back("specular channel " + std::to_string(c) + " raised from " +
                          number(m.specular[c]) + " to " + number(kSmallestLayeredSpecular) +
                          " so that the transparency passes the highlight layers");
        }
      }
      bottomLayers += textureBlock("L4: transmission T (filter T/Ks)", "rgbf",
                                   Color(transmit) / specular, 1.0, Finish{}, indent);
    }
    Finish highlight;
    highlight.specular = 1.0;
    highlight.exponent = m.specularExponent;
    bottomLayers += textureBlock("L3: highlight, seen through Ks", "rgbt", white,
                                 transmit > 0.0 ? 1.0 : 0.0, highlight, indent);
    bottomLayers += textureBlock("L2: filter Ks", "rgbf", kBelowUpperLayersScale * specular,
                                 1.0, Finish{}, indent);
  }
  Finish diffuse;
  diffuse.diffuse = 1.0;
  std::string result = bottomLayers;
  result += textureBlock("L1: diffuse", "rgbt", kBelowUpperLayersScale * m.diffuse,
                         kUpperLayerTransmit, diffuse, indent);
  Finish top;
  top.ambient = kAmbientLayerScale * ambientTotal;
  top.reflection = reflection;
  result += textureBlock("L0 (top): ambient + emissive, reflection", "rgbt", white,
                         kUpperLayerTransmit, top, indent);
  return result;
}

}  // namespace

PovMaterial translateMaterial(const Material& m, const SceneSettings& settings,
                              const std::string& indent) {
  PovMaterial result;
  const Color ambientTotal = m.ambient * settings.globalAmbient + m.emissive;
  const double reflection = tracedReflectivity(m, settings);
  const double transmit = tracedTransparency(m, settings);

  if (m.reflectivity > 0.0 && reflection == 0.0) {
    result.notes.push_back("reflectivity " + number(m.reflectivity) + " <= minReflectivity " +
                           number(settings.minReflectivity) + ": no mirror ray (Hill)");
  }
  if (m.transparency > 0.0 && transmit == 0.0) {
    result.notes.push_back("transparency " + number(m.transparency) + " <= minTransparency " +
                           number(settings.minTransparency) +
                           ": no refracted ray, opaque here; a shadow-only stand-in "
                           "attenuates shadows by the transparency (Hill)");
    result.noShadow = true;
    result.shadowProxyTransmit = m.transparency;
  }

  bool diffuseCoversAmbient = true;
  for (int c = 0; c < 3; ++c) {
    if (m.diffuse[c] == 0.0 && ambientTotal[c] != 0.0) diffuseCoversAmbient = false;
  }
  const bool single = isGrey(m.specular) && transmit < 1.0 && diffuseCoversAmbient;
  result.layered = !single;
  result.textures = single ? singleLayer(m, ambientTotal, reflection, transmit, indent)
                           : layered(m, ambientTotal, reflection, transmit, indent,
                                     result.notes);
  if (transmit > 0.0) {
    if (!(m.speedOfLight > 0.0)) {
      throw std::invalid_argument("speedOfLight must be positive, not " +
                                  number(m.speedOfLight));
    }
    result.interior = indent + "interior { ior " + number(1.0 / m.speedOfLight) + " }\n";
  }
  return result;
}

std::string shadowProxyTexture(double transmit, const std::string& indent) {
  return textureBlock("shadow only: transmit T", "rgbt", Color(0.0), transmit, Finish{},
                      indent);
}

}  // namespace hillray::pov
