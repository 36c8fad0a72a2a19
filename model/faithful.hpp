// faithful: t^n within one output LSB (2^-15) of the exact value for every n = 1..1000 and every
// input code, as 2^-L with L = n * (-log2 t) computed to a RELATIVE precision.
//
// Why relative: an error dL in L moves 2^-L by 2^-L ln2 dL, and dL = L * rel(log2 t), so the
// output error is at most max_L(L 2^-L ln2) * rel = rel / e. A log2 with an absolute error (as
// exp2log2's) fails near t = 1, where log2 t is tiny and n multiplies the error by up to 1000.
//
// The datapath (rtl/arch/faithful/brdf_faithful_core.sv, bit for bit faithful_eval()), with
// F = cos_width - 2, Q = frac, S = log_bits, E = exp_bits:
//   stage 1: t = c / 2^F = 2^-e * m, m in (1/2, 1] (leading one of c - 1), x = 1 - m in [0, 1/2)
//            exact at Q0.F; g(x) = -log2(1 - x) / x (1/ln2 .. 2, smooth) from a 2^S-segment
//            base + difference table over [0, 1/2) at Q.Q with linear interpolation
//   stage 2: l = e + x g, x g rounded to Q.(Q + 10)  ->  -log2 t, relative error ~ g's
//   stage 3: L = round(n l) at Q.Q
//   stage 4: 2^-L by the exp2 back end exp2_out(-L) (shared with exp2log2: model/e2l.hpp)
// Four multipliers: g's interpolation, x * g, n * l, the exp2 interpolation.
// t = 1 gives x = 0 and e = 0, so L = 0 and exactly 1.0; cos <= 0 is the shell's.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "e2l.hpp"

namespace brdf::arch {

constexpr int kFaiStages = 4;
/// Guard bits of l below Q: n <= 1000 < 2^10 keeps round(x g) from costing more than 2^-(Q+1) in L.
constexpr int kFaiGuard = kNWidth;

/// Every width and table of one faithful configuration (knobs as exp2log2's: E2lConfig, with
/// log_bits the g table's index bits), derived once; brdf_rom_pkg is generated from it.
struct FaiDerived {
  E2lConfig cfg;
  int cos_frac;                 ///< F
  int g_rest;                   ///< bits of x below the g index: F - 1 - log_bits
  int gbase_w, gdiff_w;         ///< g table fields, unsigned
  std::vector<std::int64_t> g;  ///< g(i / 2^(S+1)) at Q.Q, i = 0..2^S
  Exp2Table exp;                ///< the exp2 back end (exp_bits, frac)
  int g_w;                      ///< interpolated g, unsigned
  int l_w;                      ///< l = -log2 t at Q.(Q + guard), unsigned
  int y_w;                      ///< y = -L at Q.Q, signed
  std::int64_t table_bits;
};

/// Throws std::invalid_argument (naming the configuration) for one the datapath cannot hold.
inline constexpr long double kLn2 = 0.693147180559945309417232121458176568L;

/// g(x) = -log2(1 - x) / x, and its limit 1 / ln 2 at 0: the function the g table samples
/// (faithful) and fits (correct), in long double.
long double fai_g(long double x);

FaiDerived fai_derive(const E2lConfig& c);
/// "w16-l6-e7-f20"
std::string fai_tag(const E2lConfig& c);
/// Built once per distinct configuration (stable for the program's life).
const FaiDerived& fai_derived(const E2lConfig& c);

/// t = 2^-e * m, m in (1/2, 1], and x = 1 - m, exact at Q0.F (rtl/common/brdf_normalise.sv):
/// the front end of faithful and correct. t = 1..2^F.
struct FaiSplit {
  int e;
  std::int64_t x;  ///< 0 .. 2^(F-1) - 1
};
FaiSplit fai_split(std::int32_t t, int f);

/// Every intermediate of one evaluation, for the error budget (model/analysis/error_budget.cpp).
struct FaiTrace {
  int e;               ///< t = 2^-e * m
  std::int64_t x;      ///< 1 - m, Q0.F, 0 .. 2^(F-1) - 1
  std::size_t gi;      ///< g segment
  std::int64_t gr;     ///< x's bits below the index
  std::int64_t g;      ///< interpolated g, Q.Q
  std::int64_t l;      ///< e + round(x g), Q.(Q + guard)
  std::int64_t big_l;  ///< round(n l), Q.Q
  std::uint32_t spec;  ///< Q1.15
};
/// Core: t = the saturated cos, Q1.F, 1..2^F; n = 1..1000.
FaiTrace fai_trace(const FaiDerived& d, std::int32_t t, int n);
std::uint32_t fai_eval(const FaiDerived& d, std::int32_t t, int n);

}  // namespace brdf::arch
