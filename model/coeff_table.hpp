// Per-n coefficients: b(n), the exact eq. 3.5 parabola and the paper's fit, with the relative
// error of each inside [0, b(n)]. Computed in parallel; the same bits for any thread count.
#pragma once

#include <string>
#include <vector>

#include "paper_fit.hpp"

namespace brdf {

struct CoeffRow {
  int n;
  double b;
  Quadratic cheb;        ///< eq. 3.5 (as written) on [0, b]
  Quadratic paper;       ///< the paper's fitted A(n), B(n), C = 1
  double cheb_max_rel;   ///< max relative error of `cheb` against cos^n on [0, b]
  double paper_max_rel;  ///< same for `paper`
  int evaluations;       ///< error evaluations the b(n) search needed
};

/// Rows for each n of `ns` (each in 1..10^4), computed on `threads` threads (0: hardware).
std::vector<CoeffRow> coeff_table(const std::vector<int>& ns, double target = 0.02,
                                  unsigned threads = 0);

/// b(n) at the default 2 % target for n = 1..kNMax, index n - 1, as solve_b() computes it
/// (about 6 s of CPU for all n). Read from model/b_table.inc, which `brdfsim gen` writes;
/// `brdfsim gen --check` without --fast (test gen_check_full, label exhaustive) recomputes every
/// entry and fails on any difference, and tests/model/test_chebyshev.cpp solves the two ends.
const std::vector<double>& b_table();

/// The text of model/b_table.inc for the current solver: one hexadecimal double per n.
std::string b_table_source(unsigned threads = 0);

}  // namespace brdf
