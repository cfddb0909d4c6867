#pragma once
// The exact sign of a sum of products of doubles, sum_i a_i b_i, with no rounding at all:
// each product is split into its rounded value and its exact error (a fused multiply-add gives
// the error), and the terms are summed into a floating-point expansion, a list of doubles
// whose exact sum is the exact sum of the terms (Knuth's two-sum; the expansion arithmetic of
// Priest and Shewchuk). The sign of the expansion is that of its largest component.
//
// Exact as long as no product overflows and no product's error underflows: for coordinates
// that are single-precision floats (mesh and point-file data) both hold always (a product of
// two floats lies between 2^-298 and 2^256; its error is 2^-53 of it). The 2-D orientation
// tests of an extruded strip (render/shapes/extrusion.cpp) rest on it: a point on a line, or
// two edges that touch, is decided exactly, never by a tolerance.

#include <array>
#include <cmath>
#include <cstddef>

namespace hillray::exact {

// The exact sum a + b as the rounded sum and its error (Knuth's two-sum: six operations, for
// any order of magnitudes).
inline void twoSum(double a, double b, double& sum, double& error) {
  sum = a + b;
  const double bVirtual = sum - a;
  const double aVirtual = sum - bVirtual;
  error = (a - aVirtual) + (b - bVirtual);
}

// The sign (-1, 0, +1) of sum_i factors[i][0] * factors[i][1], exactly.
template <std::size_t Count>
int signOfSumOfProducts(const std::array<std::array<double, 2>, Count>& factors) {
  // Components in increasing order of magnitude, non-overlapping (each a + b of two-sum
  // leaves a sum and an error below its last bit): adding a term runs it up the list.
  std::array<double, 2 * Count> expansion{};
  std::size_t length = 0;
  const auto add = [&](double term) {
    double carry = term;
    for (std::size_t i = 0; i < length; ++i) twoSum(carry, expansion[i], carry, expansion[i]);
    expansion[length++] = carry;
  };
  for (const auto& [a, b] : factors) {
    const double product = a * b;
    add(product);
    add(std::fma(a, b, -product));  // exactly a b - product
  }
  for (std::size_t i = length; i-- > 0;) {
    if (expansion[i] > 0.0) return 1;
    if (expansion[i] < 0.0) return -1;
  }
  return 0;
}

}  // namespace hillray::exact
