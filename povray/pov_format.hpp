#pragma once
// Numbers and vectors as POV-Ray SDL text, printed so that POV-Ray parses back exactly the
// double hillray holds (shortest round-trip form).

#include "render/geometry.hpp"

#include <string>

namespace hillray::pov {

// The shortest decimal form that reads back as the same double ("0.1", "1e-07", "-2").
// Throws std::invalid_argument for NaN and infinities, which POV-Ray SDL cannot express.
std::string number(double value);

// "<x, y, z>"
std::string vector(const glm::dvec3& value);

}  // namespace hillray::pov
