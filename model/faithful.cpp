#include "faithful.hpp"

#include <cmath>
#include <stdexcept>

#include "fixed.hpp"

namespace brdf::arch {

long double fai_g(long double x) {
  return x == 0 ? 1 / kLn2 : -std::log1p(-x) / (x * kLn2);
}

std::string fai_tag(const E2lConfig& c) { return e2l_tag(c); }

FaiDerived fai_derive(const E2lConfig& c) {
  auto bad = [&](const std::string& why) {
    return std::invalid_argument("faithful configuration " + fai_tag(c) + ": " + why);
  };
  // F >= guard: x g (Q.(F + Q)) is rounded to Q.(Q + guard) by a right shift.
  if (c.cos_width < kFaiGuard + 2 || c.cos_width > 24) throw bad("input width must be 12..24 bits");
  if (c.frac < kOut.frac + 1 || c.frac > 26) throw bad("fraction bits must be 16..26");
  FaiDerived d;
  d.cfg = c;
  d.cos_frac = c.cos_width - 2;
  if (c.log_bits < 1 || c.log_bits > d.cos_frac - 2) throw bad("g index bits must be 1..F-2");
  d.g_rest = d.cos_frac - 1 - c.log_bits;
  const int gn = 1 << c.log_bits;
  for (int i = 0; i <= gn; ++i)
    d.g.push_back(quantise(static_cast<double>(fai_g(std::ldexp(i, -(c.log_bits + 1)))), c.frac));
  std::int64_t gmax = 0, dmax = 0;
  for (int i = 0; i < gn; ++i)
    gmax = std::max(gmax, d.g[i]), dmax = std::max(dmax, d.g[i + 1] - d.g[i]);
  d.gbase_w = bits_unsigned(gmax);
  d.gdiff_w = bits_unsigned(dmax);
  d.exp = exp2_table(c.exp_bits, c.frac, "faithful configuration " + fai_tag(c));
  d.g_w = std::max(d.gbase_w, d.gdiff_w) + 1;  // base + rounded interpolation
  // l <= F + x g < F + 1; L = n l <= NMax (F + 1).
  d.l_w = bits_unsigned(std::int64_t{d.cos_frac + 1} << (c.frac + kFaiGuard));
  d.y_w = bits_signed(std::int64_t{kNMax} * (d.cos_frac + 1) * pow2(c.frac));
  d.table_bits = std::int64_t{gn} * (d.gbase_w + d.gdiff_w) +
                 (std::int64_t{1} << c.exp_bits) * (d.exp.base_w + d.exp.diff_w);
  if (kNWidth + d.l_w > 62) throw bad("n * l needs more than 62 bits");
  return d;
}

const FaiDerived& fai_derived(const E2lConfig& c) {
  return derived_once<FaiDerived, &fai_derive>(c);
}

FaiSplit fai_split(std::int32_t t, int f) {
  // m = t * 2^e in (1/2, 1]: the leading one of t - 1 sits one bit below m's (t = 1: e = F).
  const int e = t == 1 ? f : f - 1 - leading_one(static_cast<std::uint32_t>(t - 1));
  return {e, pow2(f) - (std::int64_t{t} << e)};  // 1 - m, exact
}

FaiTrace fai_trace(const FaiDerived& d, std::int32_t t, int n) {
  const int f = d.cos_frac, q = d.cfg.frac;
  FaiTrace r{};
  const FaiSplit sp = fai_split(t, f);
  r.e = sp.e;
  r.x = sp.x;
  r.gi = static_cast<std::size_t>(r.x >> d.g_rest);
  r.gr = r.x & (pow2(d.g_rest) - 1);
  r.g = lerp(d.g, r.gi, r.gr, d.g_rest);
  r.l = (std::int64_t{r.e} << (q + kFaiGuard)) + round_shift(r.x * r.g, f - kFaiGuard);
  r.big_l = round_shift(r.l * n, kFaiGuard);
  r.spec = exp2_out(d.exp, -r.big_l);
  return r;
}

std::uint32_t fai_eval(const FaiDerived& d, std::int32_t t, int n) {
  return fai_trace(d, t, n).spec;
}

}  // namespace brdf::arch
