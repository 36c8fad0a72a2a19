#include "arch.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "acos_frontend.hpp"
#include "chebyshev.hpp"
#include "coeff_table.hpp"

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

// ---- exp2log2 -------------------------------------------------------------------------------
std::int64_t e2l_log_entry(int i) {
  return quantise(std::log2(1.0 + static_cast<double>(i) / kE2lEntries), kE2lTabFrac);
}
std::int64_t e2l_exp_entry(int i) {
  return quantise(std::exp2(static_cast<double>(i) / kE2lEntries), kE2lTabFrac);
}

namespace {
struct E2lTables {
  std::int64_t log[kE2lEntries + 1];
  std::int64_t exp[kE2lEntries + 1];
  E2lTables() {
    for (int i = 0; i <= kE2lEntries; ++i) log[i] = e2l_log_entry(i), exp[i] = e2l_exp_entry(i);
  }
};
const E2lTables& e2l_tables() {
  static const E2lTables t;
  return t;
}
int msb_index(std::uint32_t x) { return 31 - __builtin_clz(x); }
}  // namespace

// Stage 1: t = 2^e * (1 + f), f Q0.14; log2 t = e + log[idx] + round((log[idx+1]-log[idx])*r / 2^8)
// Stage 2: y = n * log2 t (Q.20, <= 0)
// Stage 3: y = yi + yf (yi = floor); 2^yf by the exp table, shifted right by -yi, rounded.
std::uint32_t e2l_core(std::int32_t t, int n) {
  const E2lTables& tab = e2l_tables();
  const int p = msb_index(static_cast<std::uint32_t>(t));  // 0..14
  const int e = p - kCos.frac;                              // -14..0
  const std::int64_t f = (std::int64_t{t} << (kCos.frac - p)) & (pow2(kCos.frac) - 1);
  const int li = static_cast<int>(f >> kE2lLogInterpBits);
  const std::int64_t lr = f & (pow2(kE2lLogInterpBits) - 1);
  const std::int64_t lm =
      tab.log[li] + round_shift((tab.log[li + 1] - tab.log[li]) * lr, kE2lLogInterpBits);
  const std::int64_t l = std::int64_t{e} * pow2(kE2lTabFrac) + lm;
  const std::int64_t y = l * n;
  const std::int64_t yi = y >> kE2lTabFrac;  // floor
  if (yi < kE2lMinExp) return 0;
  const std::int64_t yf = y & (pow2(kE2lTabFrac) - 1);
  const int ei = static_cast<int>(yf >> kE2lExpInterpBits);
  const std::int64_t er = yf & (pow2(kE2lExpInterpBits) - 1);
  const std::int64_t e2 =
      tab.exp[ei] + round_shift((tab.exp[ei + 1] - tab.exp[ei]) * er, kE2lExpInterpBits);
  const int shift = kE2lTabFrac - kOut.frac - static_cast<int>(yi);  // 5..22
  return static_cast<std::uint32_t>(round_shift(e2, shift));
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

// brdf_core's datapath with the ROM's A, B, C instead of the fits (same widths and roundings):
// s1 = A*psi + B*2^17, h1 = round(s1, 13), s2 = h1*psi + C*2^21, f = round(s2, 22), clamp.
std::uint32_t cheb_core(std::int32_t t, int n) {
  const std::int64_t psi = acos_psi_code(static_cast<std::uint32_t>(kCosOne - t) & ((1u << kUWidth) - 1));
  const ChebCoef& co = cheb_coef(n);
  const std::int64_t s1 = co.a * psi + co.b * pow2(kPsi.frac);
  const std::int64_t h1 = round_shift(s1, kS1Frac - kH1Frac);
  const std::int64_t s2 = h1 * psi + co.c * pow2(kS2Frac - kCoefFrac);
  const std::int64_t f = round_shift(s2, kS2Frac - kOut.frac);
  return static_cast<std::uint32_t>(clamp_i64(f, 0, kOutOne));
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
std::int64_t e2l_table_bits();
}  // namespace

const std::vector<ArchInfo>& all() {
  static const std::vector<ArchInfo> v = {
      {"paper", "eq. fits A(n), B(n), C = 1; 448-entry arccos", "brdf_unit",
       "the paper's parabola in psi behind an interpolated arccos", kLatencyCycles, 1,
       // acos diff*frac, A1*n (constant), slope*n, A*psi, h1*psi
       {{15, 8, 1}, {26, 10, 1}, {22, 10, 1}, {26, 19, 1}, {30, 19, 1}},
       // arccos ROM (448 x (21 + 15)) + B(n) table (4 x 2 x 22)
       std::int64_t{kAcosEntries} * (21 + 15) + kBIntervals * 2 * 22, &brdf::eval, &paper_block},
      {"pow-exact", "Q1.20 intermediates, LSB-first square and multiply", "brdf_pow_unit",
       "t^n by repeated squaring, one stage per bit of n", kPowStages, 1,
       {{21, 21, 2 * kPowStages - 1}}, 0, &shell_eval<pow_core>, &shell_block<pow_core>},
      {"exp2log2", std::to_string(kE2lEntries) + "-entry log2 and exp2 tables, linear interp.",
       "brdf_e2l_unit", "exp2(n log2 t), GPU special-function style", kE2lStages, 1,
       {{15, kE2lLogInterpBits, 1}, {10, 25, 1}, {15, kE2lExpInterpBits, 1}}, e2l_table_bits(),
       &shell_eval<e2l_core>, &shell_block<e2l_core>},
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
  };
  return v;
}

namespace {
// Base and difference ROMs of both tables, at the widths the generator writes.
std::int64_t e2l_table_bits() {
  std::int64_t lbase = 0, ldiff = 0, ebase = 0, ediff = 0;
  for (int i = 0; i < kE2lEntries; ++i) {
    lbase = std::max(lbase, e2l_log_entry(i));
    ldiff = std::max(ldiff, e2l_log_entry(i + 1) - e2l_log_entry(i));
    ebase = std::max(ebase, e2l_exp_entry(i));
    ediff = std::max(ediff, e2l_exp_entry(i + 1) - e2l_exp_entry(i));
  }
  return std::int64_t{kE2lEntries} * (bits_unsigned(lbase) + bits_unsigned(ldiff) +
                                      bits_unsigned(ebase) + bits_unsigned(ediff));
}
}  // namespace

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
namespace {
// A base + difference ROM as a generated case in always_comb (the subset all three tools take).
std::string rom_sv(const std::string& module, const std::string& what, std::int64_t (*entry)(int)) {
  std::int64_t bmax = 0, dmax = 0;
  for (int i = 0; i < kE2lEntries; ++i) {
    bmax = std::max(bmax, entry(i));
    dmax = std::max(dmax, entry(i + 1) - entry(i));
  }
  const int bw = bits_unsigned(bmax), dw = bits_unsigned(dmax);
  std::ostringstream s;
  s << "// GENERATED by `brdfsim gen-arch-rtl` from model/arch.cpp. Do not edit: change the model\n"
    << "// and regenerate.\n//\n"
    << "// " << module << ": " << what << ", " << kE2lEntries << " segments. base_o = T[idx_i], "
    << "diff_o = T[idx_i + 1] - T[idx_i],\n// both Q.20 unsigned. Combinational.\n"
    << "module " << module << " (\n"
    << "  input  logic [" << kE2lIndexBits - 1 << ":0] idx_i,   /// segment\n"
    << "  output logic [" << bw - 1 << ":0] base_o,  /// T[idx], Q.20\n"
    << "  output logic [" << dw - 1 << ":0] diff_o   /// T[idx + 1] - T[idx], Q.20\n"
    << ");\n  always_comb begin\n    case (idx_i)\n";
  for (int i = 0; i < kE2lEntries; ++i) {
    s << "      " << kE2lIndexBits << "'d" << i << ": begin base_o = " << bw << "'d" << entry(i)
      << "; diff_o = " << dw << "'d" << entry(i + 1) - entry(i) << "; end\n";
  }
  s << "      default: begin base_o = '0; diff_o = '0; end\n    endcase\n  end\nendmodule\n";
  return s.str();
}
}  // namespace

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
  return {{"brdf_cheb_rom.sv", cheb_rom_sv()},
          {"brdf_e2l_log_rom.sv", rom_sv("brdf_e2l_log_rom", "log2(1 + i/64)", &e2l_log_entry)},
          {"brdf_e2l_exp_rom.sv", rom_sv("brdf_e2l_exp_rom", "2^(i/64)", &e2l_exp_entry)}};
}

}  // namespace brdf::arch
