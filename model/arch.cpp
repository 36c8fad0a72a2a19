#include "arch.hpp"

#include <cmath>
#include <sstream>
#include <utility>
#include <stdexcept>

#include "acos_frontend.hpp"
#include "arch_fit.hpp"
#include "chebyshev.hpp"
#include "coeff_table.hpp"
#include "horner.hpp"

namespace brdf::arch {

// ---- pow-exact ------------------------------------------------------------------------------
// Stage i (0..9): r = n[i] ? round(r * p) : r, then p = round(p * p) (not in the last stage).
// p starts at t, r at 1.0, both Q1.20; every product is rounded back to Q1.20 by round_shift,
// as brdf_round does in the RTL. p, r <= 1.0, so no product exceeds 2^40.
std::uint32_t pow_core(std::int32_t t, int n) {
  std::int64_t p = std::int64_t{t} << (kPowFrac - kCos.frac);
  std::int64_t r = pow2(kPowFrac);
  for (int i = 0; i < kPowStages; ++i) {
    if ((n >> i) & 1) r = round_shift(r * p, kPowFrac);
    if (i + 1 < kPowStages) p = round_shift(p * p, kPowFrac);
  }
  return static_cast<std::uint32_t>(round_shift(r, kPowFrac - kOut.frac));
}

// ---- lyon -----------------------------------------------------------------------------------
// v = 1 - n*u/8 at Q1.17 (n*u at Q.14 read as Q.17 is the exact /8); v <= 0 gives 0; then three
// rounded squarings at Q1.17 and a final rounding to Q1.15.
std::uint32_t lyon_core(std::int32_t t, int n) {
  const std::int64_t u = kCosOne - t;
  const std::int64_t v = pow2(kLyonFrac) - u * n;
  if (v <= 0) return 0;
  const std::int64_t v2 = round_shift(v * v, kLyonFrac);
  const std::int64_t v4 = round_shift(v2 * v2, kLyonFrac);
  const std::int64_t v8 = round_shift(v4 * v4, kLyonFrac);
  return static_cast<std::uint32_t>(round_shift(v8, kLyonFrac - kOut.frac));
}

// ---- cheb-rom -------------------------------------------------------------------------------
const ChebCoef& cheb_coef(int n) {
  static const std::vector<ChebCoef> table = [] {
    std::vector<ChebCoef> t;
    const auto& b = b_table();
    for (int k = kNMin; k <= kNMax; ++k) {
      const Quadratic q = cheb_eq35(k, b[static_cast<std::size_t>(k - kNMin)]);
      const ChebCoef c{quantise(q.A, kCoefFrac), quantise(q.B, kCoefFrac), quantise(q.C, kCoefFrac)};
      auto fits = [](std::int64_t v, int w) { return v >= -pow2(w - 1) && v < pow2(w - 1); };
      if (!fits(c.a, kChebAWidth) || !fits(c.b, kChebBWidth) || !fits(c.c, kChebCWidth)) {
        throw std::logic_error("cheb-rom: coefficient of n = " + std::to_string(k) + " overflows its field");
      }
      t.push_back(c);
    }
    return t;
  }();
  return table[static_cast<std::size_t>(n - kNMin)];
}

// brdf_core's datapath (model/horner.hpp) with the ROM's A, B, C instead of the fits.
std::uint32_t cheb_core(std::int32_t t, int n) {
  const ChebCoef& co = cheb_coef(n);
  return horner_core(co.a, co.b, co.c, psi_of_cos(t), false);
}

// ---- schlick --------------------------------------------------------------------------------
std::uint32_t schlick_core(std::int32_t t, int n) {
  const std::uint64_t u = static_cast<std::uint64_t>(kCosOne - t);
  const std::uint64_t d = static_cast<std::uint64_t>(t) + u * static_cast<std::uint64_t>(n);
  const std::uint64_t num = (static_cast<std::uint64_t>(t) << kOut.frac) + (d >> 1);
  // Unsigned floor division, the RTL's '/': no rounding toward zero question for positives.
  return static_cast<std::uint32_t>(num / d);
}

// ---- Registry -------------------------------------------------------------------------------
namespace {
void paper_block(std::uint32_t n_code, std::int32_t cos_lo, std::uint64_t count, UnitResult* out) {
  for (std::uint64_t i = 0; i < count; ++i) out[i] = eval(cos_lo + static_cast<std::int32_t>(i), n_code);
}

// exp2log2 configuration I behind the shell, with its own input width.
template <std::size_t I>
void e2l_block(std::uint32_t n_code, std::int32_t cos_lo, std::uint64_t count, UnitResult* out) {
  const E2lDerived& d = e2l_derived(I);
  const auto one = static_cast<std::int32_t>(pow2(d.cos_frac));
  for (std::uint64_t i = 0; i < count; ++i) {
    const Conditioned c = condition(cos_lo + static_cast<std::int32_t>(i), n_code, one);
    out[i] = {c.zero ? 0u : e2l_eval(d, c.t, c.n), c.flags};
  }
}
template <std::size_t I>
UnitResult e2l_vector(std::int32_t cos_code, std::uint32_t n_code) {
  UnitResult r;
  e2l_block<I>(n_code, cos_code, 1, &r);
  return r;
}

ArchInfo e2l_info(std::size_t i, VectorEval ev, BlockEval bl) {
  const E2lDerived& d = e2l_derived(i);
  const E2lConfig& c = d.cfg;
  ArchInfo a{e2l_name(i),
             "input " + std::to_string(c.cos_width) + " bits, " + std::to_string(1 << c.log_bits) + "/" +
                 std::to_string(1 << c.exp_bits) + "-entry log2/exp2 tables, Q." + std::to_string(c.frac),
             e2l_module_prefix(i) + "_unit",
             "exp2(n log2 t), GPU special-function style",
             kE2lStages,
             1,
             {{d.ldiff_w, d.log_rest, 1}, {kNWidth, d.l_w, 1}, {d.ediff_w, d.exp_rest, 1}},
             d.table_bits,
             ev,
             bl};
  a.cos_width = c.cos_width;
  a.family = "exp2log2";
  a.knobs = {{"cos_width", c.cos_width}, {"log_bits", c.log_bits}, {"exp_bits", c.exp_bits}, {"frac", c.frac}};
  a.filelist = "arch/" + e2l_rtl_dir(i) + a.top + ".f";
  return a;
}

template <std::size_t... I>
void add_e2l(std::vector<ArchInfo>& v, std::index_sequence<I...>) {
  (v.push_back(e2l_info(I, &e2l_vector<I>, &e2l_block<I>)), ...);
}
}  // namespace

const std::vector<ArchInfo>& all() {
  static const std::vector<ArchInfo> v = [] {
  std::vector<ArchInfo> v = {
      {"paper", "eq. fits A(n), B(n), C = 1; 448-entry arccos", "brdf_unit",
       "the paper's parabola in psi behind an interpolated arccos", kLatencyCycles, 1,
       // acos diff*frac, A1*n (constant), slope*n, A*psi, h1*psi
       {{15, 8, 1}, {26, 10, 1}, {22, 10, 1}, {26, 19, 1}, {30, 19, 1}},
       // arccos ROM (448 x (21 + 15)) + B(n) table (4 x 2 x 22)
       std::int64_t{kAcosEntries} * (21 + 15) + kBIntervals * 2 * 22, &brdf::eval, &paper_block},
      {"pow-exact", "Q1.20 intermediates, LSB-first square and multiply", "brdf_pow_unit",
       "t^n by repeated squaring, one stage per bit of n", kPowStages, 1,
       {{21, 21, 2 * kPowStages - 1}}, 0, &shell_eval<pow_core>, &shell_block<pow_core>},
      {"cheb-rom", "exact eq. 3.5 A, B, C per n (1000-entry ROM); 448-entry arccos",
       "brdf_cheb_unit", "the paper's parabola with per-n Chebyshev coefficients", kChebStages, 1,
       {{15, 8, 1}, {26, 19, 1}, {30, 19, 1}},
       std::int64_t{kAcosEntries} * (21 + 15) +
           std::int64_t{kNMax} * (kChebAWidth + kChebBWidth + kChebCWidth),
       &shell_eval<cheb_core>, &shell_block<cheb_core>},
      {"schlick", "one 30/25-bit divider, rounded to nearest", "brdf_schlick_unit",
       "Schlick 1994: t / (n - n t + t)", kSchlickStages, 1, {{10, 14, 1}}, 0,
       &shell_eval<schlick_core>, &shell_block<schlick_core>},
      {"lyon", "g = 8, Q1.17 squarings", "brdf_lyon_unit",
       "Lyon 1993: (1 - (n/8)(1 - t))^8", kLyonStages, 1, {{10, 14, 1}, {18, 18, 3}}, 0,
       &shell_eval<lyon_core>, &shell_block<lyon_core>},
      // minimax and segmented (model/arch_fit.hpp): cheb-rom's datapath with other per-n tables.
      {"minimax", "per-n A, B, C of least max error on [0, pi/2], vertex rule; 448-entry arccos",
       "brdf_mmx_unit", "per-n minimax parabola, 0 past its vertex", kChebStages, 1,
       // acos diff*frac, A*psi, h1*psi (the vertex rule adds an adder, no multiplier)
       {{15, 8, 1}, {26, 19, 1}, {30, 19, 1}},
       std::int64_t{kAcosEntries} * (21 + 15) +
           std::int64_t{kNMax} * (kChebAWidth + kChebBWidth + kChebCWidth),
       &shell_eval<mmx_core>, &shell_block<mmx_core>},
      {"segmented", "paper parabola to psi1(n), C1 tail K (psi_e - psi)^2; 448-entry arccos",
       "brdf_seg_unit", "the paper's parabola with a fitted C1 quadratic tail", kChebStages, 1,
       // acos diff*frac, A*x (or K*x), h1*x: the tail reuses both Horner multipliers
       {{15, 8, 1}, {26, 19, 1}, {30, 19, 1}},
       std::int64_t{kAcosEntries} * (21 + 15) + std::int64_t{kNMax} * kSegEntryBits,
       &shell_eval<seg_core>, &shell_block<seg_core>},
  };
  // exp2log2 (the default) third, its knob configurations last.
  std::vector<ArchInfo> e2l;
  add_e2l(e2l, std::make_index_sequence<kE2lConfigCount>{});
  v.insert(v.begin() + 2, e2l.front());
  v.insert(v.end(), e2l.begin() + 1, e2l.end());
  return v;
  }();
  return v;
}

const ArchInfo* find(const std::string& name) {
  for (const ArchInfo& a : all()) {
    if (a.name == name) return &a;
  }
  return nullptr;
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

// ---- Generated RTL --------------------------------------------------------------------------
static std::string cheb_rom_sv() {
  std::ostringstream s;
  s << "// GENERATED by `brdfsim gen-arch-rtl` from model/arch.cpp (eq. 3.5 on [0, b(n)], b(n) from\n"
    << "// model/b_table.inc). Do not edit: change the model and regenerate.\n//\n"
    << "// brdf_cheb_rom: A, B, C of the exact eq. 3.5 parabola for each n, Q.16 signed.\n"
    << "// Combinational. n outside 1..1000 gives 0 (the shell clamps n first).\n"
    << "module brdf_cheb_rom (\n"
    << "  input  logic [9:0]  n_i,  /// specular exponent, 1..1000\n"
    << "  output logic [" << kChebAWidth - 1 << ":0] a_o,  /// A, Q.16 signed\n"
    << "  output logic [" << kChebBWidth - 1 << ":0] b_o,  /// B, Q.16 signed\n"
    << "  output logic [" << kChebCWidth - 1 << ":0] c_o   /// C, Q.16 signed\n"
    << ");\n  always_comb begin\n    case (n_i)\n";
  auto lit = [](std::int64_t v, int w) {
    return std::to_string(w) + "'h" + [&] {
      std::ostringstream h;
      h << std::hex << (static_cast<std::uint64_t>(v) & ((std::uint64_t{1} << w) - 1));
      return h.str();
    }();
  };
  for (int n = kNMin; n <= kNMax; ++n) {
    const ChebCoef& c = cheb_coef(n);
    s << "      10'd" << n << ": begin a_o = " << lit(c.a, kChebAWidth) << "; b_o = " << lit(c.b, kChebBWidth)
      << "; c_o = " << lit(c.c, kChebCWidth) << "; end\n";
  }
  s << "      default: begin a_o = '0; b_o = '0; c_o = '0; end\n    endcase\n  end\nendmodule\n";
  return s.str();
}

std::vector<std::pair<std::string, std::string>> generated_rtl() {
  std::vector<std::pair<std::string, std::string>> files = {{"brdf_cheb_rom.sv", cheb_rom_sv()}};
  files.push_back({"brdf_mmx_rom.sv", mmx_rom_sv()});
  files.push_back({"brdf_seg_rom.sv", seg_rom_sv()});
  for (std::size_t i = 0; i < kE2lConfigCount; ++i) {
    for (auto& f : e2l_rtl(i)) files.push_back(std::move(f));
  }
  return files;
}

}  // namespace brdf::arch
