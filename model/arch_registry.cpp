// The registry of architectures: one ArchInfo per line of model/arch_manifest.def, built from
// its family's description and, for exp2log2, from the knobs.
#include <algorithm>
#include <cctype>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "acos_frontend.hpp"
#include "arch.hpp"
#include "arch_fit.hpp"
#include "correct.hpp"
#include "faithful.hpp"

namespace brdf::arch {
namespace {

struct Config {
  const char* name;
  Family family;
  E2lConfig knobs;
};
const Config kConfigs[] = {
#define BRDF_FAMILY(name, id)
#define BRDF_CONFIG(name, family, w, l, e, f) {name, Family::k##family, {w, l, e, f}},
#include "model/arch_manifest.def"
#undef BRDF_FAMILY
#undef BRDF_CONFIG
};

struct FamilyName {
  Family family;
  const char* sv;
};
const FamilyName kFamilies[] = {
#define BRDF_FAMILY(name, id) {Family::k##name, #name},
#define BRDF_CONFIG(...)
#include "model/arch_manifest.def"
#undef BRDF_FAMILY
#undef BRDF_CONFIG
};

// The arccos front end's ROM (448 x (base + diff)) of every architecture behind brdf_acos.
std::int64_t acos_rom_bits() { return std::int64_t{kAcosEntries} * (acos_base_width() + acos_diff_width()); }
constexpr std::int64_t kCoefRomBits = std::int64_t{kNMax} * (kChebAWidth + kChebBWidth + kChebCWidth);

// The shell around the core `core(t, n)` of a configuration with its own input width.
template <typename Core>
std::pair<VectorEval, BlockEval> knob_evals(int cos_frac, Core core) {
  const auto one = static_cast<std::int32_t>(pow2(cos_frac));
  const BlockEval block = [core, one](std::uint32_t n_code, std::int32_t cos_lo, std::uint64_t count,
                                      UnitResult* out) {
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

std::vector<std::pair<std::string, int>> knob_list(const E2lConfig& k) {
  return {{"cos_width", k.cos_width}, {"log_bits", k.log_bits}, {"exp_bits", k.exp_bits}, {"frac", k.frac}};
}

// "input 16 bits, 256/64-entry log2/exp2 tables, Q.18": a table-driven configuration's summary.
std::string table_summary(const E2lConfig& k, const std::string& tables) {
  return "input " + std::to_string(k.cos_width) + " bits, " + std::to_string(1 << k.log_bits) + "/" +
         std::to_string(1 << k.exp_bits) + "-entry " + tables + " tables, Q." + std::to_string(k.frac);
}

// exp2log2 with knobs `k` behind the shell, with its own input width.
ArchInfo e2l_info(const E2lConfig& k) {
  const E2lDerived& d = e2l_derived(k);
  auto evals = knob_evals(d.cos_frac, [&d](std::int32_t t, int n) { return e2l_eval(d, t, n); });
  ArchInfo a{"", table_summary(k, "log2/exp2"), "", "exp2(n log2 t), GPU special-function style", kE2lStages, 1,
             {{d.ldiff_w, d.log_rest, 1}, {kNWidth, d.l_w, 1}, {d.exp.diff_w, d.exp.rest, 1}},
             d.table_bits, evals.first, evals.second};
  a.family = "exp2log2";
  a.knobs = knob_list(k);
  return a;
}

// faithful with knobs `k` (model/faithful.hpp).
ArchInfo fai_info(const E2lConfig& k) {
  const FaiDerived& d = fai_derived(k);
  auto evals = knob_evals(d.cos_frac, [&d](std::int32_t t, int n) { return fai_eval(d, t, n); });
  ArchInfo a{"", table_summary(k, "g/exp2"), "",
             "2^-(n (e + x g(x))), log2 at relative precision: within 1 LSB at every n", kFaiStages, 1,
             // g interpolation, x * g, n * l, exp2 interpolation
             {{d.gdiff_w, d.g_rest, 1}, {d.cos_frac - 1, d.g_w, 1}, {kNWidth, d.l_w, 1},
              {d.exp.diff_w, d.exp.rest, 1}},
             d.table_bits, evals.first, evals.second};
  a.family = "faithful";
  a.knobs = knob_list(k);
  return a;
}

// correct with knobs `k` (model/correct.hpp).
ArchInfo cor_info(const E2lConfig& k) {
  const CorDerived& d = cor_derived(k);
  auto evals = knob_evals(d.cos_frac, [&d](std::int32_t t, int n) { return cor_eval(d, t, n); });
  const auto inner_w = [](const QuadTable& t) { return std::max(t.c1_w, t.c2_w) + 1; };
  ArchInfo a{"", table_summary(k, "quadratic g/exp2") + ", " + std::to_string(d.table.size()) + " exceptions", "",
             "2^-(n (e + x g(x))) within eps, ties and a table: the nearest code at every input", kCorStages, 1,
             // g: c2 * r, inner * r; x * g; n * l; exp2: c2 * r, inner * r
             {{d.g.c2_w, d.g.rest, 1}, {inner_w(d.g), d.g.rest, 1}, {d.cos_frac - 1, d.g_w, 1},
              {kNWidth, d.l_w, 1}, {d.exp.c2_w, d.exp.rest, 1}, {inner_w(d.exp), d.exp.rest, 1}},
             d.table_bits, evals.first, evals.second};
  a.family = "correct";
  a.knobs = knob_list(k);
  return a;
}

// The description of family `f` (its configuration's knobs in `k`).
ArchInfo family_info(Family f, const E2lConfig& k) {
  switch (f) {
    case Family::kPaper:
      return {"", "eq. fits A(n), B(n), C = 1; 448-entry arccos", "",
              "the paper's parabola in psi behind an interpolated arccos", kLatencyCycles, 1,
              // acos diff*frac, A1*n (constant), slope*n, A*psi, h1*psi
              {{15, 8, 1}, {26, 10, 1}, {22, 10, 1}, {26, 19, 1}, {30, 19, 1}},
              // arccos ROM + B(n) table (4 x 2 x 22)
              acos_rom_bits() + kBIntervals * 2 * 22, &brdf::eval, &shell_block<paper_core>};
    case Family::kPow:
      return {"", "Q1.20 intermediates, LSB-first square and multiply", "",
              "t^n by repeated squaring, one stage per bit of n", kPowStages, 1,
              {{21, 21, 2 * kPowStages - 1}}, 0, &shell_eval<pow_core>, &shell_block<pow_core>};
    case Family::kE2l:
      return e2l_info(k);
    case Family::kFaithful:
      return fai_info(k);
    case Family::kCorrect:
      return cor_info(k);
    case Family::kCheb:
      return {"", "exact eq. 3.5 A, B, C per n (1000-entry ROM); 448-entry arccos", "",
              "the paper's parabola with per-n Chebyshev coefficients", kChebStages, 1,
              {{15, 8, 1}, {26, 19, 1}, {30, 19, 1}}, acos_rom_bits() + kCoefRomBits,
              &shell_eval<cheb_core>, &shell_block<cheb_core>};
    case Family::kSchlick:
      return {"", "one 30/25-bit divider, rounded to nearest", "", "Schlick 1994: t / (n - n t + t)",
              kSchlickStages, 1, {{10, 14, 1}}, 0, &shell_eval<schlick_core>, &shell_block<schlick_core>};
    case Family::kLyon:
      return {"", "g = 8, Q1.17 squarings", "", "Lyon 1993: (1 - (n/8)(1 - t))^8", kLyonStages, 1,
              {{10, 14, 1}, {18, 18, 3}}, 0, &shell_eval<lyon_core>, &shell_block<lyon_core>};
    // minimax and segmented (model/arch_fit.hpp): cheb-rom's datapath with other per-n tables.
    case Family::kMinimax:
      return {"", "per-n A, B, C of least max error on [0, pi/2], vertex rule; 448-entry arccos", "",
              "per-n minimax parabola, 0 past its vertex", kChebStages, 1,
              // acos diff*frac, A*psi, h1*psi (the vertex rule adds an adder, no multiplier)
              {{15, 8, 1}, {26, 19, 1}, {30, 19, 1}}, acos_rom_bits() + kCoefRomBits,
              &shell_eval<mmx_core>, &shell_block<mmx_core>};
    case Family::kSegmented:
      return {"", "paper parabola to psi1(n), C1 tail K (psi_e - psi)^2; 448-entry arccos", "",
              "the paper's parabola with a fitted C1 quadratic tail", kChebStages, 1,
              // acos diff*frac, A*x (or K*x), h1*x: the tail reuses both Horner multipliers
              {{15, 8, 1}, {26, 19, 1}, {30, 19, 1}},
              acos_rom_bits() + std::int64_t{kNMax} * kSegEntryBits, &shell_eval<seg_core>,
              &shell_block<seg_core>};
  }
  throw std::logic_error("arch: unknown family " + std::to_string(static_cast<int>(f)));
}

std::string snake(const std::string& s) {
  std::string out;
  for (char ch : s) out += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return out;
}

ArchInfo make_config(const std::string& name, Family family, const E2lConfig& knobs) {
  ArchInfo a = family_info(family, knobs);
  a.name = name;
  a.top = "brdf_unit";
  a.family_id = family;
  a.e2l = knobs;
  a.cos_width = knobs.cos_width;
  // brdf_unit's parameters: Arch and CosWidth always, the exp2log2 knobs when set.
  a.params = {{"Arch", static_cast<int>(family)}, {"CosWidth", knobs.cos_width}};
  if (knobs.log_bits != 0) {
    a.params.insert(a.params.end(),
                    {{"LogBits", knobs.log_bits}, {"ExpBits", knobs.exp_bits}, {"Frac", knobs.frac}});
  }
  a.rtl_name = family == Family::kPaper ? "brdf_unit" : "brdf_unit_" + snake(a.name);
  return a;
}

}  // namespace

const std::vector<ArchInfo>& all() {
  static const std::vector<ArchInfo> v = [] {
    std::vector<ArchInfo> out;
    for (const Config& c : kConfigs) out.push_back(make_config(c.name, c.family, c.knobs));
    return out;
  }();
  return v;
}

const ArchInfo* find(const std::string& name) {
  try {
    return &resolve(name);
  } catch (const std::invalid_argument&) {
    return nullptr;
  }
}

const ArchInfo* find_manifest(const std::string& name) {
  for (const ArchInfo& a : all()) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

const ArchInfo& intern_config(const std::string& name, Family family, const E2lConfig& knobs) {
  static std::mutex mu;
  static std::map<std::string, std::unique_ptr<ArchInfo>> made;  // stable for the program's life
  const std::lock_guard<std::mutex> lock(mu);
  auto& slot = made[name];
  if (!slot) slot = std::make_unique<ArchInfo>(make_config(name, family, knobs));
  return *slot;
}

std::string names() {
  std::string s;
  for (const ArchInfo& a : all()) s += (s.empty() ? "" : ", ") + a.name;
  return s;
}

int multiplier_count(const ArchInfo& a) {
  int c = 0;
  for (const Mult& m : a.mults) c += m.count;
  return c;
}

int family_latency(Family f) {
  for (const ArchInfo& a : all()) {  // the family's first configuration: knobs it accepts
    if (a.family_id == f) return a.latency_cycles;
  }
  throw std::logic_error("arch: no configuration of family " + std::to_string(static_cast<int>(f)));
}

const char* family_sv_name(Family f) {
  for (const FamilyName& n : kFamilies) {
    if (n.family == f) return n.sv;
  }
  throw std::logic_error("arch: unknown family " + std::to_string(static_cast<int>(f)));
}

std::vector<Family> families() {
  std::vector<Family> v;
  for (const FamilyName& n : kFamilies) v.push_back(n.family);
  return v;
}

}  // namespace brdf::arch
