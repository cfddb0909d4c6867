#include "render/antialiasing/adaptive.hpp"

#include "render/antialiasing/pov_metric.hpp"
#include "render/sample_hash.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace hillray {
namespace {

// Samples are added this many at a time; the error is first judged once an edge pixel has
// minimumEdgeSamples (with fewer, a sample variance says little, and a few samples that
// happen to agree would stop a pixel the edge crosses).
constexpr int roundSize = 4;
constexpr int minimumEdgeSamples = 9;
// A pixel is done when the standard error of its mean is below this share of the threshold:
// the threshold is the size of a step worth supersampling, and a quarter of it is well under
// what shows.
constexpr double targetErrorShareOfThreshold = 0.25;

// The R2 sequence's generator: 1/g and 1/g^2 with g the plastic number, the real root of
// x^3 = x + 1 (Roberts, "The unreasonable effectiveness of quasirandom sequences", 2018).
constexpr double plasticNumber = 1.32471795724474602596;
constexpr double r2StepX = 1.0 / plasticNumber;
constexpr double r2StepY = 1.0 / (plasticNumber * plasticNumber);

double fractionalPart(double v) { return v - std::floor(v); }

}  // namespace

AdaptiveSampling::AdaptiveSampling(double threshold, int maxSamples, std::uint64_t seed)
    : threshold_(threshold), maxSamples_(maxSamples), seed_(seed) {
  if (!(threshold > 0.0)) throw std::invalid_argument("adaptive antialiasing needs a threshold above 0");
  if (maxSamples < 1) throw std::invalid_argument("adaptive antialiasing needs at least 1 sample");
}

void AdaptiveSampling::renderTile(const Tile& tile, const SampleTracer& trace, Image& image) const {
  // Centres of the tile and a one-pixel margin (clipped to the image).
  const int mx0 = std::max(tile.x0 - 1, 0), my0 = std::max(tile.y0 - 1, 0);
  const int mx1 = std::min(tile.x1 + 1, image.width), my1 = std::min(tile.y1 + 1, image.height);
  const int stride = mx1 - mx0;
  std::vector<Color> encodedCentre(static_cast<size_t>(stride) * (my1 - my0));
  std::vector<Color> centre(encodedCentre.size());
  for (int y = my0; y < my1; ++y) {
    for (int x = mx0; x < mx1; ++x) {
      const size_t i = static_cast<size_t>(y - my0) * stride + (x - mx0);
      centre[i] = trace(x + 0.5, y + 0.5);
      encodedCentre[i] = pov_aa::encodeForThreshold(centre[i]);
    }
  }
  const double targetError = targetErrorShareOfThreshold * threshold_;

  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) {
      const size_t i = static_cast<size_t>(y - my0) * stride + (x - mx0);
      bool edge = false;
      for (int dy = -1; dy <= 1 && !edge; ++dy) {
        for (int dx = -1; dx <= 1 && !edge; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if ((dx == 0 && dy == 0) || nx < mx0 || nx >= mx1 || ny < my0 || ny >= my1) continue;
          const size_t j = static_cast<size_t>(ny - my0) * stride + (nx - mx0);
          edge = pov_aa::encodedDistance(encodedCentre[i], encodedCentre[j]) >= threshold_;
        }
      }
      if (!edge || maxSamples_ == 1) {
        image.at(x, y) = centre[i];
        continue;
      }
      // The centre counts as the first sample; the R2 points follow, shifted per pixel.
      const double shiftX = sampleUniform(seed_, x, y, 0, 0);
      const double shiftY = sampleUniform(seed_, x, y, 0, 1);
      Color sum = centre[i];
      Color encodedSum = encodedCentre[i];
      Color encodedSquares = encodedCentre[i] * encodedCentre[i];
      int count = 1;
      while (count < maxSamples_) {
        const int roundEnd = std::min(count + roundSize, maxSamples_);
        for (; count < roundEnd; ++count) {
          const double u = fractionalPart(shiftX + count * r2StepX);
          const double v = fractionalPart(shiftY + count * r2StepY);
          const Color c = trace(x + u, y + v);
          const Color e = pov_aa::encodeForThreshold(c);
          sum += c;
          encodedSum += e;
          encodedSquares += e * e;
        }
        // Standard error of the mean, summed over the channels as the metric sums them.
        const Color mean = encodedSum / double(count);
        const Color variance = glm::max(encodedSquares / double(count) - mean * mean, Color(0.0)) *
                               (double(count) / double(count - 1));
        const double standardError = (std::sqrt(variance.r) + std::sqrt(variance.g) +
                                      std::sqrt(variance.b)) / std::sqrt(double(count));
        if (count >= minimumEdgeSamples && standardError < targetError) break;
      }
      image.at(x, y) = sum / double(count);
    }
  }
}

}  // namespace hillray
