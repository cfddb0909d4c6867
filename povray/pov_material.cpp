#include "povray/pov_material.hpp"

#include "render/textures/checkerboard.hpp"
#include "render/textures/marble.hpp"
#include "render/textures/solid_texture.hpp"
#include "render/textures/turbulence.hpp"
#include "render/textures/wood.hpp"

#include "povray/pov_format.hpp"
#include "povray/pov_image_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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

// POV-Ray keeps roughness in a float: 1/exponent for exponents up to 1/FLT_MIN (8.5e37);
// beyond, the smallest normal float, whose exponent 8.5e37 gives the same highlight to double
// precision (n.h^e is 0 for every n.h below 1 - 1e-16 at either exponent, 1 at n.h = 1). Below
// 1e-30 (roughness above 1e30) as for 0: n.h^e is 1 to float precision.
double roughnessFor(double exponent) {
  if (exponent <= 1.0 / kRoughnessForZeroExponent) return kRoughnessForZeroExponent;
  return std::max(1.0 / exponent, double(std::numeric_limits<float>::min()));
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

// The POV-Ray pattern whose value is Hill's wood or marble (render/textures/wood.hpp,
// marble.hpp): POV-Ray's pattern with its own default wave (the triangle wave), noise_generator
// 2, the turbulence with POV-Ray's default octaves, omega and lambda written out, and the scale.
// Written inside the object, before its matrix, so that it is in the object's own space.
std::string noisePattern(const char* name, const NoisePatternParameters& p) {
  std::string pattern = std::string(name) + " noise_generator 2";
  if (p.turbulence != 0.0) {
    pattern += " turbulence " + number(p.turbulence) + " octaves " +
               std::to_string(turbulenceOctaves) + " omega " + number(turbulenceOmega) +
               " lambda " + number(turbulenceLambda);
  }
  return pattern + " scale " + vector(p.scale);
}

// A solid texture as a POV-Ray pattern and the texture's values at the pattern's two ends, in
// POV-Ray's order: the checker's first (even) and second (odd) cells, or wood's and marble's
// index 0 and 1 (where the value is the index itself, so a two-entry map from 0 to 1 gives it).
struct PovPattern {
  std::string pattern;
  bool checker = false;
  double firstValue = 0.0;
  double secondValue = 1.0;
};

PovPattern povPattern(SolidTexture texture, const std::vector<double>& parameters) {
  switch (texture) {
    case SolidTexture::checkerboard: {
      const Checkerboard board = Checkerboard::fromParameters(parameters);
      return {"scale " + vector(board.cellSize), true, 1.0, board.oddFactor};
    }
    case SolidTexture::wood:
      return {noisePattern("wood", Wood::fromParameters(parameters).parameters)};
    case SolidTexture::marble:
      return {noisePattern("marble", Marble::fromParameters(parameters).parameters)};
  }
  return {};
}

// The pigment body of the pattern with the pigment `first` at its first end and `second` at
// its second: a checker of the two, or the pattern with a two-entry color_map (POV-Ray
// interpolates linearly between them, as the value scales Hill's colours linearly).
std::string patternedPigment(const PovPattern& pattern, const std::string& first,
                             const std::string& second) {
  return pattern.checker ? "checker " + first + ", " + second + " " + pattern.pattern
                         : pattern.pattern + " color_map { [0 " + first + "] [1 " + second + "] }";
}

// The single-layer finish with the texture's value `factor` applied to ambient and diffuse
// (`factor` 1: the material itself), for a pigment of diffuse / opacity, so the ambient is
// written relative to the diffuse colour. `ambientLight` is the material's ambient times the
// global ambient (emissive apart).
Finish singleLayerFinish(const Material& m, const Color& ambientLight, double reflection,
                         double factor) {
  Finish finish;
  for (int c = 0; c < 3; ++c) {
    const double ambient = factor * ambientLight[c] + m.emissive[c];
    finish.ambient[c] = m.diffuse[c] != 0.0 ? ambient / m.diffuse[c] : 0.0;
  }
  finish.diffuse = factor;
  finish.specular = std::max(0.0, m.specular.r);  // a negative one is noted by translateMaterial
  finish.exponent = m.specularExponent;
  finish.reflection = reflection;
  return finish;
}

// A solid texture in the single-layer recipe. Without emissive light the pattern goes into the
// pigment (its colours v * diffuse / opacity), which scales ambient and diffuse at once, as the
// ambient follows the pigment. With emissive light that would scale the emission too, which
// Hill's texture leaves alone; then the pattern picks between two whole textures,
// `texture_map` (or a checker of textures), which differ only in their finish's ambient and
// diffuse: POV-Ray blends the two lit colours by the pattern's value, and the emission, the
// highlight, reflection and transmission are the same in both.
std::string texturedSingleLayer(const Material& m, SolidTexture texture, const Color& ambientLight,
                                double reflection, double transmit, const std::string& indent) {
  const double opacity = povOpacity(transmit);
  const PovPattern pattern = povPattern(texture, m.textureParameters);
  const std::string name = solidTextureName(texture);
  const std::string comment = "Hill material, single layer, " + name + " (texture " +
                              std::to_string(static_cast<int>(texture)) + ")";
  const Color colour = m.diffuse / opacity;
  if (m.emissive == Color(0.0)) {
    const std::string first =
        colourValue("rgbt", pattern.firstValue * m.diffuse / opacity, transmit);
    const std::string second =
        colourValue("rgbt", pattern.secondValue * m.diffuse / opacity, transmit);
    return textureBlock(comment, patternedPigment(pattern, first, second),
                        singleLayerFinish(m, ambientLight, reflection, 1.0), indent);
  }
  // One of the two textures: the pigment and the finish with the factor applied, on lines of
  // their own between `head` ("texture {" or "[0") and `tail`, indented by `at`.
  const auto entry = [&](const std::string& at, const std::string& head, double factor,
                         const std::string& tail) {
    return at + head + "\n" + at + "  pigment { " + colourValue("rgbt", colour, transmit) +
           " }\n" + finishBlock(singleLayerFinish(m, ambientLight, reflection, factor), at + "  ") +
           at + tail + "\n";
  };
  std::ostringstream out;
  out << indent << "texture {  // " << comment << ", emissive kept out of the pattern\n";
  if (pattern.checker) {
    out << indent << "  checker\n";
    out << entry(indent + "  ", "texture {", pattern.firstValue, "}");
    out << entry(indent + "  ", "texture {", pattern.secondValue, "}");
    out << indent << "  " << pattern.pattern << "\n";
  } else {
    out << indent << "  " << pattern.pattern << "\n";
    out << indent << "  texture_map {\n";
    out << entry(indent + "    ", "[0", pattern.firstValue, "]");
    out << entry(indent + "    ", "[1", pattern.secondValue, "]");
    out << indent << "  }\n";
  }
  out << indent << "}\n";
  return out.str();
}

// The pigment body of the picture over the whole shape: one image_map, or the part pattern
// with one image_map per part (the cube's faces). `transmitAll` goes on every image_map.
std::string picturePigment(const PovPicture& picture, double transmitAll) {
  const int parts = imagePartCount(picture.projection);
  if (parts == 1) return imageMapPigmentBody(picture, 0, transmitAll);
  std::string body = imagePartPattern(picture.projection) + " pigment_map {";
  for (int part = 0; part < parts; ++part) {
    // Two equal entries around the part's value (k + 0.5) / parts: no blending with the next.
    const std::string image = imageMapPigmentBody(picture, part, transmitAll);
    body += " [" + number(double(part) / parts) + " " + image + "]";
    body += " [" + number(double(part + 1) / parts) + " " + image + "]";
  }
  return body + " }";
}

// A picture in the single-layer recipe (no emissive, grey specular, T < 1): the texel is the
// pigment, with `transmit all T`, so the finish's ambient Ig / (1 - T) and diffuse 1 / (1 - T)
// give texel * Ig and texel * light * n.l, as the texel replaces ambient and diffuse. A wall's
// disks, which take no picture, keep the untextured material: the part pattern picks between
// the two whole textures.
std::string pictureSingleLayer(const Material& m, const SceneSettings& settings,
                               const Color& ambientLight, double reflection, double transmit,
                               const PovPicture& picture, const std::string& indent) {
  const double opacity = povOpacity(transmit);
  Finish finish;
  finish.ambient = settings.globalAmbient / opacity;
  finish.diffuse = 1.0 / opacity;
  finish.specular = m.specular.r;
  finish.exponent = m.specularExponent;
  finish.reflection = reflection;
  const std::string comment = "Hill material, single layer, picture " + std::to_string(m.texture) +
                              " on " + imageProjectionName(picture.projection);
  if (picture.projection != ImageProjection::wall) {
    return textureBlock(comment, picturePigment(picture, transmit), finish, indent);
  }
  const std::string inner = indent + "    ";
  std::ostringstream out;
  out << indent << "texture {  // " << comment << "; the disks untextured\n";
  out << indent << "  " << imagePartPattern(picture.projection) << "\n";
  out << indent << "  texture_map {\n";
  out << indent << "    [0\n" << inner << "  pigment { " << picturePigment(picture, transmit)
      << " }\n" << finishBlock(finish, inner + "  ") << indent << "    ]\n";
  out << indent << "    [1\n" << inner << "  pigment { "
      << colourValue("rgbt", m.diffuse / opacity, transmit) << " }\n"
      << finishBlock(singleLayerFinish(m, ambientLight, reflection, 1.0), inner + "  ") << indent
      << "    ]\n";
  out << indent << "  }\n" << indent << "}\n";
  return out.str();
}

std::string singleLayer(const Material& m, const Color& ambientLight, double reflection,
                        double transmit, const std::string& indent) {
  if (const std::optional<SolidTexture> texture = solidTextureOf(m.texture)) {
    return texturedSingleLayer(m, *texture, ambientLight, reflection, transmit, indent);
  }
  const double opacity = povOpacity(transmit);
  return textureBlock("Hill material, single layer", "rgbt", m.diffuse / opacity, transmit,
                      singleLayerFinish(m, ambientLight, reflection, 1.0), indent);
}

std::string layered(const Material& m, const SceneSettings& settings, const Color& ambientTotal,
                    double reflection, double transmit, const PovPicture* picture,
                    const std::string& indent, std::vector<std::string>& notes) {
  const std::optional<SolidTexture> texture = solidTextureOf(m.texture);
  const Color white(1.0);
  std::string bottomLayers;  // written first: POV-Ray's last texture is the top layer
  const bool hasSpecular = m.specular != Color(0.0);
  if (!hasSpecular) {
    // No highlight: one layer passes the transmission straight through (0.25 * 4T = T).
    bottomLayers = textureBlock("L2: transmission T", "rgbt", white,
                                kBelowUpperLayersScale * transmit, Finish{}, indent);
  } else {
    Color specular = glm::max(m.specular, Color(0.0));  // negative channels: noted by translateMaterial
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
  // A solid texture's value v scales ambient and diffuse, not the emission: the pattern goes
  // into the pigments of L1 (4 v Kd) and of L0 (per channel (Ke + v Ka Ig) / (Ke + Ka Ig),
  // under L0's ambient 2 (Ke + Ka Ig)). Both keep transmit 0.5 and no filter, so every
  // layer's F, and what the layers below them add, is the same at every value.
  std::optional<PovPattern> pattern;
  std::string textureName;
  if (texture) {
    pattern = povPattern(*texture, m.textureParameters);
    textureName = std::string(solidTextureName(*texture)) + " (texture " +
                  std::to_string(m.texture) + ")";
  }
  if (picture == nullptr && pattern) {
    const auto diffuseAt = [&](double value) {
      return colourValue("rgbt", kBelowUpperLayersScale * value * m.diffuse, kUpperLayerTransmit);
    };
    result += textureBlock("L1: diffuse, " + textureName,
                           patternedPigment(*pattern, diffuseAt(pattern->firstValue),
                                            diffuseAt(pattern->secondValue)),
                           diffuse, indent);
  } else if (picture == nullptr) {
    result += textureBlock("L1: diffuse", "rgbt", kBelowUpperLayersScale * m.diffuse,
                           kUpperLayerTransmit, diffuse, indent);
  } else {
    // The texel replaces ambient and diffuse: the picture with `transmit all 0.5` and a finish
    // scaled by 1 / (0.5 * 0.5) gives texel * Ig + texel * light * n.l under the top layer.
    Finish texelFinish;
    texelFinish.ambient = kBelowUpperLayersScale * settings.globalAmbient;
    texelFinish.diffuse = kBelowUpperLayersScale;
    std::string pigment;
    if (picture->projection != ImageProjection::wall) {
      pigment = picturePigment(*picture, kUpperLayerTransmit);
    } else {
      // The disks take the untextured diffuse colour; their ambient is then diffuse * Ig.
      pigment = imagePartPattern(ImageProjection::wall) + " pigment_map { [0 " +
                imageMapPigmentBody(*picture, 0, kUpperLayerTransmit) + "] [1 " +
                colourValue("rgbt", m.diffuse, kUpperLayerTransmit) + "] }";
      if (m.ambient != m.diffuse) {
        notes.push_back("the disks of this pictured wall show ambient = diffuse * globalAmbient "
                        "(the layered recipe has one ambient for the picture and them)");
      }
    }
    result += textureBlock("L1: picture " + std::to_string(m.texture) + " on " +
                               imageProjectionName(picture->projection),
                           pigment, texelFinish, indent);
  }
  Finish top;
  top.ambient = kAmbientLayerScale * (picture == nullptr ? ambientTotal : m.emissive);
  top.reflection = reflection;
  if (picture == nullptr && pattern) {
    const Color ambientLight = m.ambient * settings.globalAmbient;
    const auto ambientAt = [&](double value) {
      Color share(1.0);  // a channel with no ambient light at all adds nothing at any value
      for (int c = 0; c < 3; ++c) {
        if (ambientTotal[c] != 0.0) share[c] = (m.emissive[c] + value * ambientLight[c]) / ambientTotal[c];
      }
      return colourValue("rgbt", share, kUpperLayerTransmit);
    };
    result += textureBlock("L0 (top): ambient (" + textureName + ") + emissive, reflection",
                           patternedPigment(*pattern, ambientAt(pattern->firstValue),
                                            ambientAt(pattern->secondValue)),
                           top, indent);
    return result;
  }
  result += textureBlock("L0 (top): ambient + emissive, reflection", "rgbt", white,
                         kUpperLayerTransmit, top, indent);
  return result;
}

}  // namespace

PovMaterial translateMaterial(const Material& m, const SceneSettings& settings,
                              const std::string& indent, const PovPicture* picture) {
  PovMaterial result;
  const Color ambientLight = m.ambient * settings.globalAmbient;
  const Color ambientTotal = ambientLight + m.emissive;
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

  if (m.specular.r < 0.0 || m.specular.g < 0.0 || m.specular.b < 0.0) {
    // Hill's model adds specular * highlight, so a negative specular darkens the highlight;
    // POV-Ray's specular is a brightness and cannot subtract.
    const std::string what = "specular " + number(m.specular.r) + " " + number(m.specular.g) + " " +
                             number(m.specular.b) +
                             " darkens the highlight in hillray; POV-Ray cannot subtract a highlight, "
                             "so its negative channels are written as 0";
    result.notes.push_back(what);
    result.inexact.push_back(what);
  }
  if (m.specular != Color(0.0) && m.specularExponent > 1.0 / double(std::numeric_limits<float>::min())) {
    result.notes.push_back("specularExponent " + number(m.specularExponent) +
                           " is beyond POV-Ray's float roughness: written as roughness " +
                           number(roughnessFor(m.specularExponent)) +
                           ", the same highlight to double precision");
  }

  bool diffuseCoversAmbient = true;
  for (int c = 0; c < 3; ++c) {
    if (m.diffuse[c] == 0.0 && ambientTotal[c] != 0.0) diffuseCoversAmbient = false;
  }
  if (picture != nullptr) {
    if (povImageFileType(picture->path).empty()) {
      result.notes.push_back("POV-Ray 3.7 reads no files like " + picture->path +
                             ": convert the picture to PNG for POV-Ray");
    }
    // The texel replaces ambient and diffuse, so only emission keeps the single layer off.
    const bool single = isGrey(m.specular) && transmit < 1.0 && m.emissive == Color(0.0);
    result.layered = !single;
    result.textures =
        single ? pictureSingleLayer(m, settings, ambientLight, reflection, transmit, *picture, indent)
               : layered(m, settings, ambientTotal, reflection, transmit, picture, indent,
                         result.notes);
  } else {
    const bool single = isGrey(m.specular) && transmit < 1.0 && diffuseCoversAmbient;
    result.layered = !single;
    result.textures = single ? singleLayer(m, ambientLight, reflection, transmit, indent)
                             : layered(m, settings, ambientTotal, reflection, transmit, nullptr,
                                       indent, result.notes);
  }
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
