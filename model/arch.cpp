#include "arch.hpp"

#include <cmath>
#include <stdexcept>

#include "acos_frontend.hpp"
#include "arch_fit.hpp"
#include "chebyshev.hpp"
#include "coeff_table.hpp"
#include "horner.hpp"

namespace brdf::arch {

// ---- pow-exact ------------------------------------------------------------------------------
// Stage i (0..9): r = n[i] ? round(r * p) : r, then p = round(p * p) (not in the last stage).
// p starts at t, r at 1.0, both Q1.20; every product is rounded back to Q1.20 by round_shift,
// as brdf_round does in the RTL. p, r <= 1.0, so no product exceeds 2^40.
std::uint32_t pow_core(std::int32_t t, int n) {
  std::int64_t p = std::int64_t{t} << (kPowFrac - kCos.frac);
  std::int64_t r = pow2(kPowFrac);
  for (int i = 0; i < kPowStages; ++i) {
    if ((n >> i) & 1) r = round_shift(r * p, kPowFrac);
    if (i + 1 < kPowStages) p = round_shift(p * p, kPowFrac);
  }
  return static_cast<std::uint32_t>(round_shift(r, kPowFrac - kOut.frac));
}

// ---- lyon -----------------------------------------------------------------------------------
// v = 1 - n*u/8 at Q1.17 (n*u at Q.14 read as Q.17 is the exact /8); v <= 0 gives 0; then three
// rounded squarings at Q1.17 and a final rounding to Q1.15.
std::uint32_t lyon_core(std::int32_t t, int n) {
  const std::int64_t u = kCosOne - t;
  const std::int64_t v = pow2(kLyonFrac) - u * n;
  if (v <= 0) return 0;
  const std::int64_t v2 = round_shift(v * v, kLyonFrac);
  const std::int64_t v4 = round_shift(v2 * v2, kLyonFrac);
  const std::int64_t v8 = round_shift(v4 * v4, kLyonFrac);
  return static_cast<std::uint32_t>(round_shift(v8, kLyonFrac - kOut.frac));
}

// ---- cheb-rom -------------------------------------------------------------------------------
const ChebCoef& cheb_coef(int n) {
  static const std::vector<ChebCoef> table = [] {
    std::vector<ChebCoef> t;
    const auto& b = b_table();
    for (int k = kNMin; k <= kNMax; ++k) {
      const Quadratic q = cheb_eq35(k, b[static_cast<std::size_t>(k - kNMin)]);
      const ChebCoef c{quantise(q.A, kCoefFrac), quantise(q.B, kCoefFrac),
                       quantise(q.C, kCoefFrac)};
      auto fits = [](std::int64_t v, int w) { return v >= -pow2(w - 1) && v < pow2(w - 1); };
      if (!fits(c.a, kChebAWidth) || !fits(c.b, kChebBWidth) || !fits(c.c, kChebCWidth)) {
        throw std::logic_error("cheb-rom: coefficient of n = " + std::to_string(k) +
                               " overflows its field");
      }
      t.push_back(c);
    }
    return t;
  }();
  return table[static_cast<std::size_t>(n - kNMin)];
}

// The paper's Horner datapath (model/horner.hpp; brdf_horner_core in the RTL) with the ROM's
// A, B, C instead of the fits.
std::uint32_t cheb_core(std::int32_t t, int n) {
  const ChebCoef& co = cheb_coef(n);
  return horner_core(co.a, co.b, co.c, psi_of_cos(t), false);
}

// ---- schlick --------------------------------------------------------------------------------
std::uint32_t schlick_core(std::int32_t t, int n) {
  const std::uint64_t u = static_cast<std::uint64_t>(kCosOne - t);
  const std::uint64_t d = static_cast<std::uint64_t>(t) + u * static_cast<std::uint64_t>(n);
  const std::uint64_t num = (static_cast<std::uint64_t>(t) << kOut.frac) + (d >> 1);
  // Unsigned floor division, the RTL's '/': no rounding toward zero question for positives.
  return static_cast<std::uint32_t>(num / d);
}

}  // namespace brdf::arch
