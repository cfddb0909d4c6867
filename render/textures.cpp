#include "render/textures.hpp"

#include <cmath>

namespace hillray {
namespace {

bool validEdge(double s) { return std::isfinite(s) && s > 0.0; }

}  // namespace

Checkerboard Checkerboard::fromParameters(const std::vector<double>& p) {
  Checkerboard board;
  Vec3 edges = board.cellSize;
  double odd = board.oddFactor;
  switch (p.size()) {
    case 1: edges = Vec3(p[0]); break;
    case 2: edges = Vec3(p[0]); odd = p[1]; break;
    case 3: edges = Vec3(p[0], p[1], p[2]); break;
    case 4: edges = Vec3(p[0], p[1], p[2]); odd = p[3]; break;
    default: break;
  }
  if (validEdge(edges.x) && validEdge(edges.y) && validEdge(edges.z)) board.cellSize = edges;
  if (std::isfinite(odd)) board.oddFactor = odd;
  return board;
}

double Checkerboard::value(const Point3& p) const {
  // Cell indices as doubles: exact integers up to 2^53, no overflow for far-away points.
  const double sum = std::floor(p.x / cellSize.x) + std::floor(p.y / cellSize.y) +
                     std::floor(p.z / cellSize.z);
  return std::fmod(sum, 2.0) == 0.0 ? 1.0 : oddFactor;
}

double solidTextureValue(const Material& material, const Point3& objectPoint) {
  if (material.texture == checkerboardTexture) {
    return Checkerboard::fromParameters(material.textureParameters).value(objectPoint);
  }
  return 1.0;
}

}  // namespace hillray
