// The fixed-point design of the paper's datapath (brdf_paper_coef and brdf_horner_core):
// quantised constants and every internal width, derived from the formats and from the constants'
// worst cases. rtl/common/brdf_pkg.sv is generated from these (`brdfsim gen`), and the golden
// model's intermediates are checked against them (tests/model/test_golden.cpp, [widths];
// measured ranges in tests/model/analysis/test_border_report.cpp).
#pragma once

#include <cstdint>

#include "fixed.hpp"
#include "formats.hpp"
#include "horner.hpp"
#include "paper_fit.hpp"

namespace brdf::spec {

// Quantised fit constants, Q.kCoefFrac.
constexpr std::int64_t kA1 = quantise(kPaperA.slope, kCoefFrac);
constexpr std::int64_t kA0 = quantise(kPaperA.intercept, kCoefFrac);
constexpr std::int64_t kBSlope[kBIntervals] = {
    quantise(kPaperB[0].slope, kCoefFrac), quantise(kPaperB[1].slope, kCoefFrac),
    quantise(kPaperB[2].slope, kCoefFrac), quantise(kPaperB[3].slope, kCoefFrac)};
constexpr std::int64_t kBIcpt[kBIntervals] = {
    quantise(kPaperB[0].intercept, kCoefFrac), quantise(kPaperB[1].intercept, kCoefFrac),
    quantise(kPaperB[2].intercept, kCoefFrac), quantise(kPaperB[3].intercept, kCoefFrac)};
constexpr std::int64_t kC = quantise(kPaperC, kCoefFrac);

/// The coefficients brdf_paper_coef computes for a clamped n (1..1000), all Q.kCoefFrac:
/// A = A1 n + A0, B = slope_i n + icpt_i on n's B(n) interval i, and C.
struct PaperCoef {
  int interval;
  std::int64_t a, b, c;
  /// The same parabola in real numbers: exact, every code fits a double's mantissa.
  constexpr Quadratic real() const {
    const double one = static_cast<double>(pow2(kCoefFrac));
    return {static_cast<double>(a) / one, static_cast<double>(b) / one,
            static_cast<double>(c) / one};
  }
};
constexpr PaperCoef paper_coef(int n) {
  const int i = b_interval(n);
  return {i, kA1 * n + kA0, kBSlope[i] * n + kBIcpt[i], kC};
}

constexpr std::int64_t abs64(std::int64_t v) { return v < 0 ? -v : v; }
constexpr std::int64_t max64(std::int64_t a, std::int64_t b) { return a > b ? a : b; }

// Worst-case magnitudes, each a bound that holds for every legal (clamped) n and psi.
/// psi never exceeds pi/2 (the table's last point) : Q1.17 code bound.
constexpr std::int64_t kPsiMax = quantise(1.5707963267948966, kPsi.frac) + 1;
constexpr std::int64_t kAMax = abs64(kA1) * kNMax + abs64(kA0);
constexpr std::int64_t b_max() {
  std::int64_t m = 0;
  for (int i = 0; i < kBIntervals; ++i) m = max64(m, abs64(kBSlope[i]) * kNMax + abs64(kBIcpt[i]));
  return m;
}
constexpr std::int64_t kBMax = b_max();
/// The Horner intermediates' bounds, from the ones above (model/horner.hpp).
constexpr HornerSteps kHornerMax = horner_bound(kAMax, kBMax, abs64(kC), kPsiMax);
/// s1 = A*psi + B*2^psi.frac, at Q.kS1Frac.
constexpr std::int64_t kS1Max = kHornerMax.s1;
/// h1 = round(s1) at Q.kH1Frac.
constexpr std::int64_t kH1Max = kHornerMax.h1;
/// s2 = h1*psi + C*2^(kS2Frac-kCoefFrac), at Q.kS2Frac.
constexpr std::int64_t kS2Max = kHornerMax.s2;
/// f = round(s2) at the output's fraction, before clamping to [0, 1.0].
constexpr std::int64_t kFMax = kHornerMax.f;

constexpr int kAWidth = bits_signed(kAMax);
constexpr int kBWidth = bits_signed(kBMax);
constexpr int kCWidth = bits_signed(abs64(kC));
constexpr int kS1Width = bits_signed(kS1Max);
constexpr int kH1Width = bits_signed(kH1Max);
constexpr int kS2Width = bits_signed(kS2Max);
constexpr int kFWidth = bits_signed(kFMax);
static_assert(kS2Width <= 63, "intermediates must fit int64 in the golden model");
static_assert(kPsi.width == bits_unsigned(kPsiMax), "psi format must hold pi/2 exactly");

}  // namespace brdf::spec
