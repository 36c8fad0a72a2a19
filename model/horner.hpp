// The Horner datapath of brdf_horner_core (rtl/paper/), written once for the paper unit
// (brdf::eval) and for the per-n architectures on the same core (cheb-rom, minimax, segmented),
// which differ only in where A, B, C and x come from:
//   s1 = A x + B 2^17 (Q.33), h1 = round(s1, 13) (Q.20), s2 = h1 x + C 2^21 (Q.37),
//   f = round(s2, 22) (Q.15), spec = clamp(f, 0, 1.0)
// with x Q1.17 unsigned (psi, or segmented's tail variable) and A, B, C Q.16 signed.
// Inline because three translation units (golden.cpp, arch.cpp, arch_fit.cpp) call it once per
// vector of a sweep.
#pragma once

#include <cstdint>

#include "fixed.hpp"
#include "formats.hpp"

namespace brdf {

/// The datapath's intermediates, named as in the RTL.
struct HornerSteps {
  std::int64_t s1, h1, s2, f;
};

/// The spec code (Q1.15). steps, when given, receives every intermediate. past_vertex_rule:
/// minimax's rule, spec = 0 where 2 A x + B 2^17 >= 0 (the intermediates are still computed).
inline std::uint32_t horner_core(std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t x,
                                 bool past_vertex_rule, HornerSteps* steps = nullptr) {
  const std::int64_t ax = a * x;
  const std::int64_t b_aligned = b * pow2(kPsi.frac);
  HornerSteps h{};
  h.s1 = ax + b_aligned;
  h.h1 = round_shift(h.s1, kS1Frac - kH1Frac);
  h.s2 = h.h1 * x + c * pow2(kS2Frac - kCoefFrac);
  h.f = round_shift(h.s2, kS2Frac - kOut.frac);
  if (steps != nullptr) *steps = h;
  if (past_vertex_rule && 2 * ax + b_aligned >= 0) return 0;
  return static_cast<std::uint32_t>(clamp_i64(h.f, 0, kOutOne));
}

/// Bounds of |s1|, |h1|, |s2|, |f| for |A| <= a_mag, |B| <= b_mag, |C| <= c_mag and
/// 0 <= x <= x_max (a rounding adds at most one LSB). brdf_pkg's widths are derived from it
/// (model/core_spec.hpp), and every per-n ROM entry is checked against those widths with it.
constexpr HornerSteps horner_bound(std::int64_t a_mag, std::int64_t b_mag, std::int64_t c_mag,
                                   std::int64_t x_max) {
  HornerSteps m{};
  m.s1 = a_mag * x_max + b_mag * pow2(kPsi.frac);
  m.h1 = (m.s1 >> (kS1Frac - kH1Frac)) + 1;
  m.s2 = m.h1 * x_max + c_mag * pow2(kS2Frac - kCoefFrac);
  m.f = (m.s2 >> (kS2Frac - kOut.frac)) + 1;
  return m;
}

}  // namespace brdf
