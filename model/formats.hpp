// Fixed-point formats of the brdfsim unit: the single source of truth.
//
// Every width, fraction length and legal range used by the golden model, the RTL package
// generator (rtl/common/brdf_pkg.sv is written from this file by model/gen/rtl_pkg.cpp), the
// reports and the CLI comes from here.
// Derived widths are computed from integer bounds so that changing a fraction length changes
// every width that depends on it.
#pragma once

#include <cstdint>

namespace brdf {

/// A two's-complement or unsigned fixed-point format: `width` bits, `frac` of them fractional.
struct FixedFormat {
  int width;
  int frac;
  bool is_signed;
};

/// Bits needed for an unsigned value 0..max_code.
constexpr int bits_unsigned(std::int64_t max_code) {
  int b = 1;
  while (b < 62 && (std::int64_t{1} << b) <= max_code) ++b;
  return b;
}
/// Bits needed for a two's-complement value in [-max_mag, max_mag].
constexpr int bits_signed(std::int64_t max_mag) { return bits_unsigned(max_mag) + 1; }

constexpr std::int64_t pow2(int e) { return std::int64_t{1} << e; }

// ---- Ports -------------------------------------------------------------------------------
/// cos psi: Q1.14 two's complement, so that 1.0 (16384) is exact; codes above 1.0 saturate.
constexpr FixedFormat kCos{16, 14, true};
/// Specular exponent: 10-bit unsigned, legal 1..1000; 0 and 1001..1023 are clamped and flagged.
constexpr int kNWidth = 10;
constexpr int kNMin = 1;
constexpr int kNMax = 1000;
/// Output: Q1.15 unsigned, so that 1.0 (32768) is exact; the unit never exceeds it.
constexpr FixedFormat kOut{16, 15, false};
constexpr int kFlagWidth = 2;
constexpr unsigned kFlagNRange = 1u << 0;   ///< n was 0 or above 1000 and was clamped
constexpr unsigned kFlagCosHigh = 1u << 1;  ///< cos code above 1.0, saturated to 1.0

constexpr std::int32_t kCosOne = static_cast<std::int32_t>(pow2(kCos.frac));
constexpr std::int32_t kCosMinCode = -static_cast<std::int32_t>(pow2(kCos.width - 1));
constexpr std::int32_t kCosMaxCode = static_cast<std::int32_t>(pow2(kCos.width - 1)) - 1;
constexpr std::uint32_t kOutOne = static_cast<std::uint32_t>(pow2(kOut.frac));
constexpr std::uint32_t kNCodes = 1u << kNWidth;

// ---- Angle front end (brdf_acos) ----------------------------------------------------------
// u = 1 - cos in Q0.CosFrac, 0 <= u < 1 for 0 < cos <= 1. psi = acos(1 - u) is interpolated
// linearly on segments that halve with each octave of u (a leading-zero count picks the octave),
// which follows acos's sqrt-like singularity at u = 0 with a constant relative error.
constexpr int kUWidth = kCos.frac;                         ///< u code width (Q0.14)
constexpr int kAcosSegBits = 5;                            ///< 32 segments per octave of u
constexpr int kAcosOctaves = kUWidth;                      ///< octaves 0..13 (leading one at bit e)
constexpr int kAcosFracBits = kUWidth - 1 - kAcosSegBits;  ///< interpolation fraction bits
constexpr int kAcosEntries = kAcosOctaves << kAcosSegBits;
constexpr int kAcosGuard = 3;  ///< extra table bits below the psi LSB
/// psi: Q1.17 unsigned (0 <= psi <= pi/2). 17 fraction bits keep psi's rounding below
/// 1e-4 of output error at n = 1000, where |df/dpsi| reaches about 24 (error budget, README).
constexpr FixedFormat kPsi{18, 17, false};
constexpr int kAcosBaseFrac = kPsi.frac + kAcosGuard;  ///< table entries' fraction bits

// ---- Coefficients (brdf_horner_core) ----------------------------------------------------
/// Fraction bits of the A(n) and B(n) fit constants and of A and B themselves.
constexpr int kCoefFrac = 16;
/// Fraction bits of the Horner intermediate h1 = A*psi + B.
constexpr int kH1Frac = 20;
/// Fraction bits of the full-precision products and sums before the final rounding.
constexpr int kS1Frac = kCoefFrac + kPsi.frac;  // A*psi
constexpr int kS2Frac = kH1Frac + kPsi.frac;    // h1*psi

/// Number of B(n) intervals of the paper's fit, and their lower bounds (first is kNMin).
constexpr int kBIntervals = 4;
constexpr int kBIntervalLo[kBIntervals] = {1, 32, 64, 256};

// ---- Pipeline ------------------------------------------------------------------------------
/// Register stages of brdf_acos (ROM lookup, interpolation) and of brdf_horner_core after it
/// (coefficients, h1 = A*psi + B, f = h1*psi + C with clamp). brdf_unit and its shell add no
/// stage of their own, so a transfer the paper's unit accepts in cycle c leaves in cycle
/// c + kLatencyCycles when out_ready_i is held.
constexpr int kAcosStages = 2;
constexpr int kCoreStages = 3;
constexpr int kLatencyCycles = kAcosStages + kCoreStages;

}  // namespace brdf
