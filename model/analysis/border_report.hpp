// Numerical-stability reports of the fixed-point unit: what happens at the B(n) interval borders
// (31/32, 63/64, 255/256), and how much of each internal width the golden model really uses.
// `brdfsim borders` prints both; tests/model/analysis/test_border_report.cpp holds them to bounds.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace brdf {

/// The step from n = n_lo to n_hi = n_lo + 1 across one border of the paper's B(n) pieces.
struct BorderJump {
  int n_lo = 0, n_hi = 0;
  double b_fit_lo = 0, b_fit_hi = 0;      ///< the paper's fitted B(n) (double)
  double b_fit_jump = 0;                  ///< b_fit_hi - b_fit_lo
  double b_fit_step = 0;                  ///< the lower piece's own per-n step (its slope)
  std::int64_t b_q_jump = 0;              ///< the RTL's B(n) step, Q.16 codes
  double b_exact_lo = 0, b_exact_hi = 0;  ///< eq. 3.5 B on [0, b(n)] (no fit)
  double b_exact_jump = 0;
  /// Output steps y(n_hi) - y(n_lo) over every cos code in (0, 1.0], in output LSBs (2^-15):
  /// cos^n falls with n, so a rise is a step the wrong way.
  int out_max_rise = 0, out_max_fall = 0;
  std::int32_t out_rise_code = 0, out_fall_code = 0;
  /// The same for the neighbouring steps inside the pieces (n_lo - 1 -> n_lo, n_hi -> n_hi + 1).
  int inside_max_rise = 0, inside_max_fall = 0;
  /// The reference's own largest step, max |cos^n_hi - cos^n_lo| over the codes, in LSBs.
  double ref_max_fall = 0;
};

/// All three borders of the B(n) fit, measured on the golden model.
std::vector<BorderJump> measure_border_jumps();

/// How much of one declared internal width the unit uses.
struct WidthUse {
  std::string name;
  bool is_signed = true;
  int declared = 0;               ///< width in the RTL package (model/core_spec.hpp)
  int needed = 0;                 ///< smallest width holding [min, max]
  std::int64_t min = 0, max = 0;  ///< observed over the inputs
  std::int64_t bound = 0;         ///< the analytic worst-case magnitude the width was derived from
  std::int32_t min_cos = 0, max_cos = 0;  ///< an input reaching min and max
  std::uint32_t min_n = 0, max_n = 0;
};

/// Smallest two's-complement (or unsigned) width holding every value of [lo, hi].
int width_needed(std::int64_t lo, std::int64_t hi, bool is_signed);

/// Range of every intermediate (u, psi, A, B, s1, h1, s2, f) over every distinct internal state:
/// the datapath sees a cos code only as u = (1.0 - saturated cos) mod 2^14 and an n code only
/// clamped, so u in 0..16383 times n in 1..1000 (16.4 M evaluations) covers all 67 M inputs.
/// With all_inputs set, every (cos code, n code) pair is evaluated instead (about 4x the work),
/// which checks that reduction.
std::vector<WidthUse> measure_widths(bool all_inputs = false);

}  // namespace brdf
