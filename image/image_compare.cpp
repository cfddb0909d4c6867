#include "image/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace hillray {
namespace {

constexpr double kMaxValue = 255.0;

std::string describe(const Image8& image) {
  return std::to_string(image.width) + "x" + std::to_string(image.height) + "x" +
         std::to_string(image.channels);
}

}  // namespace

ImageDifference compareImages(const Image8& a, const Image8& b) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
    throw std::invalid_argument("cannot compare images of different sizes: " + describe(a) +
                                " and " + describe(b));
  }
  if (a.values.size() != b.values.size()) {
    throw std::invalid_argument("cannot compare images holding different numbers of values");
  }

  ImageDifference result;
  result.differenceImage.width = a.width;
  result.differenceImage.height = a.height;
  result.differenceImage.channels = a.channels;
  result.differenceImage.values.resize(a.values.size());

  double sumOfSquares = 0.0;
  for (size_t i = 0; i < a.values.size(); ++i) {
    const int difference = std::abs(int(a.values[i]) - int(b.values[i]));
    if (difference == 0) ++result.equalValues;
    result.maxDifference = std::max(result.maxDifference, difference);
    sumOfSquares += double(difference) * difference;
    result.differenceImage.values[i] =
        static_cast<std::uint8_t>(std::min(difference * kDifferenceAmplification, 255));
  }

  result.values = static_cast<long long>(a.values.size());
  if (result.values == 0) {
    result.exactMatchPercent = 100.0;
    result.psnr = std::numeric_limits<double>::infinity();
    return result;
  }
  result.exactMatchPercent = 100.0 * double(result.equalValues) / double(result.values);
  result.rmse = std::sqrt(sumOfSquares / double(result.values));
  result.psnr = result.rmse == 0.0 ? std::numeric_limits<double>::infinity()
                                   : 20.0 * std::log10(kMaxValue / result.rmse);
  return result;
}

}  // namespace hillray
