#pragma once
// POV-Ray's command-line options for the antialiasing hillray renders with, where POV-Ray has
// the same method: none is -A; pov1 and pov2 are +AM1 and +AM2 with +A<threshold>,
// +R<depth> and -J (no jitter), which hillray's pov1 and pov2 match sample for sample
// (render/antialiasing/pov_method1.hpp, pov_method2.hpp). grid, jitter, random and adaptive
// have no POV-Ray twin.

#include "render/antialiasing/antialiasing.hpp"

#include <optional>
#include <string>
#include <vector>

namespace hillray {

// The options to append to renderWithPovray's (povray_runner.hpp), or nothing for a method
// POV-Ray does not have.
std::optional<std::vector<std::string>> povrayAntialiasingOptions(const AntialiasingSettings& settings);

}  // namespace hillray
