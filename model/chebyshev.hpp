// The paper's eq. 3.5: a 3-term Chebyshev expansion of cos^n(x) on [0, b], turned into the
// parabola A x^2 + B x + C, and the search for b(n), the largest b whose parabola stays within a
// target relative error of cos^n over [0, b].
#pragma once

#include "paper_fit.hpp"

namespace brdf {

/// cos^n(x) for x in [0, pi/2]: exp(n * log1p(-2 sin^2(x/2))) below pi/4, so that 1 - cos x
/// does not cancel and the result stays accurate for small x and large n (pow(cos x, n) loses
/// about n * 1e-16 relative there); pow(cos x, n) above pi/4, where cos x is well conditioned.
double cos_pow(double x, double n);

/// Eq. 3.5 exactly as the paper writes it (a = 0): c(j), then A, B, C from Tm and Tp.
struct ChebTerms {
  double c0, c1, c2;
};
ChebTerms cheb_terms(double n, double b);
Quadratic cheb_eq35(double n, double b);

/// The same parabola by a better-conditioned route: Newton interpolation at the three
/// Chebyshev nodes in the normalised variable s = x / b (all quantities O(1)), then rescaled.
Quadratic cheb_stable(double n, double b);

/// Maximum of |q(x) - cos^n(x)| / cos^n(x) over `grid` evenly spaced points of [0, b].
double max_rel_error(const Quadratic& q, double n, double b, int grid = 20001);

struct BSolve {
  double b;
  int evaluations;  ///< how many error evaluations the search needed
};

/// Largest b in (0, pi/2] with max_rel_error(cheb_stable(n, b), n, b) <= target, by a
/// bracketed bisection followed by Illinois regula falsi. Deterministic: the same inputs give
/// the same bits on every run and thread.
BSolve solve_b(double n, double target = 0.02, int grid = 20001);

}  // namespace brdf
