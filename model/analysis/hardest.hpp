// The hardest inputs to round: per n, the cos codes whose exact t^n lies closest to a rounding
// midpoint of the Q1.15 output, the exact ties, the accuracy an approximation needs to round every
// other input without a table, and how many inputs a table must hold at a given accuracy.
//
// Every figure is exact (model/nearest.hpp's GMP distances); the double estimate only chooses
// which inputs to look at, with its proven error bound keeping that choice safe.
#pragma once

#include <cstdint>
#include <vector>

namespace brdf {

/// Absolute accuracies 2^-a for which table sizes are counted: a = kTableAccLo..kTableAccHi.
constexpr int kTableAccLo = 20;
constexpr int kTableAccHi = 40;

struct HardCase {
  std::int64_t cos_code = 0;
  double lsb = 0;         ///< distance to the midpoint, output LSB
  int bits_to_round = 0;  ///< MidpointDistance::bits_to_round
};

struct HardestN {
  int n = 0;
  std::vector<HardCase> hardest;  ///< the closest non-ties, closest first
  std::uint64_t ties = 0;         ///< inputs exactly on a midpoint
  /// An approximation within 2^-bits_to_round (absolute) of t^n rounds every non-tie correctly:
  /// hardest.front().bits_to_round (17 when there is none: every t^n on the grid).
  int bits_to_round = 0;
  /// table[a - kTableAccLo]: inputs (ties included) that an approximation within 2^-a cannot
  /// round by itself: exact distance <= 2^-a.
  std::vector<std::uint64_t> table;
  std::uint64_t exact_checks = 0;  ///< inputs whose distance GMP computed
};

/// Every cos code in (0, 1) of the format Q1.frac (1 .. 2^frac - 1; 0 and 1.0 are exact) at one
/// n, with the `keep` hardest non-ties listed.
HardestN hardest_for_n(int n, int frac, int keep);

}  // namespace brdf
