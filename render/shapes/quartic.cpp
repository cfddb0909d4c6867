#include "render/shapes/quartic.hpp"

#include <cmath>

namespace hillray {
namespace {

// Newton roughly doubles the correct digits per step and bisection adds one bit; a bracket
// inside the torus' search interval reaches adjacent doubles in well under 128 steps of the
// mixture (bisection alone needs at most about 64 within one binade, plus one per binade
// crossed towards 0).
constexpr int maxPolishSteps = 128;

// Horner's rule for p and p' together.
void evaluate(const double* c, int degree, double x, double& p, double& dp) {
  p = c[degree];
  dp = 0.0;
  for (int i = degree - 1; i >= 0; --i) {
    dp = dp * x + p;
    p = p * x + c[i];
  }
}

double value(const double* c, int degree, double x) {
  double p = c[degree];
  for (int i = degree - 1; i >= 0; --i) p = p * x + c[i];
  return p;
}

// The root of p in (a, b), where p is monotone and p(a), p(b) have opposite signs; `aNegative`
// says which.
double polish(const double* c, int degree, double a, double b, bool aNegative) {
  double x = 0.5 * (a + b);
  double previousStep = b - a;
  for (int step = 0; step < maxPolishSteps; ++step) {
    double p, dp;
    evaluate(c, degree, x, p, dp);
    if (p == 0.0) return x;
    if ((p < 0.0) == aNegative) a = x;
    else b = x;
    double next = 0.5 * (a + b);
    if (dp != 0.0 && std::abs(2.0 * p) <= std::abs(previousStep * dp)) {
      const double newton = x - p / dp;
      if (newton > a && newton < b) next = newton;
    }
    previousStep = next - x;
    // No double strictly between a and b is left to try, or Newton has converged.
    if (next == x || next <= a || next >= b) return x;
    x = next;
  }
  return x;
}

// The roots of the degree-`degree` polynomial c in [lo, hi], ascending; with `crossingsOnly`,
// not those where p, as evaluated, touches zero without changing sign.
int rootsIn(const double* c, int degree, double lo, double hi, double* roots, bool crossingsOnly) {
  while (degree > 0 && c[degree] == 0.0) --degree;
  if (degree == 0) return 0;
  if (degree == 1) {
    const double root = -c[0] / c[1];
    if (!(root >= lo && root <= hi)) return 0;
    roots[0] = root;
    return 1;
  }
  // Pieces of monotonicity: split [lo, hi] at the roots of p'.
  double derivative[4] = {};
  for (int i = 0; i < degree; ++i) derivative[i] = (i + 1) * c[i + 1];
  double breaks[5] = {};
  breaks[0] = lo;
  const int critical = rootsIn(derivative, degree - 1, lo, hi, breaks + 1, false);
  breaks[critical + 1] = hi;

  int count = 0;
  double pa = value(c, degree, lo);
  if (pa == 0.0) roots[count++] = lo;
  for (int piece = 0; piece <= critical; ++piece) {
    const double a = breaks[piece];
    const double b = breaks[piece + 1];
    const double pb = value(c, degree, b);
    if (pb == 0.0) {
      // A zero at a root of p' (not at hi): p is monotone on this piece and the next, so it
      // crosses zero there exactly when its values at their far ends differ in sign.
      bool touches = false;
      if (crossingsOnly && piece < critical && pa != 0.0) {
        const double after = value(c, degree, breaks[piece + 2]);
        touches = after != 0.0 && (after < 0.0) == (pa < 0.0);
      }
      if (!touches && (count == 0 || roots[count - 1] != b)) roots[count++] = b;
    } else if (pa != 0.0 && (pa < 0.0) != (pb < 0.0)) {
      roots[count++] = polish(c, degree, a, b, pa < 0.0);
    }
    pa = pb;
  }
  return count;
}

}  // namespace

double evaluateQuartic(const QuarticCoefficients& c, double x) { return value(c.data(), 4, x); }

int solveQuartic(const QuarticCoefficients& c, double lo, double hi, std::array<double, 4>& roots,
                 QuarticRoots which) {
  if (!(lo <= hi)) return 0;
  return rootsIn(c.data(), 4, lo, hi, roots.data(), which == QuarticRoots::crossings);
}

}  // namespace hillray
