#include "render/antialiasing/filtered.hpp"

#include "render/sample_hash.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hillray {
namespace {

// One axis of each filter, for |x| <= radius.
double tent(double x, double radius) { return std::max(0.0, 1.0 - std::abs(x) / radius); }

double gaussian(double x, double radius) {
  constexpr double alpha = 2.0;  // as pbrt's default; shifted to reach 0 at the radius
  return std::max(0.0, std::exp(-alpha * x * x) - std::exp(-alpha * radius * radius));
}

// Mitchell-Netravali with B = C = 1/3, its [-2, 2] support scaled to the radius.
double mitchell(double x, double radius) {
  constexpr double b = 1.0 / 3.0, c = 1.0 / 3.0;
  const double t = std::abs(2.0 * x / radius);
  if (t >= 2.0) return 0.0;
  if (t >= 1.0) {
    return ((-b - 6 * c) * t * t * t + (6 * b + 30 * c) * t * t + (-12 * b - 48 * c) * t +
            (8 * b + 24 * c)) / 6.0;
  }
  return ((12 - 9 * b - 6 * c) * t * t * t + (-18 + 12 * b + 6 * c) * t * t + (6 - 2 * b)) / 6.0;
}

}  // namespace

double ReconstructionFilter::weight(double dx, double dy) const {
  if (std::abs(dx) > radius || std::abs(dy) > radius) return 0.0;
  switch (kind) {
    case FilterKind::box:
      return 1.0;
    case FilterKind::tent:
      return tent(dx, radius) * tent(dy, radius);
    case FilterKind::gaussian:
      return gaussian(dx, radius) * gaussian(dy, radius);
    case FilterKind::mitchell:
      return mitchell(dx, radius) * mitchell(dy, radius);
  }
  return 0.0;
}

ReconstructionFilter parseReconstructionFilter(const std::string& text) {
  const size_t colon = text.find(':');
  const std::string name = text.substr(0, colon);
  ReconstructionFilter filter;
  if (name == "box") {
    filter = {FilterKind::box, 0.5};
  } else if (name == "tent") {
    filter = {FilterKind::tent, 1.0};
  } else if (name == "gaussian") {
    filter = {FilterKind::gaussian, 1.5};
  } else if (name == "mitchell") {
    filter = {FilterKind::mitchell, 2.0};
  } else {
    throw std::invalid_argument("unknown filter '" + text +
                                "' (known: box, tent, gaussian, mitchell, each with an optional "
                                ":RADIUS)");
  }
  if (colon != std::string::npos) {
    const std::string radius = text.substr(colon + 1);
    size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(radius, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != radius.size() || !(value > 0.0) || value > 16.0) {
      throw std::invalid_argument("filter radius in '" + text +
                                  "' must be a number in (0, 16] pixels");
    }
    filter.radius = value;
  }
  return filter;
}

void pixelSamplePositions(const AntialiasingSettings& settings, int x, int y,
                          std::vector<std::pair<double, double>>& positions) {
  positions.clear();
  const int n = settings.samplesPerAxis;
  const double step = 1.0 / n;
  switch (settings.method) {
    case AntialiasingMethod::grid:
      for (int sy = 0; sy < n; ++sy) {
        for (int sx = 0; sx < n; ++sx) positions.emplace_back(x + (sx + 0.5) * step, y + (sy + 0.5) * step);
      }
      return;
    case AntialiasingMethod::jitter:
      for (int sy = 0; sy < n; ++sy) {
        for (int sx = 0; sx < n; ++sx) {
          const auto sample = static_cast<std::uint32_t>(sy * n + sx);
          positions.emplace_back(x + (sx + sampleUniform(settings.seed, x, y, sample, 0)) * step,
                                 y + (sy + sampleUniform(settings.seed, x, y, sample, 1)) * step);
        }
      }
      return;
    case AntialiasingMethod::random:
      for (int s = 0; s < n; ++s) {
        const auto sample = static_cast<std::uint32_t>(s);
        positions.emplace_back(x + sampleUniform(settings.seed, x, y, sample, 0),
                               y + sampleUniform(settings.seed, x, y, sample, 1));
      }
      return;
    default:
      throw std::invalid_argument("reconstruction filters apply to grid, jitter and random only");
  }
}

FilteredSupersampling::FilteredSupersampling(const AntialiasingSettings& settings,
                                             ReconstructionFilter filter)
    : settings_(settings), filter_(filter) {
  if (settings.samplesPerAxis < 1) throw std::invalid_argument("supersampling needs at least 1 sample");
  std::vector<std::pair<double, double>> probe;
  pixelSamplePositions(settings, 0, 0, probe);  // rejects other methods
}

void FilteredSupersampling::renderTile(const Tile& tile, const SampleTracer& trace,
                                       Image& image) const {
  // A sample of pixel p lies in [p, p + 1): it can reach pixels up to this many away.
  const int margin = std::max(0, static_cast<int>(std::ceil(filter_.radius - 0.5)));
  const int x0 = std::max(0, tile.x0 - margin), x1 = std::min(image.width, tile.x1 + margin);
  const int y0 = std::max(0, tile.y0 - margin), y1 = std::min(image.height, tile.y1 + margin);
  const int tileWidth = tile.x1 - tile.x0;
  std::vector<Color> sums(static_cast<size_t>(tileWidth) * (tile.y1 - tile.y0), Color(0.0));
  std::vector<double> weights(sums.size(), 0.0);
  std::vector<std::pair<double, double>> positions;
  for (int py = y0; py < y1; ++py) {
    for (int px = x0; px < x1; ++px) {
      pixelSamplePositions(settings_, px, py, positions);
      for (const auto& [sx, sy] : positions) {
        const int qx0 = std::max(tile.x0, static_cast<int>(std::floor(sx - filter_.radius - 0.5)));
        const int qx1 = std::min(tile.x1 - 1, static_cast<int>(std::ceil(sx + filter_.radius - 0.5)));
        const int qy0 = std::max(tile.y0, static_cast<int>(std::floor(sy - filter_.radius - 0.5)));
        const int qy1 = std::min(tile.y1 - 1, static_cast<int>(std::ceil(sy + filter_.radius - 0.5)));
        if (qx0 > qx1 || qy0 > qy1) continue;
        Color colour(0.0);
        bool traced = false;
        for (int qy = qy0; qy <= qy1; ++qy) {
          for (int qx = qx0; qx <= qx1; ++qx) {
            const double w = filter_.weight(sx - (qx + 0.5), sy - (qy + 0.5));
            if (w == 0.0) continue;
            if (!traced) {
              colour = trace(sx, sy);
              traced = true;
            }
            const size_t i = static_cast<size_t>(qy - tile.y0) * tileWidth + (qx - tile.x0);
            sums[i] += w * colour;
            weights[i] += w;
          }
        }
      }
    }
  }
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) {
      const size_t i = static_cast<size_t>(y - tile.y0) * tileWidth + (x - tile.x0);
      // Mitchell's negative lobes could cancel in principle; a pixel always has its own
      // samples near its centre, so the sum is positive in practice.
      image.at(x, y) = weights[i] != 0.0 ? sums[i] / weights[i] : Color(0.0);
    }
  }
}

}  // namespace hillray
