#pragma once
// Real roots of a polynomial of degree at most 4 within a closed interval, for the torus.
//
// Method: isolation by derivatives, then safeguarded Newton (C. Yuksel, "High-Performance
// Polynomial Root Finding for Graphics", HPG 2022). Between consecutive real roots of p' the
// polynomial p is monotone, so each such piece holds at most one root, bracketed by a sign
// change; the roots of p' come the same way from p'', down to a linear polynomial. Each
// bracketed root is polished by Newton steps kept inside the bracket (bisection when a step
// would leave it or stops halving), to the double next to the sign change of p as evaluated.
//
// Why not Ferrari's or Descartes' closed forms: they pass through a resolvent cubic and
// square roots whose cancellation loses most digits exactly where a ray grazes the torus
// (near double roots) and for far origins; their errors are hard to bound. Here the only
// errors are those of evaluating p by Horner's rule: a simple root is found to within that
// error divided by |p'|, which is as well as the coefficients determine it. A double root
// (a ray exactly tangent) shows no sign change unless p rounds to 0 there, and may be
// missed (or, with QuarticRoots::crossings, is never reported); two roots closer than about sqrt(epsilon) of the interval are resolved or missed
// together, as the rounding of the coefficients decides.

#include <array>

namespace hillray {

// p(x) = c[0] + c[1] x + c[2] x^2 + c[3] x^3 + c[4] x^4, lowest degree first. Leading zero
// coefficients lower the degree.
using QuarticCoefficients = std::array<double, 5>;

double evaluateQuartic(const QuarticCoefficients& c, double x);

// Which roots solveQuartic reports: all, or only those where p changes sign (as evaluated): a
// double root where p, evaluated, is 0 at a root of p' and has one sign on both sides is a
// curve touching zero without crossing it (a ray tangent to the torus: no hit, as POV-Ray).
enum class QuarticRoots { all, crossings };

// The real roots of p in [lo, hi], ascending, each once; returns their number (at most 4).
// A polynomial that is identically zero has none.
int solveQuartic(const QuarticCoefficients& c, double lo, double hi, std::array<double, 4>& roots,
                 QuarticRoots which = QuarticRoots::all);

}  // namespace hillray
