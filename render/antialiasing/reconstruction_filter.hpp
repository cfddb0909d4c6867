#pragma once
// Reconstruction filters (--filter): the weight a supersampling method gives a sample by its
// offset from a pixel's centre (supersampling.hpp). A closed family: FilterKind, one row each in
// the table of reconstruction_filter.cpp (a missing row is a build error).

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace hillray {

enum class FilterKind : std::uint8_t {
  box,
  tent,
  gaussian,
  mitchell,
  count  // not a filter: the number of them
};

struct ReconstructionFilter {
  FilterKind kind = FilterKind::box;
  double radius = 0.5;  // in pixels; the support is [-radius, radius]^2
  // The separable weight w(dx) * w(dy) of a sample at offset (dx, dy) from the pixel centre.
  double weight(double dx, double dy) const;
  // True for the default box of radius 1/2 (each pixel averages its own samples).
  bool isPixelBox() const { return kind == FilterKind::box && radius == 0.5; }
  friend bool operator==(const ReconstructionFilter&, const ReconstructionFilter&) = default;
};

// A filter kind's row: its name as --filter spells it, its radius when none is given, and its
// one-axis weight w(x) for |x| <= radius.
struct FilterKindInfo {
  FilterKind kind;
  std::string_view name;
  double defaultRadius;
  double (*axisWeight)(double x, double radius);
};

// Every filter kind, in FilterKind order (the order help text lists them).
std::span<const FilterKindInfo> filterKinds();
const FilterKindInfo& filterKindInfo(FilterKind kind);

// The filter of that kind at its default radius.
ReconstructionFilter defaultFilter(FilterKind kind);

// The largest radius --filter accepts, in pixels: a tile traces a margin of this many pixels.
inline constexpr double maxFilterRadius = 16.0;

// "box", "tent", "gaussian" or "mitchell" (filterKinds()), optionally ":RADIUS" (a number in
// (0, maxFilterRadius]). Throws std::invalid_argument naming the known filters otherwise.
ReconstructionFilter parseReconstructionFilter(const std::string& text);

// The text parseReconstructionFilter reads back as `filter`: the kind's name, with ":RADIUS"
// only when the radius is not the kind's default ("tent", "mitchell:1.25").
std::string filterText(const ReconstructionFilter& filter);

}  // namespace hillray
