// The paper's fits of the Chebyshev coefficients over n (Romanyuk et al. 2022):
// A(n) linear, B(n) linear on four n-intervals, C = 1.
#pragma once

#include "formats.hpp"

namespace brdf {

struct LinearFit {
  double slope;
  double intercept;
  constexpr double at(double n) const { return slope * n + intercept; }
};

constexpr LinearFit kPaperA{-0.272, -0.16};
constexpr LinearFit kPaperB[kBIntervals] = {
    {-0.018, -0.158}, {-0.010, -0.380}, {-0.005, -0.700}, {-0.003, -1.200}};
constexpr double kPaperC = 1.0;

/// Index of the B(n) interval holding n (n already clamped to [kNMin, kNMax]).
constexpr int b_interval(int n) {
  int i = 0;
  while (i + 1 < kBIntervals && n >= kBIntervalLo[i + 1]) ++i;
  return i;
}

struct Quadratic {
  double A, B, C;
  constexpr double at(double x) const { return (A * x + B) * x + C; }
};

/// The paper's coefficients in double precision, for a legal n.
constexpr Quadratic paper_coeffs(int n) {
  return {kPaperA.at(n), kPaperB[b_interval(n)].at(n), kPaperC};
}

}  // namespace brdf
