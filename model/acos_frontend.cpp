#include "acos_frontend.hpp"

#include <cmath>

#include "fixed.hpp"

namespace brdf {
namespace {

// u at the start of segment `seg` of octave `e`, as a real number in [0, 1].
double segment_start_u(int e, int seg) {
  const double octave_lo = std::ldexp(1.0, e - kUWidth);
  return octave_lo * (1.0 + std::ldexp(static_cast<double>(seg), -kAcosSegBits));
}

std::int64_t psi_at(double u) {
  // 1 - u is exact: u is a dyadic number of at most 19 significant bits.
  return quantise(std::acos(1.0 - u), kAcosBaseFrac);
}

AcosTable build_table() {
  AcosTable t{};
  for (int e = 0; e < kAcosOctaves; ++e) {
    for (int s = 0; s < (1 << kAcosSegBits); ++s) {
      t[(e << kAcosSegBits) | s].base = psi_at(segment_start_u(e, s));
    }
  }
  for (int k = 0; k < kAcosEntries; ++k) {
    // The last segment of an octave ends where the next octave starts; the last one at u = 1.
    const std::int64_t next = k + 1 < kAcosEntries ? t[k + 1].base : psi_at(1.0);
    t[k].diff = next - t[k].base;
  }
  return t;
}

}  // namespace

const AcosTable& acos_table() {
  static const AcosTable table = build_table();
  return table;
}

int acos_base_width() {
  std::int64_t m = 0;
  for (const auto& e : acos_table()) m = e.base > m ? e.base : m;
  return bits_unsigned(m);
}

int acos_diff_width() {
  std::int64_t m = 0;
  for (const auto& e : acos_table()) m = e.diff > m ? e.diff : m;
  return bits_unsigned(m);
}

AcosSteps acos_steps(std::uint32_t u_code) {
  const int e = leading_one(u_code);
  const std::uint32_t norm = (u_code << (kUWidth - 1 - e)) & ((1u << (kUWidth - 1)) - 1);
  const int seg = static_cast<int>(norm >> kAcosFracBits);
  const std::uint32_t frac = norm & ((1u << kAcosFracBits) - 1);
  return {e, seg, frac, (e << kAcosSegBits) | seg};
}

std::int64_t acos_psi_code(std::uint32_t u_code) {
  if (u_code == 0) return 0;
  const AcosSteps st = acos_steps(u_code);
  const AcosEntry& en = acos_table()[st.index];
  const std::int64_t ext =
      (en.base << kAcosFracBits) + en.diff * static_cast<std::int64_t>(st.frac);
  return round_shift(ext, kAcosFracBits + kAcosGuard);
}

}  // namespace brdf
