// Measured error budgets: how much each stage of a fixed-point unit adds to the output error,
// found by switching the stages from exact to fixed point one by one over every legal n and
// every cos code in (0, 1].
//
// The paper's unit (Family::kPaper):
//   model      paper parabola on the exact angle, exact decimal coefficients, double arithmetic
//   front end  ... on the fixed-point angle psi (brdf_acos)
//   coeffs     ... with A, B, C quantised as the RTL holds them
//   rounding   the golden model itself (h1 and f rounded to their formats)
// faithful (Family::kFaithful, model/faithful.hpp), each row against the one before it:
//   g approx     2^-(n (e + x g~(x))), g~ the exactly interpolated g, against t^n
//   g rounding   ... with g as the table and its rounded interpolation give it
//   L rounding   ... with L = round(n round(e + x g)) as the RTL holds it
//   exp approx   the exactly interpolated 2^yf (exact table entries) instead of 2^-L
//   exp rounding the exp2 table's entries and rounded interpolation
//   final        the Q1.15 rounding (and the cut to 0 below 2^-17): the golden model
// correct (Family::kCorrect, model/correct.hpp): the bounds behind eps (l's error measured at
// every t, the L rounding, the exp2 table's bound), eps itself, and measured against it the
// value before the final rounding and the golden model; with eps, the exception table's size and
// the closest input outside it (the margin that makes the table complete).
// faithful's rows end in "before final" (everything but the final rounding against t^n, which must
// stay under 2^-16 for the unit to be faithful whatever the final rounding does: sufficient, not
// necessary) and the total against t^n.
#pragma once

#include <string>
#include <vector>

#include "model/arch.hpp"

namespace brdf {

struct StageError {
  double max_abs = 0.0;  ///< max over n and codes of |this stage - previous stage| (clamped)
  int at_n = 0;
  int at_code = 0;
};

struct BudgetRow {
  std::string name;  ///< "front_end", "g_approx", ...
  std::string what;  ///< one line: what changes in this row
  StageError e;
};

struct ErrorBudget {
  std::string arch;
  std::vector<BudgetRow> rows;   ///< the stages, then the summary rows ("model", "total", ...)
  double psi_max_abs_rad = 0.0;  ///< paper: max |psi_fx - acos(t)| over all codes in (0, 1]
  int psi_at_code = 0;
  /// correct: the bound eps, the exception table's size, and the closest exact distance to a
  /// midpoint of a non-tie outside it (a floor when `closest_is_floor`).
  double eps = 0.0, closest_outside = 0.0;
  std::size_t exceptions = 0;
  bool closest_is_floor = false;
  /// The row called `name` (std::out_of_range when there is none).
  const StageError& row(const std::string& name) const;
};

/// Throws std::invalid_argument for an architecture without a budget (other than the paper's
/// unit, the faithful and the correct configurations).
ErrorBudget measure_error_budget(const arch::Config& a, unsigned threads = 0);

}  // namespace brdf
