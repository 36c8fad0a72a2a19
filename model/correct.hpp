// correct: t^n correctly rounded (the nearest Q1.15 code, ties up) for every input, proven
// against exact arithmetic: a faithful-style approximation accurate to eps, a tie detector, and
// a table of the few inputs whose exact t^n lies within eps of a rounding midpoint.
//
// The datapath (rtl/arch/correct/brdf_correct_core.sv, bit for bit cor_eval()), with
// F = cos_width - 2, Q = frac, S = log_bits, E = exp_bits, G = kFaiGuard (as faithful):
//   stage 1: t = 2^-e * m, x = 1 - m exact at Q0.F (as faithful); g(x) = -log2(1 - x) / x by
//            2^S quadratic segments over [0, 1/2) (model/quad.hpp) at Q.Q
//   stage 2: l = e + x g, x g rounded to Q.(Q + G)  ->  -log2 t at a relative precision
//   stage 3: L = round(n l) at Q.Q
//   stage 4: 2^-L = 2^yi 2^yf by 2^E quadratic segments of 2^yf, yf in [0, 1), at Q1.Q;
//            the code is floor(2^yf 2^(yi + 15)) + the round bit, except that a tie (n in
//            {1, 2, 4, 8, 16}, t = 2^(F - 16/n) x odd) adds 1 and a table entry adds its bit.
// Six multipliers: two for g, x * g, n * l, two for exp2.
//
// Why it is correct: eps bounds |v - t^n|, v the value before the final rounding, over every
// input (cor_bound: l's error measured exactly at each of the 2^F t, the exp2 bound analytic).
// An input whose t^n lies farther than eps from every midpoint rounds correctly by that bound;
// the others are the ties and the table, both generated from exact arithmetic (model/nearest.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "e2l.hpp"
#include "quad.hpp"

namespace brdf::arch {

constexpr int kCorStages = 4;

/// An input the approximation cannot round by its bound: its key and its rounding.
struct CorException {
  std::int32_t t;  ///< Q1.F
  int n;
  bool up;     ///< t^n lies above the midpoint: the code is floor + 1
  double lsb;  ///< its exact distance from the midpoint, output LSB
};

/// The error budget of a configuration (absolute, before the final rounding), every term a bound.
struct CorBound {
  double l_rel = 0;    ///< max over t of |l - (-log2 t)| / -log2 t
  int l_rel_at = 0;    ///< that t
  double exp_abs = 0;  ///< |2^yf interpolated - 2^yf|, from the table's bound
  double l_round = 0;  ///< n l rounded to Q.Q: 2^-(Q+1) in L
  double eps = 0;      ///< max over (t, n) of the bound on |v - t^n|
  int eps_at_t = 0, eps_at_n = 0;
  /// The closest exact distance to a midpoint among the non-ties outside the table (absolute):
  /// greater than eps; `margin_is_floor`: no such input was within 4 eps, this is 4 eps minus
  /// the estimate's bound.
  double closest_outside = 0;
  bool margin_is_floor = false;
};

struct CorDerived {
  E2lConfig cfg;
  int cos_frac;       ///< F
  int g_rest;         ///< bits of x below the g index: F - 1 - log_bits
  QuadTable g;        ///< g over [0, 1/2), Q.Q
  QuadTable exp;      ///< 2^yf over [0, 1), Q1.Q
  int g_w, l_w, y_w;  ///< interpolated g (unsigned), l at Q.(Q + G) (unsigned), y = -L (signed)
  std::vector<int> tie_n;           ///< the n with exact ties, ...
  std::vector<int> tie_a;           ///< ... at t = 2^a x odd
  std::vector<CorException> table;  ///< sorted by (n, t)
  int key_bits;                     ///< bits of one entry: t (F + 1), n, the rounding bit
  CorBound bound;
  std::int64_t table_bits;  ///< g, exp2 and the exception table
};

/// Throws std::invalid_argument (naming the configuration) for one the datapath cannot hold.
CorDerived cor_derive(const E2lConfig& c);
std::string cor_tag(const E2lConfig& c);
/// Built once per distinct configuration (stable for the program's life).
const CorDerived& cor_derived(const E2lConfig& c);

/// Every intermediate of one evaluation.
struct CorTrace {
  int e;
  std::int64_t x, g, l, big_l;
  std::int64_t e2;  ///< 2^yf interpolated, Q1.Q
  int yi;           ///< floor(-L), or below kE2lMinExp: the output is 0
  bool tie, hit;    ///< a tie; a table entry
  std::uint32_t spec;
};
/// Core: t = the saturated cos, Q1.F, 1..2^F; n = 1..1000.
CorTrace cor_trace(const CorDerived& d, std::int32_t t, int n);
std::uint32_t cor_eval(const CorDerived& d, std::int32_t t, int n);

}  // namespace brdf::arch
