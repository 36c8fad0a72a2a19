// brdf_acos in C++: cos psi (Q1.14) to psi (Q1.17) by octave-segmented linear interpolation.
//
// u = 1 - cos (Q0.14). A leading-one detector gives the octave e of u (2^e <= u_code < 2^(e+1));
// u is normalised so its leading one sits at bit 13; the next kAcosSegBits bits pick one of 32
// segments of the octave and the remaining kAcosFracBits bits interpolate linearly between the
// segment's endpoints: psi = round((E[k] * 2^F + D[k] * frac) / 2^(F + guard)).
// Because segments shrink with u, the error stays a near-constant fraction of psi even at the
// sqrt(2u) singularity near cos = 1. Hardware: a 14-bit leading-zero count, a 14-bit left
// shifter, a 448-entry ROM (base and difference), one small multiplier (D x frac) and an adder.
#pragma once

#include <array>
#include <cstdint>

#include "formats.hpp"

namespace brdf {

struct AcosEntry {
  std::int64_t base;  ///< psi at the segment start, Q1.(17+guard)
  std::int64_t diff;  ///< psi at the next segment start minus base, same format
};

using AcosTable = std::array<AcosEntry, kAcosEntries>;

/// The ROM contents, generated from double-precision acos (correctly rounded in glibc).
const AcosTable& acos_table();

/// Width of the ROM's base and diff fields, derived from the table.
int acos_base_width();
int acos_diff_width();

/// psi code (Q1.17) for u code (Q0.14, 0 <= u < 2^14). u = 0 (cos = 1.0) gives psi = 0.
std::int64_t acos_psi_code(std::uint32_t u_code);

/// u = 1 - t (Q0.14) of a saturated cos t (Q1.14, at most 1.0), cut to u's 14 bits as the
/// RTL cuts it: exact for t in 1..16384; for t <= 0 it wraps, and the shell discards the output.
constexpr std::uint32_t u_of_cos(std::int32_t t) {
  return static_cast<std::uint32_t>(kCosOne - t) & ((1u << kUWidth) - 1);
}
/// psi code (Q1.17) of a saturated cos t (Q1.14): the front end of every arccos architecture.
inline std::int64_t psi_of_cos(std::int32_t t) { return acos_psi_code(u_of_cos(t)); }

/// The same decomposition the RTL uses, for waveforms and tests.
struct AcosSteps {
  int octave;
  int segment;
  std::uint32_t frac;
  int index;
};
AcosSteps acos_steps(std::uint32_t u_code);

}  // namespace brdf
