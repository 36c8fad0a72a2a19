// The architectures' golden models: the shell contract holds, and each is as accurate as its
// design says (sampled; the sweep is exhaustive).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "model/arch.hpp"
#include "model/faithful.hpp"

using namespace brdf;

TEST_CASE("every architecture keeps brdf_unit's contract", "[arch][model]") {
  for (const auto& a : arch::all()) {
    INFO(a.name);
    // The input format is the architecture's own (a knob of exp2log2): Q1.(cos_width - 2).
    const auto one = static_cast<std::int32_t>(pow2(a.cos_width - 2));
    const auto min_code = -static_cast<std::int32_t>(pow2(a.cos_width - 1)),
               max_code = -min_code - 1;
    CHECK(a.eval(0, 10) == UnitResult{0, 0});
    CHECK(a.eval(-5, 10) == UnitResult{0, 0});
    CHECK(a.eval(min_code, 0) == UnitResult{0, kFlagNRange});
    CHECK(a.eval(max_code, 5).flags == kFlagCosHigh);
    CHECK(a.eval(max_code, 5).spec == a.eval(one, 5).spec);
    CHECK(a.eval(one / 16, 1023) == UnitResult{a.eval(one / 16, 1000).spec, kFlagNRange});
    CHECK(a.eval(one, 1000).spec == kOutOne);  // 1^n = 1 exactly
    CHECK(a.eval(one, 1).spec == kOutOne);
  }
}

TEST_CASE("sampled accuracy of pow-exact and exp2log2", "[arch][model]") {
  const arch::E2lDerived& e2l = arch::e2l_derived(arch::find("exp2log2")->e2l);
  double pow_max = 0, e2l_max = 0;
  for (int n = 1; n <= 1000; n += 37) {
    for (std::int32_t c = 1; c <= kCosOne; c += 7) {
      const double ref = std::pow(c / 16384.0, n);
      pow_max = std::max(pow_max, std::fabs(arch::pow_core(c, n) / 32768.0 - ref));
      e2l_max = std::max(e2l_max, std::fabs(arch::e2l_eval(e2l, c, n) / 32768.0 - ref));
    }
  }
  CHECK(pow_max < 8.0 / 32768);  // a few output LSB
  CHECK(e2l_max < 2e-3);
}

TEST_CASE("exp2log2 configurations: every intermediate fits its derived width", "[arch][model]") {
  // brdf_e2l_core sizes each signal by e2l_derive()'s formulas; sampled here against the golden
  // model's own intermediates recomputed in double (the sweep checks every code exactly).
  for (const auto& a : arch::all()) {
    if (a.family_id != arch::Family::kE2l) continue;
    const arch::E2lDerived& d = arch::e2l_derived(a.e2l);
    INFO(a.name);
    const double one = std::ldexp(1.0, d.cos_frac), q = std::ldexp(1.0, d.cfg.frac);
    // log2 t of the smallest t (1 LSB) and n * log2 t of it at n = 1000 are the extremes.
    CHECK(std::fabs(-d.cos_frac * q) < std::ldexp(1.0, d.l_w - 1));
    CHECK(std::fabs(-1000.0 * d.cos_frac * q) < std::ldexp(1.0, d.y_w - 1));
    CHECK(d.log.front() == 0);
    CHECK(d.log.back() == static_cast<std::int64_t>(q));  // log2(2) = 1 closes the table
    CHECK(d.exp.v.front() == static_cast<std::int64_t>(q));
    CHECK(d.exp.v.back() == static_cast<std::int64_t>(2 * q));
    // Monotone tables make a monotone unit possible (the sweep counts violations).
    CHECK(std::is_sorted(d.log.begin(), d.log.end()));
    CHECK(std::is_sorted(d.exp.v.begin(), d.exp.v.end()));
    CHECK(arch::e2l_eval(d, static_cast<std::int32_t>(one), 1000) == kOutOne);
    CHECK(arch::e2l_eval(d, 1, 2) == 0);  // (2^-F)^2 is far below the output LSB
  }
}

TEST_CASE("exp2log2: a configuration the datapath cannot hold is refused with its name",
          "[arch][model]") {
  CHECK_THROWS_WITH(arch::e2l_derive({16, 14, 6, 20}), Catch::Contains("w16-l14-e6-f20"));
  CHECK_THROWS_WITH(arch::e2l_derive({16, 6, 6, 12}), Catch::Contains("fraction bits"));
}

TEST_CASE("faithful configurations: widths, exact corners and the one-LSB bound (sampled)",
          "[arch][model]") {
  // The sweep checks every code exhaustively; this catches a broken configuration in seconds.
  for (const auto& a : arch::all()) {
    if (a.family_id != arch::Family::kFaithful) continue;
    const arch::FaiDerived& d = arch::fai_derived(a.e2l);
    INFO(a.name);
    const int f = d.cos_frac, q = d.cfg.frac;
    const auto one = static_cast<std::int32_t>(pow2(f));
    CHECK(d.g.front() == quantise(1.0 / std::log(2.0), q));  // g(0) = 1/ln 2
    CHECK(std::is_sorted(d.g.begin(), d.g.end()));           // g rises: unsigned differences
    CHECK(arch::fai_eval(d, one, 1000) == kOutOne);          // x = 0 and e = 0: exactly 1.0
    for (int k = 1; k <= std::min(15, f); ++k) {             // t = 2^-k must be a code (k <= F)
      // t = 2^-k: x = 0, so t^n = 2^(15 - k n) exactly while it is at least one LSB.
      for (int n = 1; k * n <= 15; ++n) {
        CHECK(arch::fai_eval(d, one >> k, n) == (1u << (15 - k * n)));
      }
    }
    double worst = 0;
    for (int n = 1; n <= 1000; n += 23) {
      for (std::int32_t c = 1; c <= one; c += (one >> 14) * 5 + 1) {
        const arch::FaiTrace tr = arch::fai_trace(d, c, n);
        CHECK(tr.l < pow2(d.l_w));
        CHECK(tr.big_l < pow2(d.y_w - 1));
        worst = std::max(worst, std::fabs(tr.spec / 32768.0 - std::pow(double(c) / one, n)));
      }
    }
    CHECK(worst < 1.0 / 32768);
  }
}

TEST_CASE("faithful: a configuration the datapath cannot hold is refused with its name",
          "[arch][model]") {
  CHECK_THROWS_WITH(arch::fai_derive({16, 13, 7, 20}), Catch::Contains("w16-l13-e7-f20"));
  CHECK_THROWS_WITH(arch::fai_derive({10, 4, 7, 20}), Catch::Contains("input width"));
  CHECK_THROWS_WITH(arch::fai_derive({16, 6, 20, 20}), Catch::Contains("exp index bits"));
}
