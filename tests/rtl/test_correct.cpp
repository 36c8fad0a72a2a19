// correct's exhaustive check: every one of the 67,108,864 inputs through the RTL equals the golden
// model and is the nearest code; and the same check fails on a planted wrong table entry.
#include <catch2/catch.hpp>

#include "model/arch.hpp"
#include "model/correct.hpp"
#include "sim/sweep.hpp"

using namespace brdf;

namespace {
// The shell around correct's core with the derived tables `d` (a planted copy in the test).
arch::BlockEval block_of(const arch::CorDerived& d) {
  return [&d](std::uint32_t n_code, std::int32_t cos_lo, std::uint64_t count, UnitResult* out) {
    for (std::uint64_t i = 0; i < count; ++i) {
      const Conditioned c = condition(cos_lo + static_cast<std::int32_t>(i), n_code);
      out[i] = {c.zero ? 0u : arch::cor_eval(d, c.t, c.n), c.flags};
    }
  };
}
}  // namespace

TEST_CASE("correct: every input, RTL against golden, is the nearest code",
          "[correct][.exhaustive]") {
  sim::SweepConfig cfg = sim::sweep_config(arch::resolve("correct"));
  cfg.progress = false;
  const sim::SweepResult r = sim::run_sweep(cfg);
  CHECK(r.vectors == 67108864u);
  CHECK(r.mismatches == 0);
  CHECK(r.not_nearest() == 0);
}

TEST_CASE("correct: a planted wrong table entry fails the exhaustive check",
          "[correct][.exhaustive]") {
  const arch::Config& a = arch::resolve("correct");
  arch::CorDerived planted = arch::cor_derived(a.e2l);
  REQUIRE(!planted.table.empty());
  arch::CorException& e = planted.table.front();
  e.up = !e.up;
  sim::SweepConfig cfg = sim::sweep_config(a);
  cfg.progress = false;
  cfg.golden_block = block_of(planted);
  cfg.rtl = false;  // the planted golden model over every input: one output off the nearest
  CHECK(sim::run_sweep(cfg).not_nearest() == 1);
  cfg.rtl = true;  // against the RTL at the entry's n: one mismatch
  cfg.n_codes = {static_cast<std::uint32_t>(e.n)};
  CHECK(sim::run_sweep(cfg).mismatches == 1);
}
