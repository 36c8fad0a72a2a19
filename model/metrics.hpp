// Error metrics of paper-model.md section 4, for one n, accumulated over cos codes.
//
// Accumulators merge exactly: counts and maxima trivially, the squared error as a 128-bit
// fixed-point sum (2^-80 units) so that addition is associative, and monotonicity through the
// first and last output of each code range, so shards and threads can be joined in any order.
#pragma once

#include <cstdint>
#include <string>

namespace brdf {

/// 128-bit unsigned (a GCC/Clang extension; __extension__ keeps -Wpedantic quiet).
__extension__ typedef unsigned __int128 u128;

struct ErrorStats {
  std::uint64_t count = 0;
  double max_abs = 0.0;
  std::int32_t max_abs_code = 0;
  double max_abs_ref = 0.0;
  u128 sum_sq_fx = 0;  ///< sum of err^2 in units of 2^-kSqFrac
  std::uint64_t core_count = 0;     ///< codes with psi <= b(n), where relative error is defined
  double max_rel_core = 0.0;
  std::int32_t max_rel_code = 0;
  std::uint32_t max_display = 0;        ///< max |round(255 y) - round(255 ref)|
  std::uint64_t display_differ = 0;     ///< codes where that difference is non-zero
  std::uint64_t monotonic_violations = 0;  ///< adjacent codes where output falls as cos rises
  // The code range seen, for joining monotonicity across ranges.
  std::int32_t first_code = 0, last_code = 0;
  std::uint32_t first_out = 0, last_out = 0;

  static constexpr int kSqFrac = 80;

  /// Adds one code. Codes must arrive in increasing order within one accumulator.
  void add(std::int32_t code, std::uint32_t out_code, double y, double ref, bool in_core);
  /// Joins another accumulator whose code range lies wholly before or after this one's, as
  /// threads and shards produce; monotonicity is checked across the join. Throws
  /// std::invalid_argument on overlap (which also refuses filling a gap left by earlier joins).
  void merge(const ErrorStats& o);

  double rms() const;
  double display_share() const { return count ? double(display_differ) / double(count) : 0.0; }
  bool operator==(const ErrorStats& o) const;
};

/// Display level of a value in [0, 1]: round(255 * v), half up.
int display_level(double v);

/// 128-bit counter as decimal text (JSON cannot hold it as a number) and back.
std::string u128_to_string(u128 v);
u128 u128_from_string(const std::string& s);

}  // namespace brdf
