// exp2log2: t^n = exp2(n * log2 t) with two base + difference tables and linear interpolation, as
// a GPU special-function unit does it; the one architecture of the trade-off with knobs.
//
// A configuration (a line of model/arch_manifest.def) fixes the input width (cos Q1.(W-2)), the
// index bits of each table and the fraction bits of the log and exp intermediates. Everything
// else is derived from those four numbers, the way FloPoCo generates an operator from its
// parameters: the table contents and widths here (E2lDerived, which the golden model reads and
// brdf_rom_pkg is generated from), every other width by the same formulas in the one
// parameterised rtl/arch/e2l/brdf_e2l_core.sv.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "fixed.hpp"
#include "formats.hpp"

namespace brdf::arch {

struct E2lConfig {
  int cos_width;  ///< in_cos_i bits; the cos format is Q1.(cos_width - 2)
  int log_bits;   ///< log2 table: 2^log_bits segments over the mantissa [1, 2)
  int exp_bits;   ///< exp2 table: 2^exp_bits segments over [0, 1)
  int frac;       ///< fraction bits of log2 t, n log2 t and both tables' entries
};

/// Output Q1.15 is 0 once 2^y < 2^(kE2lMinExp): below 2^-17 the rounded result is 0.
constexpr int kE2lMinExp = -17;
constexpr int kE2lStages = 3;

/// T[i] + round((T[i + 1] - T[i]) r / 2^rest): linear interpolation in a base + difference
/// table, r = 0..2^rest - 1 (rtl/common/brdf_interp.sv bit for bit).
inline std::int64_t lerp(const std::vector<std::int64_t>& t, std::size_t i, std::int64_t r,
                         int rest) {
  return t[i] + round_shift((t[i + 1] - t[i]) * r, rest);
}

/// The exp2 back end shared by exp2log2 and faithful (rtl/common/brdf_exp2.sv): 2^y for a
/// y <= 0 at Q.frac, by a base + difference table of 2^(i / 2^bits), i = 0..2^bits, at Q.frac
/// with linear interpolation, shifted and rounded to Q1.15.
struct Exp2Table {
  int bits;                     ///< index bits: 2^bits segments over [0, 1)
  int frac;                     ///< fraction bits of y and of the entries
  int rest;                     ///< bits of y's fraction below the index: frac - bits
  int base_w, diff_w;           ///< table fields, unsigned
  std::vector<std::int64_t> v;  ///< entries 0..2^bits (the last closes the last segment)
};
/// Throws std::invalid_argument (naming `what`) when bits is not 1..frac-1.
Exp2Table exp2_table(int bits, int frac, const std::string& what);
/// 2^yf for yf = 0..2^frac - 1 (Q0.frac), interpolated: Q1.frac, 2^frac..2^(frac + 1).
std::int64_t exp2_frac(const Exp2Table& t, std::int64_t yf);
/// y = yi + yf (yi = floor); yi below kE2lMinExp gives 0; otherwise
/// round(interpolated 2^yf / 2^(frac - 15 - yi)), the Q1.15 code.
std::uint32_t exp2_out(const Exp2Table& t, std::int64_t y);

/// Every width and constant of one configuration, derived once.
struct E2lDerived {
  E2lConfig cfg;
  int cos_frac;                   ///< F = cos_width - 2
  int p_bits;                     ///< leading-one position 0..F
  int log_rest;                   ///< mantissa bits below the log index: F - log_bits
  int lbase_w, ldiff_w;           ///< log table fields, unsigned
  int l_w;                        ///< log2 t, signed, -F..0
  int y_w;                        ///< n * log2 t, signed
  int shift_w;                    ///< output shift frac - 15 - yi, 0..frac + 2
  std::vector<std::int64_t> log;  ///< entries 0..2^bits (the last closes the last segment)
  Exp2Table exp;                  ///< the exp2 back end (exp_bits, frac)
  std::int64_t table_bits;
};

/// Throws std::invalid_argument for a configuration the datapath cannot hold.
E2lDerived e2l_derive(const E2lConfig& c);

/// "w16-l6-e6-f20"
std::string e2l_tag(const E2lConfig& c);

/// The derived configuration of `c`, built once per distinct configuration (the reference is
/// stable for the program's life).
const E2lDerived& e2l_derived(const E2lConfig& c);

/// Derive(c), built once per distinct configuration and kept for the program's life: the
/// derived tables of the knob families (e2l_derived, fai_derived).
template <typename D, D (*Derive)(const E2lConfig&)>
const D& derived_once(const E2lConfig& c) {
  static std::mutex mu;
  static std::map<std::tuple<int, int, int, int>, std::unique_ptr<D>> cache;
  const std::lock_guard<std::mutex> lock(mu);
  auto& slot = cache[{c.cos_width, c.log_bits, c.exp_bits, c.frac}];
  if (!slot) slot = std::make_unique<D>(Derive(c));
  return *slot;
}

/// Core: t = the saturated cos, Q1.F, 1..2^F; n = 1..1000 -> Q1.15 code.
std::uint32_t e2l_eval(const E2lDerived& d, std::int32_t t, int n);
}  // namespace brdf::arch
