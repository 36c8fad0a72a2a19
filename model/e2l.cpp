#include "e2l.hpp"

#include <cmath>
#include <stdexcept>

#include "fixed.hpp"

namespace brdf::arch {

namespace {
std::int64_t max_of(const std::vector<std::int64_t>& t, bool diff) {
  std::int64_t m = 0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) m = std::max(m, diff ? t[i + 1] - t[i] : t[i]);
  return m;
}
}  // namespace

E2lDerived e2l_derive(const E2lConfig& c) {
  auto bad = [&](const std::string& why) {
    return std::invalid_argument("exp2log2 configuration " + e2l_tag(c) + ": " + why);
  };
  if (c.cos_width < 8 || c.cos_width > 24) throw bad("input width must be 8..24 bits");
  if (c.frac < kOut.frac + 1 || c.frac > 30) throw bad("fraction bits must be 16..30");
  E2lDerived d;
  d.cfg = c;
  d.cos_frac = c.cos_width - 2;
  if (c.log_bits < 1 || c.log_bits >= d.cos_frac) throw bad("log index bits must be 1..F-1");
  d.p_bits = bits_unsigned(d.cos_frac);
  d.log_rest = d.cos_frac - c.log_bits;
  const int ln = 1 << c.log_bits;
  for (int i = 0; i <= ln; ++i) d.log.push_back(quantise(std::log2(1.0 + double(i) / ln), c.frac));
  d.exp = exp2_table(c.exp_bits, c.frac, "exp2log2 configuration " + e2l_tag(c));
  d.lbase_w = bits_unsigned(max_of(d.log, false));
  d.ldiff_w = bits_unsigned(max_of(d.log, true));
  d.l_w = bits_signed(std::int64_t{d.cos_frac} * pow2(c.frac));
  d.y_w = bits_signed(std::int64_t{kNMax} * d.cos_frac * pow2(c.frac));
  d.shift_w = bits_unsigned(c.frac + 2);
  d.table_bits = std::int64_t{ln} * (d.lbase_w + d.ldiff_w) +
                 (std::int64_t{1} << c.exp_bits) * (d.exp.base_w + d.exp.diff_w);
  if (d.y_w > 62) throw bad("n * log2 t needs more than 62 bits");
  return d;
}

Exp2Table exp2_table(int bits, int frac, const std::string& what) {
  if (bits < 1 || bits >= frac)
    throw std::invalid_argument(what + ": exp index bits must be 1..frac-1");
  Exp2Table t{bits, frac, frac - bits, 0, 0, {}};
  for (int i = 0; i <= (1 << bits); ++i)
    t.v.push_back(quantise(std::exp2(std::ldexp(i, -bits)), frac));
  t.base_w = bits_unsigned(max_of(t.v, false));
  t.diff_w = bits_unsigned(max_of(t.v, true));
  return t;
}

std::int64_t exp2_frac(const Exp2Table& t, std::int64_t yf) {
  const auto ei = static_cast<std::size_t>(yf >> t.rest);
  const std::int64_t er = yf & (pow2(t.rest) - 1);
  return lerp(t.v, ei, er, t.rest);
}

std::uint32_t exp2_out(const Exp2Table& t, std::int64_t y) {
  const int q = t.frac;
  const std::int64_t yi = y >> q;  // floor
  if (yi < kE2lMinExp) return 0;
  const std::int64_t e2 = exp2_frac(t, y & (pow2(q) - 1));
  return static_cast<std::uint32_t>(round_shift(e2, q - kOut.frac - static_cast<int>(yi)));
}

std::string e2l_tag(const E2lConfig& c) {
  return "w" + std::to_string(c.cos_width) + "-l" + std::to_string(c.log_bits) + "-e" +
         std::to_string(c.exp_bits) + "-f" + std::to_string(c.frac);
}

const E2lDerived& e2l_derived(const E2lConfig& c) {
  return derived_once<E2lDerived, &e2l_derive>(c);
}

// Stage 1: t = 2^e (1 + f), f Q0.F; log2 t = e + log[idx] + round(dlog * rest / 2^log_rest)
// Stage 2: y = n * log2 t (Q.frac, <= 0)
// Stage 3: exp2_out(y).
std::uint32_t e2l_eval(const E2lDerived& d, std::int32_t t, int n) {
  const int q = d.cfg.frac;
  const int p = leading_one(static_cast<std::uint32_t>(t));  // 0..F
  const int e = p - d.cos_frac;                            // -F..0
  const std::int64_t f = (std::int64_t{t} << (d.cos_frac - p)) & (pow2(d.cos_frac) - 1);
  const auto li = static_cast<std::size_t>(f >> d.log_rest);
  const std::int64_t lr = f & (pow2(d.log_rest) - 1);
  const std::int64_t lm = lerp(d.log, li, lr, d.log_rest);
  return exp2_out(d.exp, (std::int64_t{e} * pow2(q) + lm) * n);
}

}  // namespace brdf::arch
