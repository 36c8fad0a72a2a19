// The exact reference: hand-computed and Python-fraction values, the exact ties counted from the
// number theory (n | 16), 128-bit integers for small n, the fast path against GMP alone, and
// (label exhaustive) every legal input against an incremental exact k^n.
#include <gmp.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <random>

#include "model/metrics.hpp"
#include "model/nearest.hpp"
#include "model/reference.hpp"

using namespace brdf;

TEST_CASE("nearest_code: hand-computed cases, ties up, clamps", "[nearest]") {
  // 192^2 / 2^13 = 36864 / 8192 = 4.5 exactly: the tie goes up.
  CHECK(nearest_code_exact(192, 2, 14) == 5);
  CHECK(nearest_code(192, 2, 14) == 5);
  CHECK(nearest_code(191, 2, 14) == 4);    // 36481 / 8192 = 4.453
  CHECK(nearest_code(8192, 16, 14) == 1);  // 0.5^16 = 2^-16: half an LSB, up
  CHECK(nearest_code(8192, 17, 14) == 0);  // 2^-17: a quarter LSB
  for (std::int64_t k : {1, 77, 8191, 16383}) CHECK(nearest_code(k, 1, 14) == 2 * k);
  CHECK(nearest_code(16384, 1000, 14) == 32768);
  CHECK(nearest_code(30000, 3, 14) == 32768);  // above 1.0: clamped like ref_t
  CHECK(nearest_code(0, 5, 14) == 0);
  CHECK(nearest_code(-7, 5, 14) == 0);
  CHECK(nearest_code(1, 1000, 14) == 0);
  // Exact fractions from Python (fractions.Fraction), independent of this code.
  CHECK(nearest_code(16383, 1000, 14) == 30828);
  CHECK(nearest_code(16383, 999, 14) == 30830);
  CHECK(nearest_code(16380, 500, 14) == 29002);
  CHECK(nearest_code(16000, 100, 14) == 3058);
  CHECK(nearest_code(15000, 37, 14) == 1251);
  CHECK(nearest_code(9000, 7, 14) == 495);
  CHECK(nearest_code(12642, 5, 14) == 8962);  // 4.9e-6 LSB below a midpoint
  CHECK(nearest_code(65535, 1000, 16) == 32272);
  CHECK(nearest_code(60001, 3, 16) == 25147);
  CHECK(nearest_code(40000, 2, 16) == 12207);
  CHECK_THROWS_AS(nearest_code_exact(5, 0, 14), std::invalid_argument);
  CHECK_THROWS_AS(nearest_code_exact(5, 2, 0), std::invalid_argument);
}

TEST_CASE("midpoint_distance: the exact ties are those n | 16 predicts", "[nearest]") {
  // k^n / 2^(14n-16) is an odd integer iff k = 2^a j, j odd, a n = 14 n - 16: a = 14 - 16/n,
  // with j < 2^(16/n): 128 codes at n = 2, 8 at n = 4, 2 at n = 8, 1 at n = 16, none elsewhere.
  for (int n = 1; n <= 40; ++n) {
    int ties = 0;
    for (std::int64_t k = 1; k < 16384; ++k) ties += midpoint_distance(k, n, 14).tie ? 1 : 0;
    const int want = n == 2 ? 128 : n == 4 ? 8 : n == 8 ? 2 : n == 16 ? 1 : 0;
    INFO("n = " << n);
    CHECK(ties == want);
  }
  // At Q1.16 input and n = 1, every odd code is half an output LSB: 32768 ties.
  int ties = 0;
  for (std::int64_t k = 1; k < 65536; ++k) ties += midpoint_distance(k, 1, 16).tie ? 1 : 0;
  CHECK(ties == 32768);
  CHECK(midpoint_distance(192, 2, 14).tie);
}

TEST_CASE("midpoint_distance: distance and precision of known cases", "[nearest]") {
  const MidpointDistance m = midpoint_distance(12642, 5, 14);
  CHECK_FALSE(m.tie);
  CHECK(m.lsb == Approx(4.872442004533184e-06).epsilon(1e-12));
  // 4.87e-6 LSB = 1.487e-10 absolute, -log2 = 32.6: an approximation within 2^-33 rounds it.
  CHECK(m.bits_to_round == 33);
  // n = 1 at Q1.14: t^n is on the grid, half an LSB = 2^-16 from a midpoint.
  CHECK(midpoint_distance(5, 1, 14).bits_to_round == 17);
  // 3^2 / 2^13 - 1/2 = (9 - 4096) / 8192: distance 4087/8192 LSB, 2^-16.003 absolute.
  CHECK(midpoint_distance(3, 2, 14).lsb == 4087.0 / 8192.0);
  CHECK(midpoint_distance(3, 2, 14).bits_to_round == 17);
  // 129^2 = 16641; 16641 mod 8192 = 257; 257 - 4096 = -3839: 3839/8192 LSB.
  CHECK(midpoint_distance(129, 2, 14).lsb == 3839.0 / 8192.0);
  // 4097^2 mod 8192 = 1 (4097^2 = 2^24 + 2^13 + 1): 4095/8192 LSB.
  CHECK(midpoint_distance(4097, 2, 14).lsb == 4095.0 / 8192.0);
  // A power-of-two distance: 128^2 / 2^13 = 2 is on the grid, 1/2 LSB = 2^-16 exactly.
  CHECK(midpoint_distance(128, 2, 14).lsb == 0.5);
  CHECK(midpoint_distance(128, 2, 14).bits_to_round == 17);
}

TEST_CASE("nearest_code equals 128-bit integer rounding for every code, n <= 9", "[nearest]") {
  // k < 2^14, so k^9 < 2^126: exact in unsigned __int128, independent of GMP and the estimate.
  for (int n = 1; n <= 9; ++n) {
    const int s = 14 * n - 15;
    for (std::int64_t k = 1; k < 16384; ++k) {
      u128 x = 1;
      for (int i = 0; i < n; ++i) x *= static_cast<u128>(k);
      const auto want =
          static_cast<std::uint32_t>(s <= 0 ? x << -s : (x + (u128{1} << (s - 1))) >> s);
      PowSeries ser(std::ldexp(static_cast<double>(k), -14));
      for (int i = 1; i < n; ++i) ser.next();
      INFO("k = " << k << " n = " << n);
      REQUIRE(nearest_code(k, n, 14) == want);
      REQUIRE(nearest_code(k, n, 14, ser.value()) == want);
    }
  }
}

TEST_CASE("nearest_code's fast path equals GMP alone on a random sample", "[nearest]") {
  const unsigned seed = std::random_device{}();
  std::printf("test_nearest: sample seed %u\n", seed);
  std::mt19937 rng(seed);
  for (int frac : {14, 16, 18}) {
    std::uniform_int_distribution<std::int64_t> kd(1, (std::int64_t{1} << frac) - 1);
    std::uniform_int_distribution<int> nd(1, 1000);
    for (int i = 0; i < 4000; ++i) {
      const std::int64_t k = kd(rng);
      const int n = nd(rng);
      INFO("seed " << seed << " k " << k << " n " << n << " frac " << frac);
      REQUIRE(nearest_code(k, n, frac) == nearest_code_exact(k, n, frac));
    }
  }
  // Along the series, as the sweep uses it: every n of some codes near 1.0, where t^n is large.
  for (std::int64_t k : {16383, 16370, 16200, 15000, 12642}) {
    PowSeries ser(std::ldexp(static_cast<double>(k), -14));
    for (int n = 1; n <= 1000; ++n, ser.next()) {
      INFO("k " << k << " n " << n);
      REQUIRE(nearest_code(k, n, 14, ser.value()) == nearest_code_exact(k, n, 14));
    }
  }
}

namespace {
// Every legal input of a Q1.frac input against an exact rounding done differently from
// nearest_code_exact's: k^n built by one multiply per n, and round-half-up read off the bits
// (floor(x / 2^s) plus bit s-1 of x). Returns the mismatches, printing the first few.
std::uint64_t exhaustive_mismatches(int frac) {
  mpz_t x, q;
  mpz_init(x);
  mpz_init(q);
  std::uint64_t bad = 0;
  for (std::int64_t k = 1; k < (std::int64_t{1} << frac); ++k) {
    mpz_set_ui(x, 1);
    PowSeries ser(std::ldexp(static_cast<double>(k), -frac));
    for (int n = 1; n <= 1000; ++n, ser.next()) {
      mpz_mul_ui(x, x, static_cast<unsigned long>(k));
      const int s = frac * n - 15;
      std::uint32_t want;
      if (s <= 0) {
        mpz_mul_2exp(q, x, static_cast<mp_bitcnt_t>(-s));
        want = static_cast<std::uint32_t>(mpz_get_ui(q));
      } else {
        mpz_fdiv_q_2exp(q, x, static_cast<mp_bitcnt_t>(s));
        want = static_cast<std::uint32_t>(mpz_get_ui(q)) +
               static_cast<std::uint32_t>(mpz_tstbit(x, static_cast<mp_bitcnt_t>(s - 1)));
      }
      if (nearest_code(k, n, frac, ser.value()) != want && bad++ < 5) {
        std::printf("frac %d k %lld n %d: nearest_code %u, exact %u\n", frac,
                    static_cast<long long>(k), n, nearest_code(k, n, frac, ser.value()), want);
      }
    }
  }
  mpz_clear(x);
  mpz_clear(q);
  return bad;
}
}  // namespace

TEST_CASE("nearest_code equals exact rounding on every legal input, 16- and 18-bit input",
          "[nearest][.exhaustive]") {
  CHECK(exhaustive_mismatches(14) == 0);
  CHECK(exhaustive_mismatches(16) == 0);
}
