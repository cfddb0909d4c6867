#include "render/antialiasing/reconstruction_filter.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace hillray {
namespace {

// One axis of each filter, for |x| <= radius.
double box(double, double) { return 1.0; }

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

constexpr FilterKindInfo kinds[] = {
    {FilterKind::box, "box", 0.5, box},
    {FilterKind::tent, "tent", 1.0, tent},
    {FilterKind::gaussian, "gaussian", 1.5, gaussian},
    {FilterKind::mitchell, "mitchell", 2.0, mitchell},
};

constexpr bool rowsInKindOrder() {
  for (size_t i = 0; i < std::size(kinds); ++i) {
    if (size_t(kinds[i].kind) != i || kinds[i].name.empty() || kinds[i].axisWeight == nullptr ||
        !(kinds[i].defaultRadius > 0.0 && kinds[i].defaultRadius <= maxFilterRadius)) {
      return false;
    }
  }
  return true;
}
static_assert(std::size(kinds) == size_t(FilterKind::count), "every FilterKind needs its row");
static_assert(rowsInKindOrder(), "filter rows are in FilterKind order, complete");

}  // namespace

std::span<const FilterKindInfo> filterKinds() { return kinds; }

const FilterKindInfo& filterKindInfo(FilterKind kind) { return kinds[size_t(kind)]; }

ReconstructionFilter defaultFilter(FilterKind kind) { return {kind, filterKindInfo(kind).defaultRadius}; }

double ReconstructionFilter::weight(double dx, double dy) const {
  if (std::abs(dx) > radius || std::abs(dy) > radius) return 0.0;
  const auto axis = filterKindInfo(kind).axisWeight;
  return axis(dx, radius) * axis(dy, radius);
}

ReconstructionFilter parseReconstructionFilter(const std::string& text) {
  const size_t colon = text.find(':');
  const std::string name = text.substr(0, colon);
  const auto row = std::find_if(std::begin(kinds), std::end(kinds),
                                [&](const FilterKindInfo& info) { return info.name == name; });
  if (row == std::end(kinds)) {
    std::string known;
    for (const FilterKindInfo& info : kinds) known += (known.empty() ? "" : ", ") + std::string(info.name);
    throw std::invalid_argument("unknown filter '" + text + "' (known: " + known +
                                ", each with an optional :RADIUS)");
  }
  ReconstructionFilter filter = defaultFilter(row->kind);
  if (colon != std::string::npos) {
    const std::string radius = text.substr(colon + 1);
    size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(radius, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != radius.size() || !(value > 0.0) || value > maxFilterRadius) {
      std::ostringstream message;
      message << "filter radius in '" << text << "' must be a number in (0, " << maxFilterRadius
              << "] pixels";
      throw std::invalid_argument(message.str());
    }
    filter.radius = value;
  }
  return filter;
}

std::string filterText(const ReconstructionFilter& filter) {
  const FilterKindInfo& info = filterKindInfo(filter.kind);
  std::string text(info.name);
  if (filter.radius != info.defaultRadius) {
    char digits[32];
    // The shortest digits that read back as the same double.
    const auto end = std::to_chars(std::begin(digits), std::end(digits), filter.radius).ptr;
    text += ":" + std::string(digits, end);
  }
  return text;
}

}  // namespace hillray
