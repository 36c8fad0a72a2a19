// The registry of architectures: one Config per line of model/arch_manifest.def, built from its
// family's traits (kTraits, one entry per family) at the line's knobs.
#include <algorithm>
#include <cctype>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "acos_frontend.hpp"
#include "arch.hpp"
#include "core_spec.hpp"
#include "arch_fit.hpp"
#include "correct.hpp"
#include "faithful.hpp"

namespace brdf::arch {
namespace {

struct ManifestLine {
  const char* name;
  Family family;
  E2lConfig knobs;
};
const ManifestLine kManifest[] = {
#define BRDF_FAMILY(name, id)
#define BRDF_CONFIG(name, family, w, l, e, f) {name, Family::k##family, {w, l, e, f}},
#include "model/arch_manifest.def"
#undef BRDF_FAMILY
#undef BRDF_CONFIG
};

// Operand widths of the multipliers shared by the paper's datapath and its relatives, from the
// formats (model/formats.hpp, model/core_spec.hpp: the widths brdf_pkg is generated from).
constexpr int kPsiOperand = kPsi.width + 1;  // x = psi, unsigned, as a signed operand
Mult acos_mult() { return {acos_diff_width(), kAcosFracBits, 1}; }  // diff * frac in brdf_acos
constexpr Mult kAPsi{spec::kAWidth, kPsiOperand, 1};                // A * x
constexpr Mult kH1Psi{spec::kH1Width, kPsiOperand, 1};              // h1 * x

// The arccos front end's ROM (448 x (base + diff)) of every architecture behind brdf_acos.
std::int64_t acos_rom_bits() {
  return std::int64_t{kAcosEntries} * (acos_base_width() + acos_diff_width());
}
constexpr std::int64_t kCoefRomBits =
    std::int64_t{kNMax} * (kChebAWidth + kChebBWidth + kChebCWidth);

// The shell around the core `core(t, n)` of a configuration with its own input width.
template <typename Core>
Golden knob_golden(int cos_frac, Core core) {
  const auto one = static_cast<std::int32_t>(pow2(cos_frac));
  const BlockEval block = [core, one](std::uint32_t n_code, std::int32_t cos_lo,
                                      std::uint64_t count, UnitResult* out) {
    for (std::uint64_t i = 0; i < count; ++i) {
      const Conditioned c = condition(cos_lo + static_cast<std::int32_t>(i), n_code, one);
      out[i] = {c.zero ? 0u : core(c.t, c.n), c.flags};
    }
  };
  const VectorEval vec = [block](std::int32_t c, std::uint32_t n) {
    UnitResult r;
    block(n, c, 1, &r);
    return r;
  };
  return {vec, block};
}

// A family without knobs at Q1.14: the 16-bit shell around `Core`.
template <std::uint32_t (*Core)(std::int32_t, int)>
Golden fixed_golden(const E2lConfig&) {
  return {&shell_eval<Core>, &shell_block<Core>};
}

// "input 16 bits, 256/64-entry log2/exp2 tables, Q.18": a table-driven configuration's summary.
std::string table_summary(const E2lConfig& k, const std::string& tables) {
  return "input " + std::to_string(k.cos_width) + " bits, " + std::to_string(1 << k.log_bits) +
         "/" + std::to_string(1 << k.exp_bits) + "-entry " + tables + " tables, Q." +
         std::to_string(k.frac);
}

// ---- the knob ranges: what the derivations (e2l_derive, fai_derive, cor_derive) and the one
// parameterised RTL accept
KnobRange fixed_range(char, const E2lConfig&) { return {kCos.width, kCos.width}; }

// The limits of a family with table knobs: l up to w - l_below_w, e up to e_hi (0: f - 1).
struct TableLimits {
  KnobRange w, f;
  int l_below_w, e_hi;
};
constexpr TableLimits kE2lLimits{{8, 24}, {kOut.frac + 1, 30}, 3, 0};
constexpr TableLimits kFaiLimits{{kFaiGuard + 2, 24}, {kOut.frac + 1, 26}, 4, 0};
constexpr TableLimits kCorLimits{{kFaiGuard + 2, 18}, {24, 38}, 4, 12};

template <const TableLimits& L>
KnobRange table_range(char key, const E2lConfig& k) {
  switch (key) {
    case 'w':
      return L.w;
    case 'f':
      return L.f;
    case 'l':
      return {1, k.cos_width - L.l_below_w};
    default:
      return {1, L.e_hi != 0 ? L.e_hi : k.frac - 1};
  }
}

// ---- the costs of each family at its knobs
Cost paper_cost(const E2lConfig&) {
  // acos diff*frac, A1*n (constant), slope*n, A*psi, h1*psi; the arccos ROM and B(n)'s table
  return {"eq. fits A(n), B(n), C = 1; 448-entry arccos",
          {acos_mult(), {spec::kAWidth, kNWidth, 1}, {spec::kBWidth, kNWidth, 1}, kAPsi, kH1Psi},
          acos_rom_bits() + std::int64_t{kBIntervals} * 2 * spec::kBWidth};
}
Cost pow_cost(const E2lConfig&) {
  return {"Q1.20 intermediates, LSB-first square and multiply",
          {{kPowFrac + 1, kPowFrac + 1, 2 * kPowStages - 1}},
          0};
}
Cost cheb_cost(const E2lConfig&) {
  return {"exact eq. 3.5 A, B, C per n (1000-entry ROM); 448-entry arccos",
          {acos_mult(), kAPsi, kH1Psi},
          acos_rom_bits() + kCoefRomBits};
}
Cost schlick_cost(const E2lConfig&) {
  return {"one 30/25-bit divider, rounded to nearest", {{kNWidth, kUWidth, 1}}, 0};  // n * u
}
Cost lyon_cost(const E2lConfig&) {
  return {"g = 8, Q1.17 squarings", {{kNWidth, kUWidth, 1}, {kLyonFrac + 1, kLyonFrac + 1, 3}}, 0};
}
// minimax and segmented (model/arch_fit.hpp): cheb-rom's datapath with other per-n tables; the
// vertex rule adds an adder, the tail reuses both Horner multipliers.
Cost mmx_cost(const E2lConfig&) {
  return {"per-n A, B, C of least max error on [0, pi/2], vertex rule; 448-entry arccos",
          {acos_mult(), kAPsi, kH1Psi},
          acos_rom_bits() + kCoefRomBits};
}
Cost seg_cost(const E2lConfig&) {
  return {"paper parabola to psi1(n), C1 tail K (psi_e - psi)^2; 448-entry arccos",
          {acos_mult(), kAPsi, kH1Psi},
          acos_rom_bits() + std::int64_t{kNMax} * kSegEntryBits};
}
Cost e2l_cost(const E2lConfig& k) {
  const E2lDerived& d = e2l_derived(k);
  return {table_summary(k, "log2/exp2"),
          {{d.ldiff_w, d.log_rest, 1}, {kNWidth, d.l_w, 1}, {d.exp.diff_w, d.exp.rest, 1}},
          d.table_bits};
}
Cost fai_cost(const E2lConfig& k) {
  const FaiDerived& d = fai_derived(k);
  // g interpolation, x * g, n * l, exp2 interpolation
  return {table_summary(k, "g/exp2"),
          {{d.gdiff_w, d.g_rest, 1},
           {d.cos_frac - 1, d.g_w, 1},
           {kNWidth, d.l_w, 1},
           {d.exp.diff_w, d.exp.rest, 1}},
          d.table_bits};
}
Cost cor_cost(const E2lConfig& k) {
  const CorDerived& d = cor_derived(k);
  const auto inner_w = [](const QuadTable& t) { return std::max(t.c1_w, t.c2_w) + 1; };
  // g: c2 * r, inner * r; x * g; n * l; exp2: c2 * r, inner * r
  return {
      table_summary(k, "quadratic g/exp2") + ", " + std::to_string(d.table.size()) + " exceptions",
      {{d.g.c2_w, d.g.rest, 1},
       {inner_w(d.g), d.g.rest, 1},
       {d.cos_frac - 1, d.g_w, 1},
       {kNWidth, d.l_w, 1},
       {d.exp.c2_w, d.exp.rest, 1},
       {inner_w(d.exp), d.exp.rest, 1}},
      d.table_bits};
}

// ---- the golden cores of the families with knobs, at their own input width
Golden paper_golden(const E2lConfig&) { return {&brdf::eval, &shell_block<paper_core>}; }
Golden e2l_golden(const E2lConfig& k) {
  const E2lDerived& d = e2l_derived(k);
  return knob_golden(d.cos_frac, [&d](std::int32_t t, int n) { return e2l_eval(d, t, n); });
}
Golden fai_golden(const E2lConfig& k) {
  const FaiDerived& d = fai_derived(k);
  return knob_golden(d.cos_frac, [&d](std::int32_t t, int n) { return fai_eval(d, t, n); });
}
Golden cor_golden(const E2lConfig& k) {
  const CorDerived& d = cor_derived(k);
  return knob_golden(d.cos_frac, [&d](std::int32_t t, int n) { return cor_eval(d, t, n); });
}

constexpr FamilyTraits kTraits[] = {
    {Family::kPaper, "Paper", "the paper's parabola in psi behind an interpolated arccos",
     kLatencyCycles, false, paper_cost, paper_golden, fixed_range},
    {Family::kPow, "Pow", "t^n by repeated squaring, one stage per bit of n", kPowStages, false,
     pow_cost, fixed_golden<pow_core>, fixed_range},
    {Family::kE2l, "E2l", "exp2(n log2 t), GPU special-function style", kE2lStages, true, e2l_cost,
     e2l_golden, table_range<kE2lLimits>},
    {Family::kLyon, "Lyon", "Lyon 1993: (1 - (n/8)(1 - t))^8", kLyonStages, false, lyon_cost,
     fixed_golden<lyon_core>, fixed_range},
    {Family::kCheb, "Cheb", "the paper's parabola with per-n Chebyshev coefficients", kChebStages,
     false, cheb_cost, fixed_golden<cheb_core>, fixed_range},
    {Family::kSchlick, "Schlick", "Schlick 1994: t / (n - n t + t)", kSchlickStages, false,
     schlick_cost, fixed_golden<schlick_core>, fixed_range},
    {Family::kMinimax, "Minimax", "per-n minimax parabola, 0 past its vertex", kChebStages, false,
     mmx_cost, fixed_golden<mmx_core>, fixed_range},
    {Family::kSegmented, "Segmented", "the paper's parabola with a fitted C1 quadratic tail",
     kChebStages, false, seg_cost, fixed_golden<seg_core>, fixed_range},
    {Family::kFaithful, "Faithful",
     "2^-(n (e + x g(x))), log2 at relative precision: within 1 LSB at every n", kFaiStages, true,
     fai_cost, fai_golden, table_range<kFaiLimits>},
    {Family::kCorrect, "Correct",
     "2^-(n (e + x g(x))) within eps, ties and a table: the nearest code at every input",
     kCorStages, true, cor_cost, cor_golden, table_range<kCorLimits>},
};

// The manifest's families and kTraits agree entry for entry: a family added to one only fails here.
constexpr bool traits_match_manifest() {
  const Family ids[] = {
#define BRDF_FAMILY(name, id) Family::k##name,
#define BRDF_CONFIG(...)
#include "model/arch_manifest.def"
#undef BRDF_FAMILY
#undef BRDF_CONFIG
  };
  if (sizeof(ids) / sizeof(ids[0]) != sizeof(kTraits) / sizeof(kTraits[0])) return false;
  for (std::size_t i = 0; i < sizeof(ids) / sizeof(ids[0]); ++i) {
    if (kTraits[i].id != ids[i]) return false;
  }
  return true;
}
static_assert(traits_match_manifest(),
              "kTraits needs one entry per BRDF_FAMILY, in the manifest's order");

std::string snake(const std::string& s) {
  std::string out;
  for (char ch : s) out += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return out;
}

// The family's CLI name: its first manifest line.
const char* family_cli_name(Family f) {
  for (const ManifestLine& m : kManifest) {
    if (m.family == f) return m.name;
  }
  throw std::logic_error("arch: no configuration of family " + std::to_string(static_cast<int>(f)));
}

Config make_config(const std::string& name, Family family, const E2lConfig& knobs,
                   bool in_manifest) {
  const FamilyTraits& t = traits(family);
  Config a;
  a.name = name;
  a.family = family_cli_name(family);
  a.family_id = family;
  a.traits = &t;
  a.in_manifest = in_manifest;
  a.rtl_name = family == Family::kPaper ? "brdf_unit" : "brdf_unit_" + snake(name);
  a.e2l = knobs;
  a.cos_width = knobs.cos_width;
  // brdf_unit's parameters: Arch and CosWidth always, the table knobs when the family has them.
  a.params = {{"Arch", static_cast<int>(family)}, {"CosWidth", knobs.cos_width}};
  if (t.table_knobs) {
    a.knobs = {{"cos_width", knobs.cos_width},
               {"log_bits", knobs.log_bits},
               {"exp_bits", knobs.exp_bits},
               {"frac", knobs.frac}};
    a.params.insert(
        a.params.end(),
        {{"LogBits", knobs.log_bits}, {"ExpBits", knobs.exp_bits}, {"Frac", knobs.frac}});
  }
  a.summary = t.summary;
  a.latency_cycles = t.latency_cycles;
  Cost c = t.cost(knobs);
  a.config = std::move(c.config);
  a.mults = std::move(c.mults);
  a.table_bits = c.table_bits;
  Golden g = t.golden(knobs);
  a.eval = std::move(g.eval);
  a.eval_block = std::move(g.block);
  return a;
}

}  // namespace

const std::vector<Config>& all() {
  static const std::vector<Config> v = [] {
    std::vector<Config> out;
    for (const ManifestLine& m : kManifest)
      out.push_back(make_config(m.name, m.family, m.knobs, true));
    return out;
  }();
  return v;
}

const Config& intern_config(const std::string& name, Family family, const E2lConfig& knobs) {
  static std::mutex mu;
  static std::map<std::string, std::unique_ptr<Config>> made;  // stable for the program's life
  const std::lock_guard<std::mutex> lock(mu);
  auto& slot = made[name];
  if (!slot) slot = std::make_unique<Config>(make_config(name, family, knobs, false));
  return *slot;
}

std::string names() {
  std::string s;
  for (const Config& a : all()) s += (s.empty() ? "" : ", ") + a.name;
  return s;
}

int multiplier_count(const Config& a) {
  int c = 0;
  for (const Mult& m : a.mults) c += m.count;
  return c;
}

const FamilyTraits& traits(Family f) {
  for (const FamilyTraits& t : kTraits) {
    if (t.id == f) return t;
  }
  throw std::logic_error("arch: unknown family " + std::to_string(static_cast<int>(f)));
}

std::vector<Family> families() {
  std::vector<Family> v;
  for (const FamilyTraits& t : kTraits) v.push_back(t.id);
  return v;
}

}  // namespace brdf::arch
