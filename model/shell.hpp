// The shell of every cos^n unit: brdf_unit's input conditioning, written once for the paper
// unit (brdf::eval) and every alternative architecture (model/arch.hpp). The stream shell of
// rtl/common/brdf_unit.sv is its RTL twin.
//
// Contract: n is clamped to 1..1000 (flags bit 0), cos above 1.0 saturates (flags bit 1),
// cos <= 0 gives 0. An architecture only defines its core: spec = core(t, n) for t = the
// saturated cos, Q1.14, 1..16384, and n = 1..1000; shell_eval / shell_block wrap it.
#pragma once

#include <cstdint>

#include "formats.hpp"

namespace brdf {

struct UnitResult {
  std::uint32_t spec;   ///< Q1.15 code, 0..kOutOne
  std::uint32_t flags;  ///< kFlagNRange | kFlagCosHigh
  bool operator==(const UnitResult& o) const { return spec == o.spec && flags == o.flags; }
  bool operator!=(const UnitResult& o) const { return !(*this == o); }
};

/// Clamps an n code to the legal range, as the unit does.
constexpr int clamp_n(std::uint32_t n_code) {
  return n_code < static_cast<std::uint32_t>(kNMin)   ? kNMin
         : n_code > static_cast<std::uint32_t>(kNMax) ? kNMax
                                                      : static_cast<int>(n_code);
}

struct Conditioned {
  int n;           ///< clamped, 1..1000
  std::int32_t t;  ///< saturated cos, Q1.14; meaningful only when !zero
  bool zero;       ///< cos <= 0: output 0
  std::uint32_t flags;
};

/// cos_one: 1.0 in the input format (2^(cos_width - 2)); a knob may change the input width.
inline Conditioned condition(std::int32_t cos_code, std::uint32_t n_code,
                             std::int32_t cos_one = kCosOne) {
  Conditioned c{};
  c.n = clamp_n(n_code);
  if (static_cast<std::uint32_t>(c.n) != n_code) c.flags |= kFlagNRange;
  c.t = cos_code;
  if (c.t > cos_one) {
    c.t = cos_one;
    c.flags |= kFlagCosHigh;
  }
  c.zero = c.t <= 0;
  return c;
}

/// The block evaluator of a core function (t Q1.14 1..16384, n 1..1000) -> Q1.15 code.
template <std::uint32_t (*Core)(std::int32_t, int)>
void shell_block(std::uint32_t n_code, std::int32_t cos_lo, std::uint64_t count, UnitResult* out) {
  for (std::uint64_t i = 0; i < count; ++i) {
    const Conditioned c = condition(cos_lo + static_cast<std::int32_t>(i), n_code);
    out[i] = {c.zero ? 0u : Core(c.t, c.n), c.flags};
  }
}
template <std::uint32_t (*Core)(std::int32_t, int)>
UnitResult shell_eval(std::int32_t cos_code, std::uint32_t n_code) {
  const Conditioned c = condition(cos_code, n_code);
  return {c.zero ? 0u : Core(c.t, c.n), c.flags};
}

}  // namespace brdf
