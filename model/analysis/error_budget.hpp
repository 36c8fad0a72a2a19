// Measured error budget of the default formats: how much each stage of the fixed-point unit
// adds to the output error, found by switching the stages from exact to fixed point one by one
// over every legal n and every cos code in (0, 1]:
//   model      paper parabola on the exact angle, exact decimal coefficients, double arithmetic
//   front end  ... on the fixed-point angle psi (brdf_acos)
//   coeffs     ... with A, B, C quantised as the RTL holds them
//   rounding   the golden model itself (h1 and f rounded to their formats)
#pragma once

namespace brdf {

struct StageError {
  double max_abs = 0.0;  ///< max over n and codes of |this stage - previous stage| (clamped)
  int at_n = 0;
  int at_code = 0;
};

struct ErrorBudget {
  StageError front_end;   ///< fixed-point psi instead of exact acos
  StageError coeffs;      ///< quantised coefficients
  StageError rounding;    ///< integer rounding of h1 and f, to the output LSB
  StageError model;       ///< the ideal (all-exact) paper unit against cos^n
  StageError total;       ///< the golden model against cos^n
  double psi_max_abs_rad = 0.0;  ///< max |psi_fx - acos(t)| over all codes in (0, 1]
  int psi_at_code = 0;
};

ErrorBudget measure_error_budget(unsigned threads = 0);

}  // namespace brdf
