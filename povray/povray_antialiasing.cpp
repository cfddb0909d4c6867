#include "povray/povray_antialiasing.hpp"

#include <charconv>

namespace hillray {

std::optional<std::vector<std::string>> povrayAntialiasingOptions(const AntialiasingSettings& settings) {
  switch (settings.method) {
    case AntialiasingMethod::none: return std::vector<std::string>{"-A"};
    case AntialiasingMethod::pov1:
    case AntialiasingMethod::pov2: {
      // The threshold in the shortest form that reads back as the same double.
      char threshold[32];
      const auto written = std::to_chars(threshold, threshold + sizeof threshold, thresholdOf(settings));
      return std::vector<std::string>{
          "+A" + std::string(threshold, written.ptr),
          settings.method == AntialiasingMethod::pov1 ? "+AM1" : "+AM2",
          "+R" + std::to_string(settings.depth), "-J"};
    }
    case AntialiasingMethod::grid:
    case AntialiasingMethod::jitter:
    case AntialiasingMethod::random:
    case AntialiasingMethod::adaptive:
    case AntialiasingMethod::count: break;
  }
  return std::nullopt;
}

}  // namespace hillray
