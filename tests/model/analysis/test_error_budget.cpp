// The faithful error budget: its total is the golden model's own worst error against t^n
// (found here by a direct loop), the rows chain from t^n to the output, and the unit is
// faithful (the total under 2^-15) with the final rounding at most half an LSB.
#include <catch2/catch.hpp>
#include <cmath>

#include "model/analysis/error_budget.hpp"
#include "model/faithful.hpp"

using namespace brdf;

TEST_CASE("faithful budget: total = the golden model's worst error, rows chain, under 2^-15",
          "[model][budget]") {
  const arch::Config& a = *arch::find("faithful");
  const ErrorBudget b = measure_error_budget(a, 2);
  const arch::FaiDerived& d = arch::fai_derived(a.e2l);
  const auto one = static_cast<std::int32_t>(pow2(d.cos_frac));
  double worst = 0;
  for (int n = kNMin; n <= kNMax; ++n) {
    for (std::int32_t c = 1; c <= one; ++c) {
      worst = std::max(worst,
                       std::fabs(arch::fai_eval(d, c, n) / 32768.0 - std::pow(double(c) / one, n)));
    }
  }
  CHECK(b.row("total").max_abs == Approx(worst).epsilon(1e-9));
  CHECK(b.row("total").max_abs < 1.0 / 32768);
  CHECK(b.row("final").max_abs <= 1.0 / 65536);
  CHECK(b.row("before_final").max_abs < 1.0 / 65536);
  // Triangle inequality: the chain of stages bounds each summary row.
  double chain = 0;
  for (const char* r : {"g_approx", "g_round", "l_round", "exp_approx", "exp_round"})
    chain += b.row(r).max_abs;
  CHECK(b.row("before_final").max_abs <= chain * (1 + 1e-12));
  CHECK(b.row("total").max_abs <= (chain + b.row("final").max_abs) * (1 + 1e-12));
}

TEST_CASE("error budget: an architecture without one is refused by name", "[model][budget]") {
  CHECK_THROWS_WITH(measure_error_budget(*arch::find("lyon")), Catch::Contains("lyon"));
}
