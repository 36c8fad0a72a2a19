// The golden model at its hard cases: the parabola's root for every n, the clamped n codes and
// the B(n) borders over every cos code, and the listed cos corners for every n code.
#include <catch2/catch.hpp>
#include <cmath>

#include "model/coeff_table.hpp"
#include "model/core_spec.hpp"
#include "model/golden.hpp"
#include "model/analysis/hard_cases.hpp"
#include "model/reference.hpp"

using namespace brdf;

namespace {
// The flags eval() must report for a code pair: they depend on the codes only, never on data.
std::uint32_t expected_flags(std::int32_t c, std::uint32_t n) {
  return (n < kNMin || n > kNMax ? kFlagNRange : 0u) | (c > kCosOne ? kFlagCosHigh : 0u);
}
}  // namespace

// Why: a unit that wraps or rounds the wrong way near the root paints light where the parabola
// is already negative, or leaves a dark ring inside the highlight.
TEST_CASE("every n: zero past the quantised parabola's root, positive before it", "[hard][root]") {
  for (int n = kNMin; n <= kNMax; ++n) {
    const RootCodes r = root_codes(n);
    INFO("n " << n << " root " << r.psi << " rad, root code " << r.code);
    // Zero on every code at or past the root (cos <= 0 included), by a full scan.
    std::int32_t last_zero = 0;
    while (eval(last_zero + 1, n).spec == 0) ++last_zero;
    // The transition lies within the front end's error of the exact angle of the root: the
    // last zero code is not clearly before the root, the first positive not clearly past it.
    const double tol = root_tolerance_rad(n);
    CHECK(std::acos(decode(last_zero, kCos)) >= r.psi - tol);
    CHECK(std::acos(decode(last_zero + 1, kCos)) <= r.psi + tol);
    // One code either side of the root code: 0 past it, more than 0 before it.
    CHECK(eval(r.code - 1, n).spec == 0);
    CHECK(eval(r.code + 1, n).spec > 0);
    // From the first positive code on, the output never returns to 0 up to 1.0.
    for (std::int32_t c = last_zero + 1; c <= kCosOne; ++c) REQUIRE(eval(c, n).spec > 0);
  }
}

// Why: the clamp and the B(n) table select happen on the n code alone; a wrong compare at a
// border or at 0/1001 would show only on these codes.
TEST_CASE("border and clamped n codes over every cos code: range, flags, clamping",
          "[hard][border]") {
  for (std::uint32_t n : hard_n_codes()) {
    const std::uint32_t clamped = static_cast<std::uint32_t>(clamp_n(n));
    for (std::int32_t c = kCosMinCode; c <= kCosMaxCode; ++c) {
      const UnitResult r = eval(c, n);
      if (r.spec > kOutOne || r.flags != expected_flags(c, n)) {
        FAIL("n " << n << " cos " << c << ": spec " << r.spec << " flags " << r.flags);
      }
      if (clamped != n && r.spec != eval(c, clamped).spec) FAIL("n " << n << " cos " << c);
    }
  }
}

// Why: the corners the issue lists, for every n code: below -1, -1, 0, the smallest positive
// code, just below 1.0, 1.0 and above it.
TEST_CASE("cos corners for every n code", "[hard][corners]") {
  for (std::uint32_t n = 0; n < kNCodes; ++n) {
    INFO("n " << n);
    for (std::int32_t c : {kCosMinCode, -kCosOne, -1, 0}) {
      CHECK(eval(c, n) == UnitResult{0, expected_flags(c, n)});
    }
    CHECK(eval(1, n).spec == 0);  // psi ~ pi/2 is past every root
    CHECK(eval(kCosOne - 1, n).spec <= kOutOne);
    CHECK(eval(kCosOne - 1, n).spec >= eval(kCosOne - 2, n).spec);
    for (std::int32_t c : {kCosOne, kCosOne + 1, kCosMaxCode}) {
      CHECK(eval(c, n) == UnitResult{kOutOne, expected_flags(c, n)});
    }
  }
}

// Why: relative error is counted only inside the core psi <= b(n) (model/metrics.hpp); there
// the reference never comes near 0, while outside it t^n reaches 0 (cos <= 0, or t^1000 for
// t < 0.5 flushed to 0) and a ratio would be undefined or meaningless.
TEST_CASE("the relative-error core keeps the reference away from 0 for every n", "[hard][ref]") {
  for (int n = kNMin; n <= kNMax; ++n) {
    const double t_core = std::cos(b_table()[static_cast<std::size_t>(n - kNMin)]);
    const auto lowest =
        static_cast<std::int32_t>(std::ceil(t_core * kCosOne));  // first in-core code
    INFO("n " << n << " core from cos code " << lowest);
    REQUIRE(lowest <= kCosOne);
    CHECK(ref_pow(ref_t(lowest), n) >= 0.33);  // 0.332 at n = 1, 0.50..0.55 from n = 2 on
  }
  // Below the core the reference is exactly 0 where it underflows: at n = 1000 every code
  // under 0.5 (t^1000 < 2^-1000), half of the positive codes.
  CHECK(ref_pow(ref_t(kCosOne / 2 - 1), 1000) == 0.0);
  CHECK(ref_pow(ref_t(kCosOne / 2), 1000) > 0.0);
}
