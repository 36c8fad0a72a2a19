#include "correct.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "faithful.hpp"
#include "fixed.hpp"
#include "nearest.hpp"

namespace brdf::arch {

namespace {
// g''' from the series: every coefficient is positive, so on [a, b] it is largest at b.
long double g_d3(long double, long double b) {
  long double s = 0, p = 1;  // p = b^(k - 3)
  for (int k = 3; k < 400; ++k, p *= b)
    s += static_cast<long double>(k) * (k - 1) * (k - 2) * p / (k + 1);
  return s / kLn2;
}
long double exp2_d3(long double, long double b) { return kLn2 * kLn2 * kLn2 * std::exp2(b); }

// The tie rule: t^n is exactly on a midpoint iff t = 2^a x odd with a = F - 16/n.
void tie_rule(CorDerived& d) {
  for (int n = 1; n <= 16; n *= 2) {
    if (16 / n <= d.cos_frac) d.tie_n.push_back(n), d.tie_a.push_back(d.cos_frac - 16 / n);
  }
}

bool is_tie(const CorDerived& d, std::int32_t t, int n) {
  for (std::size_t i = 0; i < d.tie_n.size(); ++i) {
    if (n == d.tie_n[i])
      return (t & ((std::int32_t{2} << d.tie_a[i]) - 1)) == (std::int32_t{1} << d.tie_a[i]);
  }
  return false;
}

// |l - (-log2 t)| for every t, the error of stages 1-2 (long double's log2 within 2^-60 relative).
std::vector<long double> l_errors(const CorDerived& d) {
  const std::int32_t one = static_cast<std::int32_t>(pow2(d.cos_frac));
  std::vector<long double> err(one + 1, 0);
  const long double lsb = std::ldexp(1.0L, -(d.cfg.frac + kFaiGuard));
  for (std::int32_t t = 1; t < one; ++t) {
    const long double lam = -std::log2(std::ldexp(static_cast<long double>(t), -d.cos_frac));
    err[t] = std::fabs(cor_trace(d, t, 1).l * lsb - lam) + lam * 0x1p-60L;
  }
  return err;
}

// eps: |v - t^n| <= 2^-n lam ((2^dL - 1) + 2^dL exp_abs), dL = n |dl| + 2^-(Q+1) bounding
// |L - n lam|, since 2^yi <= 2^-L. Evaluated in double with 2^-30 of relative slack.
void bound_eps(CorDerived& d, const std::vector<long double>& lerr) {
  CorBound& b = d.bound;
  const std::int32_t one = static_cast<std::int32_t>(pow2(d.cos_frac));
  for (std::int32_t t = 1; t < one; ++t) {
    const double lam = -std::log2(std::ldexp(static_cast<double>(t), -d.cos_frac));
    const double rel = static_cast<double>(lerr[t]) / lam;
    if (rel > b.l_rel) b.l_rel = rel, b.l_rel_at = t;
  }
  for (std::int32_t t = 1; t <= one; ++t) {
    const double tt = std::ldexp(static_cast<double>(t), -d.cos_frac);
    double p = 1;  // t^n, within n 2^-53 relative (covered by the slack)
    for (int n = kNMin; n <= kNMax; ++n) {
      p *= tt;
      // Past t^n < 2^-40 the bound is below 2^-40 x (a factor under 2): never the maximum.
      if (p < 0x1p-40) break;
      const double dl = n * static_cast<double>(lerr[t]) + b.l_round;
      const double e =
          p * (std::expm1(dl * std::log(2.0)) + std::exp2(dl) * b.exp_abs) * (1 + 0x1p-30);
      if (e > b.eps) b.eps = e, b.eps_at_t = t, b.eps_at_n = n;
    }
  }
}

// The exception table: every non-tie input within eps of a midpoint, from exact arithmetic; the
// closest of the others for the margin. Throws std::logic_error when a tie escapes the rule.
void exceptions(CorDerived& d) {
  const int f = d.cos_frac;
  const double eps_lsb = d.bound.eps * 32768.0;
  const double look = 4 * eps_lsb;
  double closest = 1;
  const std::int64_t one = pow2(f);
  for (std::int64_t k = 1; k < one; ++k) {
    const double tt = std::ldexp(static_cast<double>(k), -f);
    double p = 1;
    for (int n = kNMin; n <= kNMax; ++n) {
      p *= tt;  // n factors, n - 1 roundings: nearest_bound_lsb applies
      if (p < 0x1p-100) break;
      const double y = p * 32768.0;
      const double est = std::fabs(y - std::floor(y) - 0.5);
      if (est > look + nearest_bound_lsb(p, n)) continue;
      const MidpointDistance m = midpoint_distance(k, n, f);
      const auto t32 = static_cast<std::int32_t>(k);
      if (m.tie != is_tie(d, t32, n)) {
        throw std::logic_error("correct: tie rule wrong at t=" + std::to_string(k) +
                               " n=" + std::to_string(n));
      }
      if (m.tie) continue;
      if (m.lsb <= eps_lsb * (1 + 0x1p-20)) {
        const std::uint32_t c = nearest_code_exact(k, n, f);
        d.table.push_back({t32, n, y < static_cast<double>(c), m.lsb});
      } else {
        closest = std::min(closest, m.lsb);
      }
    }
  }
  std::sort(d.table.begin(), d.table.end(), [](const CorException& a, const CorException& b) {
    return a.n != b.n ? a.n < b.n : a.t < b.t;
  });
  d.bound.margin_is_floor = closest > look;
  d.bound.closest_outside =
      (d.bound.margin_is_floor ? look - nearest_bound_lsb(1, kNMax) : closest) / 32768.0;
}

}  // namespace

std::string cor_tag(const E2lConfig& c) { return e2l_tag(c); }

CorDerived cor_derive(const E2lConfig& c) {
  auto bad = [&](const std::string& why) {
    return std::invalid_argument("correct configuration " + cor_tag(c) + ": " + why);
  };
  if (c.cos_width < kFaiGuard + 2 || c.cos_width > 18) throw bad("input width must be 12..18 bits");
  if (c.frac < 24 || c.frac > 38) throw bad("fraction bits must be 24..38");
  CorDerived d;
  d.cfg = c;
  d.cos_frac = c.cos_width - 2;
  const int f = d.cos_frac, q = c.frac;
  if (c.log_bits < 1 || c.log_bits > f - 2) throw bad("g index bits must be 1..F-2");
  if (c.exp_bits < 1 || c.exp_bits > 12) throw bad("exp index bits must be 1..12");
  d.g_rest = f - 1 - c.log_bits;
  const std::string what = "correct configuration " + cor_tag(c);
  d.g = quad_fit(fai_g, g_d3, 0, std::ldexp(1.0L, -(c.log_bits + 1)), c.log_bits, d.g_rest, q,
                 what);
  d.exp = quad_fit([](long double u) { return std::exp2(u); }, exp2_d3, 0,
                   std::ldexp(1.0L, -c.exp_bits), c.exp_bits, q - c.exp_bits, q, what);
  d.g_w = d.g.c0_w + 1;  // c0 + the interpolated rest
  d.l_w = bits_unsigned(std::int64_t{f + 1} << (q + kFaiGuard));
  d.y_w = bits_signed(std::int64_t{kNMax} * (f + 1) * pow2(q));
  auto inner_w = [](const QuadTable& t) { return std::max(t.c1_w, t.c2_w) + 1; };
  if ((f - 1) + d.g_w > 62 || kNWidth + d.l_w > 62 || inner_w(d.exp) + d.exp.rest > 62 ||
      d.exp.c2_w + d.exp.rest > 62) {
    throw bad("a product needs more than 62 bits");
  }
  tie_rule(d);
  d.bound.exp_abs = std::ldexp(d.exp.bound, -q);
  d.bound.l_round = std::ldexp(1.0, -(q + 1));
  bound_eps(d, l_errors(d));
  if (d.bound.eps >= 0x1p-17)
    throw bad("the approximation is not accurate enough for an exception table");
  exceptions(d);
  d.key_bits = (f + 1) + kNWidth + 1;
  d.table_bits = d.g.table_bits() + d.exp.table_bits() +
                 static_cast<std::int64_t>(d.table.size()) * d.key_bits;
  return d;
}

const CorDerived& cor_derived(const E2lConfig& c) {
  return derived_once<CorDerived, &cor_derive>(c);
}

CorTrace cor_trace(const CorDerived& d, std::int32_t t, int n) {
  const int f = d.cos_frac, q = d.cfg.frac;
  CorTrace r{};
  const FaiSplit sp = fai_split(t, f);
  r.e = sp.e;
  r.x = sp.x;
  r.g = quad_eval(d.g, static_cast<std::size_t>(r.x >> d.g_rest), r.x & (pow2(d.g_rest) - 1));
  r.l = (std::int64_t{r.e} << (q + kFaiGuard)) + round_shift(r.x * r.g, f - kFaiGuard);
  r.big_l = round_shift(r.l * n, kFaiGuard);
  const std::int64_t y = -r.big_l;
  r.yi = static_cast<int>(y >> q);
  if (r.yi < kE2lMinExp) return r;  // 2^y < 2^-17 rounds to 0
  const std::int64_t yf = y & (pow2(q) - 1);
  r.e2 = quad_eval(d.exp, static_cast<std::size_t>(yf >> d.exp.rest), yf & (pow2(d.exp.rest) - 1));
  const int shift = q - kOut.frac - r.yi;
  r.tie = is_tie(d, t, n);
  const auto at =
      std::lower_bound(d.table.begin(), d.table.end(), std::make_pair(n, t),
                       [](const CorException& e, const std::pair<int, std::int32_t>& k) {
                         return e.n != k.first ? e.n < k.first : e.t < k.second;
                       });
  r.hit = at != d.table.end() && at->n == n && at->t == t;
  const auto up = r.tie ? 1 : r.hit ? (at->up ? 1 : 0) : (r.e2 >> (shift - 1)) & 1;
  r.spec = static_cast<std::uint32_t>((r.e2 >> shift) + up);
  return r;
}

std::uint32_t cor_eval(const CorDerived& d, std::int32_t t, int n) {
  return cor_trace(d, t, n).spec;
}

}  // namespace brdf::arch
