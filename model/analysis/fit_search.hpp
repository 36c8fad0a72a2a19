// Offline fits of the minimax and segmented architectures, in real arithmetic.
//
// Slow (seconds for all n): `brdfsim gen` runs them and writes model/mmx_table.inc and
// model/seg_table.inc, which model/arch_fit.cpp reads, so no program refits at start-up;
// `brdfsim gen --check` without --fast (test gen_check_full, label exhaustive) regenerates both
// and fails on any difference. Deterministic: the same bits on every run and for any thread
// count (the n are cut into fixed chunks).
#pragma once

#include <string>
#include <vector>

#include "model/arch_fit.hpp"
#include "model/paper_fit.hpp"

namespace brdf::arch {

// ---- minimax -----------------------------------------------------------------------------
/// The minimax unit's value in real arithmetic: q clamped to [0, 1], and 0 from the vertex on
/// when q opens upwards (q'(psi) >= 0): without that rule the fitted parabolas of n >= 14
/// cross 0 a second time before pi/2 and rise again (and a fit held monotone under a plain
/// clamp measured 0.058 instead of 0.037 at n = 1000).
double mmx_value(const Quadratic& q, double psi);
/// Max |mmx_value - cos^n| over [0, pi/2]: a grid of `points` uniform on [0, pi/2], as many on
/// [0, min(pi/2, 6 / sqrt(n))] where cos^n lives, and q's kinks (where it crosses 1 and 0, its
/// vertex), which a grid would miss by a first-order amount.
double mmx_max_error(const Quadratic& q, int n, int points);

struct MmxFit {
  Quadratic q;
  double max_err;  ///< mmx_max_error on the dense (16,384-point) grid
};
/// Nelder-Mead on the max error (1,024 + 1,024 points), restarted until it stops improving,
/// in the scaled coefficients (A / n, B / sqrt(n), C), where the optimum hardly moves with n;
/// each n starts from the previous n's optimum and from fixed starts, best taken.
std::vector<MmxFit> mmx_fit_all(unsigned threads = 0);
/// The text of model/mmx_table.inc.
std::string mmx_table_source(unsigned threads = 0);

// ---- segmented ---------------------------------------------------------------------------
// SegShape, seg_shape() and seg_value(): model/arch_fit.hpp (the golden model's tail).
double seg_max_error(const SegShape& s, int n, int points);
/// q's first root in (0, pi/2], or pi/2: the join lies before it.
double seg_root(const Quadratic& q);

struct SegFit {
  double psi1;
  double max_err;  ///< seg_max_error on the dense grid
};
/// psi1 minimising the max error for the paper's quantised A(n), B(n), C = 1: a 200-point grid
/// search over (0, root), then golden-section refinement around the best point.
SegFit seg_fit(int n);
/// The text of model/seg_table.inc.
std::string seg_table_source(unsigned threads = 0);

/// The paper unit's quantised A(n), B(n) and C = 1 (spec::paper_coef's values), as reals.
Quadratic paper_quantised(int n);

/// Points of the dense grid the tables' errors and the tests use.
constexpr int kDenseGrid = 16384;

}  // namespace brdf::arch
