// The exact reference: the correctly rounded output code of t^n, decided in integers.
//
// For an input code k of the format Q1.frac, t = k / 2^frac (clamped to [0, 1] as ref_t_q does),
// the nearest output code is round(t^n * 2^15) = round(k^n / 2^(frac*n - 15)), ties up
// (x + 1/2 rounded down). Exact ties exist: k^n / 2^(frac*n - 16) is an odd integer only when n
// divides 16 (at frac 14: 128 codes at n = 2, 8 at n = 4, 2 at n = 8, 1 at n = 16).
//
// Speed: a double estimate p of t^n decides almost every input; GMP decides only those whose p
// lies within p's proven error bound of a midpoint (how correctly rounded libraries work). Any
// product of n factors t in double, each multiply rounded once and no result subnormal, is within
// gamma(n-1) = (n-1)u / (1 - (n-1)u) relative of t^n (u = 2^-53; Higham, Accuracy and Stability,
// lemma 3.1): PowSeries and power by squaring both qualify. The test uses twice that bound.
#pragma once

#include <cstdint>

namespace brdf {

/// The correctly rounded code (Q1.15, ties up) by big-integer arithmetic only: the slow path.
/// k <= 0 gives 0 and k >= 2^frac gives 1.0 (the clamp of ref_t_q); frac in 1..24, n >= 1.
std::uint32_t nearest_code_exact(std::int64_t k, int n, int frac);

/// The same, decided from p, the double estimate of t^n described above (PowSeries::value(), or
/// 0 when the series flushed, which implies t^n < 2^-999). GMP is called only when p's error
/// bound reaches a midpoint. Inline: the sweep calls it once per vector.
inline std::uint32_t nearest_code(std::int64_t k, int n, int frac, double p);

/// The same with the estimate computed here by squaring (about log2(n) multiplies).
std::uint32_t nearest_code(std::int64_t k, int n, int frac);

/// That estimate: t^n by squaring, 0 when t^n < 2^-99 (then the code is 0); 0 < k < 2^frac.
double nearest_estimate(std::int64_t k, int n, int frac);

/// Twice p's proven error bound, in output LSB: |p - t^n| * 2^15 <= nearest_bound_lsb(p, n).
inline double nearest_bound_lsb(double p, int n) { return p * 32768.0 * n * 0x1p-52; }

/// How many times GMP was called by this thread (nearest_code_exact and the slow path of
/// nearest_code): the cost figure the bench reports.
std::uint64_t nearest_exact_calls();

/// Where t^n lies against the rounding midpoints, exactly.
struct MidpointDistance {
  bool tie = false;  ///< exactly on a midpoint
  double lsb = 0.5;  ///< distance to the nearest midpoint in output LSB (2^-15), rounded
  /// The smallest p such that every approximation within 2^-p (absolute) of t^n rounds to the
  /// same code: floor(-log2(distance)) + 1 with the distance in absolute units; ties: kNever.
  int bits_to_round = 0;
  static constexpr int kNever = 1 << 20;
};

/// Exact distance of t^n from the nearest midpoint of the output grid (frac*n > 15; otherwise
/// t^n sits on the grid and the distance is half an LSB). 0 < k < 2^frac.
MidpointDistance midpoint_distance(std::int64_t k, int n, int frac);

namespace nearest_detail {
std::uint32_t slow(std::int64_t k, int n, int frac);
}

inline std::uint32_t nearest_code(std::int64_t k, int n, int frac, double p) {
  constexpr double kOut = 32768.0;  // 2^15, the output's scale
  if (k <= 0 || p == 0.0) return 0;
  if (k >= (std::int64_t{1} << frac)) return 32768;
  const double y = p * kOut;  // exact: a power-of-two scale of a normal number
  const double fl = static_cast<double>(static_cast<std::int64_t>(y));
  const double f = y - fl;  // exact
  const double bound = nearest_bound_lsb(p, n);
  const double to_mid = f > 0.5 ? f - 0.5 : 0.5 - f;  // exact (Sterbenz), distance to the midpoint
  if (to_mid > bound) return static_cast<std::uint32_t>(fl) + (f > 0.5 ? 1u : 0u);
  return nearest_detail::slow(k, n, frac);
}

}  // namespace brdf
