#include "render/textures/checkerboard.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hillray {
namespace {

bool validEdge(double s) { return std::isfinite(s) && s > 0.0; }

std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace

std::optional<std::string> Checkerboard::parametersProblem(const std::vector<double>& p) {
  const size_t n = p.size();
  if (n > 4) {
    return "it reads 0 to 4 numbers (s | s k | sx sy sz | sx sy sz k), not " + std::to_string(n);
  }
  const size_t edges = n >= 3 ? 3 : std::min<size_t>(n, 1);  // s, or sx sy sz
  for (size_t i = 0; i < edges; ++i) {
    if (!validEdge(p[i])) return "cell edge " + formatNumber(p[i]) + " is not a positive number";
  }
  if ((n == 2 || n == 4) && !std::isfinite(p[n - 1])) {
    return "odd-cell factor " + formatNumber(p[n - 1]) + " is not a number";
  }
  return std::nullopt;
}

Checkerboard Checkerboard::fromParameters(const std::vector<double>& p) {
  Checkerboard board;
  if (parametersProblem(p)) return board;
  switch (p.size()) {
    case 1:
      board.cellSize = Vec3(p[0]);
      break;
    case 2:
      board.cellSize = Vec3(p[0]);
      board.oddFactor = p[1];
      break;
    case 3:
      board.cellSize = Vec3(p[0], p[1], p[2]);
      break;
    case 4:
      board.cellSize = Vec3(p[0], p[1], p[2]);
      board.oddFactor = p[3];
      break;
    default:
      break;
  }
  return board;
}

double Checkerboard::value(const Point3& p) const {
  // Cell indices as doubles: exact integers up to 2^53, no overflow for far-away points.
  const double e = checkerBoundaryTolerance;
  const double sum = std::floor(p.x / cellSize.x + e) + std::floor(p.y / cellSize.y + e) +
                     std::floor(p.z / cellSize.z + e);
  return std::fmod(sum, 2.0) == 0.0 ? 1.0 : oddFactor;
}

}  // namespace hillray
