#pragma once
// How `hillray accuracy` writes a number in its tables and notes: fixed-point with `precision`
// decimals, "inf" for an infinite PSNR.

#include <cmath>
#include <cstdio>
#include <string>

namespace hillray::cli::accuracy {

inline std::string number(double value, int precision) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", precision, value);
  return buffer;
}

}  // namespace hillray::cli::accuracy
