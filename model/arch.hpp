// Alternative cos^n architectures of the trade-off (issue 5): a registry of bit-exact golden
// models, each behind the same top-level contract as brdf_unit.
//
// Contract shared by every architecture (and by brdf::eval()): n is clamped to 1..1000
// (flags bit 0), cos above 1.0 saturates (flags bit 1), cos <= 0 gives 0. Each architecture
// only defines its core: spec = core(t, n) for t = the saturated cos, Q1.14, 1..16384, and
// n = 1..1000; arch_shell() wraps it. The RTL tops (rtl/arch/brdf_<arch>_unit.sv) do the same
// with brdf_arch_shell.sv, so the shell is written once on each side.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fixed.hpp"
#include "formats.hpp"
#include "e2l.hpp"
#include "golden.hpp"

namespace brdf::arch {

/// One multiplier of a datapath: operand widths in bits (for the cost table).
struct Mult {
  int a_bits;
  int b_bits;
  int count;
};

/// Golden output of every cos code cos_lo .. cos_lo + count - 1 for one n code. One call per
/// block: the sweep pays no indirect call per vector.
using BlockEval = void (*)(std::uint32_t n_code, std::int32_t cos_lo, std::uint64_t count,
                           UnitResult* out);
using VectorEval = UnitResult (*)(std::int32_t cos_code, std::uint32_t n_code);

struct ArchInfo {
  std::string name;         ///< CLI name: --arch NAME
  std::string config;       ///< the knobs of this configuration, e.g. "64-entry tables"
  std::string top;          ///< RTL top module, e.g. brdf_pow_unit
  std::string summary;      ///< one line
  int latency_cycles;       ///< accept in cycle c, result in c + latency (out_ready high)
  int initiation_interval;  ///< cycles between accepted inputs at full rate
  std::vector<Mult> mults;
  std::int64_t table_bits;  ///< ROM bits
  VectorEval eval;
  BlockEval eval_block;
  int cos_width = kCos.width;  ///< in_cos_i bits, Q1.(cos_width - 2); 16 unless a knob says so
  std::string family{};        ///< the architecture a configuration belongs to; empty: name
  std::vector<std::pair<std::string, int>> knobs{};  ///< e.g. {"log_bits", 8}; empty: no knobs
  std::string filelist{};      ///< RTL file list relative to rtl/; empty: arch/<top>.f
  const std::string& family_name() const { return family.empty() ? name : family; }
};

/// Every architecture, "paper" first.
const std::vector<ArchInfo>& all();
/// nullptr when unknown.
const ArchInfo* find(const std::string& name);
/// "paper, pow-exact, ..." for error messages.
std::string names();
int multiplier_count(const ArchInfo& a);

// ---- The shell (input conditioning of brdf_unit) --------------------------------------------
struct Conditioned {
  int n;           ///< clamped, 1..1000
  std::int32_t t;  ///< saturated cos, Q1.14; meaningful only when !zero
  bool zero;       ///< cos <= 0: output 0
  std::uint32_t flags;
};

/// cos_one: 1.0 in the input format (2^(cos_width - 2)); a knob may change the input width.
inline Conditioned condition(std::int32_t cos_code, std::uint32_t n_code,
                             std::int32_t cos_one = kCosOne) {
  Conditioned c{};
  c.n = clamp_n(n_code);
  if (static_cast<std::uint32_t>(c.n) != n_code) c.flags |= kFlagNRange;
  c.t = cos_code;
  if (c.t > cos_one) {
    c.t = cos_one;
    c.flags |= kFlagCosHigh;
  }
  c.zero = c.t <= 0;
  return c;
}

/// The block evaluator of a core function (t Q1.14 1..16384, n 1..1000) -> Q1.15 code.
template <std::uint32_t (*Core)(std::int32_t, int)>
void shell_block(std::uint32_t n_code, std::int32_t cos_lo, std::uint64_t count, UnitResult* out) {
  for (std::uint64_t i = 0; i < count; ++i) {
    const Conditioned c = condition(cos_lo + static_cast<std::int32_t>(i), n_code);
    out[i] = {c.zero ? 0u : Core(c.t, c.n), c.flags};
  }
}
template <std::uint32_t (*Core)(std::int32_t, int)>
UnitResult shell_eval(std::int32_t cos_code, std::uint32_t n_code) {
  const Conditioned c = condition(cos_code, n_code);
  return {c.zero ? 0u : Core(c.t, c.n), c.flags};
}

// ---- pow-exact: square and multiply, LSB first ------------------------------------------------
/// Fraction bits of p = t^(2^k) and of the running product r (Q1.PowFrac unsigned).
constexpr int kPowFrac = 20;
constexpr int kPowStages = kNWidth;  ///< one stage per bit of n
std::uint32_t pow_core(std::int32_t t, int n);

// ---- exp2log2: see e2l.hpp (the architecture with knobs) ---------------------------------

// ---- lyon: (1 - (n/8)(1 - t))^8 --------------------------------------------------------------
constexpr int kLyonFrac = 17;  ///< v = 1 - n u / 8 at Q1.17 (u = 1 - t at Q0.14, /8 is exact)
constexpr int kLyonStages = 4;
std::uint32_t lyon_core(std::int32_t t, int n);

// ---- cheb-rom: the exact eq. 3.5 parabola per n, from a 1000-entry ROM, behind brdf_acos -----
/// A, B, C of eq. 3.5 on [0, b(n)] (b from model/b_table.inc), quantised to Q.16 (kCoefFrac).
struct ChebCoef {
  std::int64_t a, b, c;
};
constexpr int kChebAWidth = 26, kChebBWidth = 22, kChebCWidth = 18;  ///< ROM fields, signed
constexpr int kChebStages = kAcosStages + 3;  ///< brdf_acos, then ROM / h1 / f as brdf_core
const ChebCoef& cheb_coef(int n);  ///< n = 1..1000
std::uint32_t cheb_core(std::int32_t t, int n);

// ---- schlick: t / (n - n t + t) = t / (t + n u), one divider ------------------------------------
constexpr int kSchlickStages = 2;
/// d = t + n*u (Q.14, u = 1 - t); spec = floor((t * 2^15 + floor(d / 2)) / d): the quotient
/// rounded to nearest (ties down), both operands positive, as the RTL's unsigned divider.
std::uint32_t schlick_core(std::int32_t t, int n);

// ---- Generated RTL (rtl/arch/, checked by tests/arch/test_arch_model.cpp) -------------------
/// file name -> contents of every generated rtl/arch file.
std::vector<std::pair<std::string, std::string>> generated_rtl();

}  // namespace brdf::arch
