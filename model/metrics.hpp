// The error metrics every report uses, for one n, accumulated over cos codes: against ref = t^n
// of the exactly decoded input (clamped to [0, 1], model/reference.hpp), the absolute error
// (maximum, RMS, where), the relative error inside the epicentre psi <= b(n), the display error
// |round(255 y) - round(255 ref)| and monotonicity (adjacent codes where the output falls).
//
// Accumulators merge exactly: counts and maxima trivially, the squared error as a 128-bit
// fixed-point sum (2^-62 units) so that addition is associative, and monotonicity through the
// first and last output of each code range, so shards and threads can be joined in any order.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace brdf {

/// 128-bit unsigned (a GCC/Clang extension; __extension__ keeps -Wpedantic quiet).
__extension__ typedef unsigned __int128 u128;

/// Display level of a value in [0, 1]: round(255 * v), half up (v >= 0, so the cast floors).
inline int display_level(double v) { return static_cast<int>(255.0 * v + 0.5); }

struct ErrorStats {
  std::uint64_t count = 0;
  double max_abs = 0.0;
  std::int32_t max_abs_code = 0;
  double max_abs_ref = 0.0;
  u128 sum_sq_fx = 0;            ///< sum of err^2 in units of 2^-kSqFrac
  std::uint64_t core_count = 0;  ///< codes with psi <= b(n), where relative error is defined
  double max_rel_core = 0.0;
  std::int32_t max_rel_code = 0;
  std::uint32_t max_display = 0;           ///< max |round(255 y) - round(255 ref)|
  std::uint64_t display_differ = 0;        ///< codes where that difference is non-zero
  std::uint64_t monotonic_violations = 0;  ///< adjacent codes where output falls as cos rises
  /// Codes whose output is not the correctly rounded t^n (model/nearest.hpp: Q1.15, ties up).
  std::uint64_t not_nearest = 0;
  void add_nearest(std::uint32_t out_code, std::uint32_t nearest) {
    not_nearest += out_code != nearest;
  }
  /// Against the continuous input: max over the code's cell [c - 1/2, c + 1/2] LSB of
  /// |y - cos^n|, for the unit (cell) and for an ideal unit that rounds the exact t^n of the
  /// code to the output format (cell_ideal: the floor that input and output quantisation set).
  /// Filled by add_cell() only when the sweep asks for it (SweepConfig::cell_error).
  double max_abs_cell = 0.0, max_abs_cell_ideal = 0.0;
  void add_cell(double y, double ideal, double lo_pow, double hi_pow) {
    auto far = [](double v, double a, double b) {
      return std::max(std::fabs(v - a), std::fabs(v - b));
    };
    max_abs_cell = std::max(max_abs_cell, far(y, lo_pow, hi_pow));
    max_abs_cell_ideal = std::max(max_abs_cell_ideal, far(ideal, lo_pow, hi_pow));
  }
  // The code range seen, for joining monotonicity across ranges.
  std::int32_t first_code = 0, last_code = 0;
  std::uint32_t first_out = 0, last_out = 0;

  /// err^2 <= 1 is summed in units of 2^-62 (truncated): each term fits 64 bits, and 2^26
  /// terms stay far below 2^128. Truncation costs under 2^-62 per code, about 1e-11 over a
  /// full sweep: far below any error this project measures.
  static constexpr int kSqFrac = 62;

  /// Adds one code. Codes must arrive in increasing order within one accumulator. Inline: the
  /// sweep calls it 67 million times.
  void add(std::int32_t code, std::uint32_t out_code, double y, double ref, bool in_core) {
    const double err = y > ref ? y - ref : ref - y;
    if (count == 0) {
      first_code = code;
      first_out = out_code;
    } else if (out_code < last_out) {
      ++monotonic_violations;
    }
    last_code = code;
    last_out = out_code;
    ++count;
    if (err > max_abs) {
      max_abs = err;
      max_abs_code = code;
      max_abs_ref = ref;
    }
    sum_sq_fx += static_cast<std::uint64_t>(err * err * 0x1p62);
    if (in_core) {
      ++core_count;
      const double rel = err / ref;
      if (rel > max_rel_core) {
        max_rel_core = rel;
        max_rel_code = code;
      }
    }
    const int dy = display_level(y), dr = display_level(ref);
    const std::uint32_t d = static_cast<std::uint32_t>(dy > dr ? dy - dr : dr - dy);
    if (d != 0) ++display_differ;
    if (d > max_display) max_display = d;
  }
  /// Joins another accumulator whose code range lies wholly before or after this one's, as
  /// threads and shards produce; monotonicity is checked across the join. Throws
  /// std::invalid_argument on overlap (which also refuses filling a gap left by earlier joins).
  void merge(const ErrorStats& o);

  double rms() const;
  double display_share() const { return count ? double(display_differ) / double(count) : 0.0; }
  bool operator==(const ErrorStats& o) const;
};

/// 128-bit counter as decimal text (JSON cannot hold it as a number) and back.
std::string u128_to_string(u128 v);
u128 u128_from_string(const std::string& s);

}  // namespace brdf
