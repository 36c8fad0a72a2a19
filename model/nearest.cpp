#include "nearest.hpp"

#include <gmp.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace brdf {
namespace {

constexpr int kOutFrac = 15;  // Q1.15 (formats.hpp's kOut); the rounding grid's scale

thread_local std::uint64_t exact_calls = 0;

// One mpz_t for the thread, reused: k^n has up to frac * 1000 bits.
struct Mpz {
  Mpz() { mpz_init(v); }
  ~Mpz() { mpz_clear(v); }
  Mpz(const Mpz&) = delete;
  Mpz& operator=(const Mpz&) = delete;
  mpz_t v;
};

void check(std::int64_t k, int n, int frac) {
  if (frac < 1 || frac > 24 || n < 1 || k > (std::int64_t{1} << 30)) {
    throw std::invalid_argument("nearest: bad input k=" + std::to_string(k) +
                                " n=" + std::to_string(n) + " frac=" + std::to_string(frac));
  }
}

// x = k^n, and the shift s that takes it to the output grid: t^n * 2^15 = x / 2^s.
int power(mpz_t x, std::int64_t k, int n, int frac) {
  ++exact_calls;
  mpz_ui_pow_ui(x, static_cast<unsigned long>(k), static_cast<unsigned long>(n));
  return frac * n - kOutFrac;
}

}  // namespace

std::uint32_t nearest_code_exact(std::int64_t k, int n, int frac) {
  check(k, n, frac);
  if (k <= 0) return 0;
  if (k >= (std::int64_t{1} << frac)) return 1u << kOutFrac;
  thread_local Mpz x;
  const int s = power(x.v, k, n, frac);
  if (s <= 0) {
    mpz_mul_2exp(x.v, x.v, static_cast<mp_bitcnt_t>(-s));  // on the grid already
  } else {
    // floor(x / 2^s + 1/2) = (x + 2^(s-1)) >> s: ties go up.
    thread_local Mpz half;
    mpz_set_ui(half.v, 0);
    mpz_setbit(half.v, static_cast<mp_bitcnt_t>(s - 1));
    mpz_add(x.v, x.v, half.v);
    mpz_fdiv_q_2exp(x.v, x.v, static_cast<mp_bitcnt_t>(s));
  }
  return static_cast<std::uint32_t>(mpz_get_ui(x.v));
}

std::uint32_t nearest_code(std::int64_t k, int n, int frac) {
  check(k, n, frac);
  if (k <= 0) return 0;
  if (k >= (std::int64_t{1} << frac)) return 1u << kOutFrac;
  return nearest_code(k, n, frac, nearest_estimate(k, n, frac));
}

double nearest_estimate(std::int64_t k, int n, int frac) {
  const double t = std::ldexp(static_cast<double>(k), -frac);
  // t^n < 2^-99 (log2's error is far below the margin) rounds to 0, half an LSB being 2^-16;
  // above it no partial product t^m (m <= n) is subnormal, as the bound needs.
  if (static_cast<double>(n) * std::log2(t) < -100.0) return 0.0;
  double p = 1.0, sq = t;
  for (int e = n;; sq *= sq) {  // no square past the last bit: it could underflow
    if (e & 1) p *= sq;
    e >>= 1;
    if (e == 0) break;
  }
  return p;
}

std::uint64_t nearest_exact_calls() { return exact_calls; }

std::uint32_t nearest_detail::slow(std::int64_t k, int n, int frac) {
  return nearest_code_exact(k, n, frac);
}

MidpointDistance midpoint_distance(std::int64_t k, int n, int frac) {
  check(k, n, frac);
  if (k <= 0 || k >= (std::int64_t{1} << frac)) {
    throw std::invalid_argument("midpoint_distance: k=" + std::to_string(k) + " outside (0, 2^" +
                                std::to_string(frac) + ")");
  }
  MidpointDistance m;
  thread_local Mpz x, d;
  const int s = power(x.v, k, n, frac);
  if (s <= 0) {  // an integer on the grid: half an LSB from either midpoint
    m.bits_to_round = kOutFrac + 2;
    return m;
  }
  // d = (x mod 2^s) - 2^(s-1): the signed distance to the midpoint in units of 2^-s LSB.
  mpz_fdiv_r_2exp(d.v, x.v, static_cast<mp_bitcnt_t>(s));
  mpz_set_ui(x.v, 0);  // x is free again: reuse it as 2^(s-1)
  mpz_setbit(x.v, static_cast<mp_bitcnt_t>(s - 1));
  mpz_sub(d.v, d.v, x.v);
  mpz_abs(d.v, d.v);
  if (mpz_sgn(d.v) == 0) {
    m.tie = true;
    m.lsb = 0.0;
    m.bits_to_round = MidpointDistance::kNever;
    return m;
  }
  // |d| in [2^(L-1), 2^L): the absolute distance |d| 2^-(s+15) has floor(-log2) = s + 15 - L,
  // one more when |d| is a power of two.
  const int len = static_cast<int>(mpz_sizeinbase(d.v, 2));
  const bool pow2 = mpz_scan1(d.v, 0) == static_cast<mp_bitcnt_t>(len - 1);
  m.bits_to_round = s + kOutFrac - len + (pow2 ? 1 : 0) + 1;
  long e = 0;
  const double mant = mpz_get_d_2exp(&e, d.v);
  m.lsb = std::ldexp(mant, static_cast<int>(e) - s);
  return m;
}

}  // namespace brdf
