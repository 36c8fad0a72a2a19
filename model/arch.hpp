// The architectures of brdfsim, the paper's unit among them: a registry of bit-exact golden
// models, one per configuration of model/arch_manifest.def, each behind the same top-level
// contract (brdf_unit's ports and flags; the shell of model/shell.hpp).
//
// Contract shared by every architecture (and by brdf::eval()): model/shell.hpp. Each
// architecture only defines its core, spec = core(t, n) for t = the saturated cos,
// Q1.(cos_width - 2), and n = 1..1000; shell_eval / shell_block wrap it. The RTL is the one top
// rtl/common/brdf_unit.sv with the configuration's parameters (Config::params), whose one
// stream shell mirrors model/shell.hpp.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core_spec.hpp"
#include "fixed.hpp"
#include "formats.hpp"
#include "e2l.hpp"
#include "golden.hpp"
#include "shell.hpp"

namespace brdf::arch {

/// The architectures: brdf_unit's Arch parameter (brdf_pkg::Arch<Name>).
enum class Family : int {
#define BRDF_FAMILY(name, id) k##name = id,
#define BRDF_CONFIG(...)
#include "arch_manifest.def"  // next to this header, in the tree and installed
#undef BRDF_FAMILY
#undef BRDF_CONFIG
};

/// One multiplier of a datapath: operand widths in bits (for the cost table).
struct Mult {
  int a_bits;
  int b_bits;
  int count;
};

/// Golden output of every cos code cos_lo .. cos_lo + count - 1 for one n code. One call per
/// block: the sweep pays no indirect call per vector.
using BlockEval = std::function<void(std::uint32_t n_code, std::int32_t cos_lo, std::uint64_t count,
                                     UnitResult* out)>;
using VectorEval = std::function<UnitResult(std::int32_t cos_code, std::uint32_t n_code)>;

/// A datapath's cost at given knobs: its one-line description, multipliers and ROM bits.
struct Cost {
  std::string config;  ///< e.g. "input 16 bits, 256/64-entry log2/exp2 tables, Q.18"
  std::vector<Mult> mults;
  std::int64_t table_bits = 0;
};

/// A golden model behind the shell: per vector and per block of cos codes.
struct Golden {
  VectorEval eval;
  BlockEval block;
};

/// The legal values lo..hi of one knob.
struct KnobRange {
  int lo, hi;
};

/// What every configuration of a family shares, and what its knobs decide: one entry per
/// family (model/arch_registry.cpp), the one place a family describes itself.
struct FamilyTraits {
  Family id;
  const char* sv_name;  ///< brdf_pkg's name: Arch<sv_name> ("Paper", "E2l", ...)
  const char* summary;  ///< one line
  int latency_cycles;   ///< accept in cycle c, result in c + latency (brdf_pkg::latency_cycles())
  bool table_knobs;     ///< l, e and f besides w (exp2log2, faithful, correct)
  Cost (*cost)(const E2lConfig& k);
  Golden (*golden)(const E2lConfig& k);  ///< at the knobs' own input width
  /// The legal values of knob `key` ('w', 'f', 'l', 'e'), given the knobs checked before it
  /// (model/arch_spec.cpp checks them in that order).
  KnobRange (*range)(char key, const E2lConfig& k);
};

/// One architecture configuration, resolved once from an --arch value (resolve()) and carried by
/// reference from there on: its names, its parameters and what its family's traits give at them.
struct Config {
  // ---- names
  std::string
      name;  ///< the configuration: a manifest line, or the canonical "FAMILY:KEY=VALUE,..."
  std::string family;  ///< its family's CLI name: the family's first manifest line ("pow-exact")
  Family family_id = Family::kPaper;  ///< brdf_unit's Arch parameter
  const FamilyTraits* traits = nullptr;
  bool in_manifest = false;       ///< a line of model/arch_manifest.def (else made from knobs)
  std::string top = "brdf_unit";  ///< RTL top module, with `params`
  /// Name of the configuration's RTL build: "brdf_unit" for the paper's unit, otherwise
  /// "brdf_unit_" + the CLI name in snake case (the Verilated class is "V" + this).
  std::string rtl_name;
  // ---- parameters
  E2lConfig e2l{};             ///< w, l, e, f (l, e, f are 0 in a family without table knobs)
  int cos_width = kCos.width;  ///< in_cos_i bits, Q1.(cos_width - 2)
  std::vector<std::pair<std::string, int>> knobs;  ///< e.g. {"log_bits", 8}; empty: no knobs
  /// brdf_unit's parameters for this configuration (Verilator -G, Yosys chparam, Icarus -P).
  std::vector<std::pair<std::string, int>> params;
  // ---- what the family's traits give at these parameters
  std::string summary;          ///< one line
  std::string config;           ///< the knobs of this configuration, e.g. "64-entry tables"
  int latency_cycles = 0;       ///< accept in cycle c, result in c + latency (out_ready high)
  int initiation_interval = 1;  ///< cycles between accepted inputs at full rate
  std::vector<Mult> mults;
  std::int64_t table_bits = 0;  ///< ROM bits
  VectorEval eval;
  BlockEval eval_block;
};

/// Every configuration of the manifest, in its order ("paper" first): the named ones, which the
/// trade-off shows by default.
const std::vector<Config>& all();
/// The configuration an --arch value names (model/arch_spec.cpp): a manifest name, or a family
/// with knob values, "FAMILY:KEY=VALUE,..." with the keys of the configuration names (w the input
/// width, l, e, f; one left out takes the family's default, its first manifest line), e.g.
/// "exp2log2:w=17,l=9,e=6,f=19". Knobs equal to a manifest line give that line; others give a
/// configuration named by its canonical spec ("exp2log2:w=17,l=9,e=6,f=19"), built once and
/// stable for the program's life. Throws std::invalid_argument naming the bad knob or value and
/// the legal range, or unknown_architecture() for a name that is neither.
const Config& resolve(const std::string& spec);
/// resolve(), or nullptr when it throws: whether a generated spec is a configuration at all.
const Config* find(const std::string& spec);
/// The one error of a name that is no configuration: it names `spec`, the manifest's
/// configurations and the FAMILY:KEY=VALUE form with its families.
std::invalid_argument unknown_architecture(const std::string& spec);
/// The registry's one entry for configuration `name` of `family` with `knobs` (made on first use).
const Config& intern_config(const std::string& name, Family family, const E2lConfig& knobs);
/// The --help text of the knob syntax: every family, its keys, defaults and ranges.
std::string spec_help();
/// "paper, pow-exact, ..." for error messages.
std::string names();
int multiplier_count(const Config& a);
/// The traits of family `f`.
const FamilyTraits& traits(Family f);
/// Every family, in id order.
std::vector<Family> families();

// ---- The shell: model/shell.hpp (namespace brdf, shared with brdf::eval) ---------------------
using brdf::condition;
using brdf::Conditioned;
using brdf::shell_block;
using brdf::shell_eval;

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
/// ROM fields, signed: cheb-rom runs the paper's Horner datapath, so A, B, C keep its widths.
constexpr int kChebAWidth = spec::kAWidth, kChebBWidth = spec::kBWidth, kChebCWidth = spec::kCWidth;
constexpr int kChebStages = kAcosStages + 3;  ///< brdf_acos, then ROM / h1 / f as the paper's
const ChebCoef& cheb_coef(int n);             ///< n = 1..1000
std::uint32_t cheb_core(std::int32_t t, int n);

// ---- schlick: t / (n - n t + t) = t / (t + n u), one divider ------------------------------------
constexpr int kSchlickStages = 2;
/// d = t + n*u (Q.14, u = 1 - t); spec = floor((t * 2^15 + floor(d / 2)) / d): the quotient
/// rounded to nearest (ties down), both operands positive, as the RTL's unsigned divider.
std::uint32_t schlick_core(std::int32_t t, int n);

}  // namespace brdf::arch
