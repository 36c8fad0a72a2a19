// exp2log2: t^n = exp2(n * log2 t) with two base + difference tables and linear interpolation, as
// a GPU special-function unit does it; the one architecture of the trade-off with knobs.
//
// A configuration fixes the input width (cos Q1.(W-2)), the index bits of each table and the
// fraction bits of the log and exp intermediates. Everything else (every width of the datapath,
// the table contents, the RTL of brdf_e2l*_unit) is derived here from those four numbers, the
// way FloPoCo generates an operator from its parameters: the golden model (E2lModel::core) and the
// RTL generator (e2l_rtl) read the same E2lDerived, so they cannot disagree on a width.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "formats.hpp"

namespace brdf::arch {

struct E2lConfig {
  int cos_width;  ///< in_cos_i bits; the cos format is Q1.(cos_width - 2)
  int log_bits;   ///< log2 table: 2^log_bits segments over the mantissa [1, 2)
  int exp_bits;   ///< exp2 table: 2^exp_bits segments over [0, 1)
  int frac;       ///< fraction bits of log2 t, n log2 t and both tables' entries
};

/// The configurations the trade-off builds and sweeps: index 0 is "exp2log2" (the default), the
/// others are one-knob-at-a-time series around two bases (the comments name the knob varied).
inline constexpr E2lConfig kE2lConfigs[] = {
    {16, 6, 6, 20},                                                 // exp2log2 (default)
    {16, 4, 6, 20}, {16, 5, 6, 20}, {16, 7, 6, 20}, {16, 8, 6, 20}, {16, 9, 6, 20},  // log table
    {16, 8, 6, 16}, {16, 8, 6, 18}, {16, 8, 6, 22}, {16, 8, 6, 24},  // fraction bits
    {16, 8, 4, 22}, {16, 8, 5, 22}, {16, 8, 7, 22},                  // exp table
    {12, 8, 6, 22}, {14, 8, 6, 22}, {18, 8, 6, 22},                  // input width
};
inline constexpr std::size_t kE2lConfigCount = sizeof kE2lConfigs / sizeof kE2lConfigs[0];

/// Output Q1.15 is 0 once 2^y < 2^(kE2lMinExp): below 2^-17 the rounded result is 0.
constexpr int kE2lMinExp = -17;
constexpr int kE2lStages = 3;

/// Every width and constant of one configuration, derived once.
struct E2lDerived {
  E2lConfig cfg;
  int cos_frac;     ///< F = cos_width - 2
  int p_bits;       ///< leading-one position 0..F
  int log_rest;     ///< mantissa bits below the log index: F - log_bits
  int exp_rest;     ///< bits of y's fraction below the exp index: frac - exp_bits
  int lbase_w, ldiff_w, ebase_w, ediff_w;  ///< table fields, unsigned
  int l_w;          ///< log2 t, signed, -F..0
  int y_w;          ///< n * log2 t, signed
  int shift_w;      ///< output shift frac - 15 - yi, 0..frac + 2
  std::vector<std::int64_t> log, exp;  ///< entries 0..2^bits (the last closes the last segment)
  std::int64_t table_bits;
};

/// Throws std::invalid_argument for a configuration the datapath cannot hold.
E2lDerived e2l_derive(const E2lConfig& c);

/// "w16-l6-e6-f20"
std::string e2l_tag(const E2lConfig& c);
/// CLI name: "exp2log2" for the default, "exp2log2-w16-l8-e6-f22" for the others.
std::string e2l_name(std::size_t index);
/// RTL module prefix: "brdf_e2l" for the default, "brdf_e2l_w16_l8_e6_f22" for the others.
std::string e2l_module_prefix(std::size_t index);
/// Directory of the generated files relative to rtl/arch/: "" or "e2l/".
std::string e2l_rtl_dir(std::size_t index);

/// The derived configuration of kE2lConfigs[index], built once.
const E2lDerived& e2l_derived(std::size_t index);

/// Core: t = the saturated cos, Q1.F, 1..2^F; n = 1..1000 -> Q1.15 code.
std::uint32_t e2l_eval(const E2lDerived& d, std::int32_t t, int n);
/// The default configuration's core (for tests and the scene).
inline std::uint32_t e2l_core(std::int32_t t, int n) { return e2l_eval(e2l_derived(0), t, n); }

/// Generated RTL of configuration `index`: (path relative to rtl/arch/, contents), the .f list
/// (whose lines are relative to rtl/, as every .f) last.
std::vector<std::pair<std::string, std::string>> e2l_rtl(std::size_t index);

}  // namespace brdf::arch
