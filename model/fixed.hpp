// Rounding, saturation and code conversion helpers shared by the golden model and its reports.
//
// These mirror rtl/common/brdf_round.sv bit for bit: rounding is "add half, arithmetic shift
// right", i.e. round half towards +infinity for both signs (-2.5 -> -2, 2.5 -> 3). C++ '/' is
// never used for rounding because it truncates towards zero, which the RTL's add-and-shift does
// not do.
#pragma once

#include <cstdint>

#include "formats.hpp"

namespace brdf {

/// Position of the leading one of x (0 for x = 0): the RTL's leading-zero count, as the octave
/// of acos's u and the exponent of exp2log2's and faithful's t.
constexpr int leading_one(std::uint32_t x) { return x == 0 ? 0 : 31 - __builtin_clz(x); }

/// x / 2^shift rounded half up (towards +inf). shift = 0 returns x. Requires an arithmetic
/// right shift of negative values, which C++20 guarantees and every C++17 compiler we use does.
constexpr std::int64_t round_shift(std::int64_t x, int shift) {
  return shift == 0 ? x : (x + (std::int64_t{1} << (shift - 1))) >> shift;
}

/// Clamps x to [lo, hi].
constexpr std::int64_t clamp_i64(std::int64_t x, std::int64_t lo, std::int64_t hi) {
  return x < lo ? lo : (x > hi ? hi : x);
}

/// Nearest integer to a double constant, ties away from zero; used to quantise design constants
/// at compile time (std::llround is not constexpr in C++17).
constexpr std::int64_t quantise(double x, int frac) {
  const double s = x * static_cast<double>(pow2(frac));
  return s >= 0 ? static_cast<std::int64_t>(s + 0.5) : -static_cast<std::int64_t>(-s + 0.5);
}

/// Sign-extends the low `width` bits of a raw port value (Verilated ports arrive unsigned).
constexpr std::int64_t sign_extend(std::uint64_t raw, int width) {
  const std::uint64_t m = std::uint64_t{1} << (width - 1);
  const std::uint64_t v = raw & ((m << 1) - 1);
  return static_cast<std::int64_t>(v ^ m) - static_cast<std::int64_t>(m);
}

/// Masks a signed value to `width` bits for writing to a port.
constexpr std::uint64_t to_raw(std::int64_t v, int width) {
  return static_cast<std::uint64_t>(v) & ((std::uint64_t{1} << width) - 1);
}

/// Exact real value of a code in a format.
constexpr double decode(std::int64_t code, const FixedFormat& f) {
  return static_cast<double>(code) / static_cast<double>(pow2(f.frac));
}

/// Nearest code of a real value, saturated to the format's range.
constexpr std::int64_t encode(double x, const FixedFormat& f) {
  const std::int64_t lo = f.is_signed ? -pow2(f.width - 1) : 0;
  const std::int64_t hi = f.is_signed ? pow2(f.width - 1) - 1 : pow2(f.width) - 1;
  return clamp_i64(quantise(x, f.frac), lo, hi);
}

}  // namespace brdf
