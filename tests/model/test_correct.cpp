// correct's golden model against the exact reference (GMP, model/nearest.hpp): the exception
// table, the tie detector, sampled inputs, and the bound eps against the measured error.
#include <catch2/catch.hpp>
#include <random>

#include "model/analysis/error_budget.hpp"
#include "model/arch.hpp"
#include "model/correct.hpp"
#include "model/nearest.hpp"

using namespace brdf;

namespace {
const arch::CorDerived& derived() { return arch::cor_derived(arch::resolve("correct").e2l); }
}  // namespace

TEST_CASE("correct: the table holds the hardest non-tie, every entry rounded as GMP rounds it",
          "[correct]") {
  const arch::CorDerived& d = derived();
  const int f = d.cos_frac;
  bool hardest = false;  // n = 591, cos 16332: 5.78e-8 LSB from a midpoint (brdfsim hardest)
  for (const arch::CorException& e : d.table) {
    INFO("t=" << e.t << " n=" << e.n);
    hardest = hardest || (e.t == 16332 && e.n == 591);
    CHECK(midpoint_distance(e.t, e.n, f).lsb <= d.bound.eps * 32768.0 * (1 + 0x1p-20));
    CHECK(arch::cor_eval(d, e.t, e.n) == nearest_code_exact(e.t, e.n, f));
  }
  CHECK(hardest);
  CHECK(d.bound.closest_outside > d.bound.eps);
  CHECK(d.table_bits == d.g.table_bits() + d.exp.table_bits() +
                            static_cast<std::int64_t>(d.table.size()) * d.key_bits);
}

TEST_CASE("correct: the 139 exact ties round up, through the tie detector", "[correct]") {
  const arch::CorDerived& d = derived();
  int ties = 0;
  for (int n : {1, 2, 4, 8, 16}) {
    for (std::int32_t t = 1; t < (1 << d.cos_frac); ++t) {
      if (!midpoint_distance(t, n, d.cos_frac).tie) continue;
      ++ties;
      const arch::CorTrace tr = arch::cor_trace(d, t, n);
      INFO("t=" << t << " n=" << n);
      CHECK(tr.tie);
      CHECK(tr.spec == nearest_code_exact(t, n, d.cos_frac));
    }
  }
  CHECK(ties == 139);  // 128 + 8 + 2 + 1 (docs/correct-rounding.md)
}

TEST_CASE("correct: sampled inputs are the nearest code", "[correct]") {
  const arch::CorDerived& d = derived();
  std::mt19937 rng(24);
  std::uniform_int_distribution<std::int32_t> t_of(1, 1 << d.cos_frac);
  std::uniform_int_distribution<int> n_of(1, 1000);
  int wrong = 0;
  for (int i = 0; i < 200000; ++i) {
    const std::int32_t t = t_of(rng);
    const int n = n_of(rng);
    wrong += arch::cor_eval(d, t, n) != nearest_code(t, n, d.cos_frac);
  }
  CHECK(wrong == 0);
}

TEST_CASE("correct: a configuration the datapath cannot hold is refused with its name",
          "[correct]") {
  CHECK_THROWS_WITH(arch::cor_derive({16, 8, 8, 20}), Catch::Contains("w16-l8-e8-f20"));
  CHECK_THROWS_WITH(arch::resolve("correct:f=40"), Catch::Contains("24..38"));
  // Too coarse for a table: eps would reach 2^-17.
  CHECK_THROWS_WITH(arch::cor_derive({16, 1, 1, 24}), Catch::Contains("not accurate enough"));
}

TEST_CASE("correct: the measured error before the final rounding stays within eps",
          "[correct][.exhaustive]") {
  const arch::Config& a = arch::resolve("correct");
  const ErrorBudget b = measure_error_budget(a);
  CHECK(b.row("before_final").max_abs <= b.eps);
  CHECK(b.row("total").max_abs <= 0x1p-16);
  CHECK(b.exceptions == derived().table.size());
}
