// The reference t^n: exact decoding, underflow to 0 without NaN or denormals, and the
// incremental series against pow.
#include <catch2/catch.hpp>
#include <cfloat>
#include <cmath>

#include "model/formats.hpp"
#include "model/reference.hpp"

using namespace brdf;

TEST_CASE("ref_t decodes and clamps to [0, 1]", "[ref]") {
  CHECK(ref_t(kCosOne) == 1.0);
  CHECK(ref_t(kCosMaxCode) == 1.0);
  CHECK(ref_t(0) == 0.0);
  CHECK(ref_t(kCosMinCode) == 0.0);
  CHECK(ref_t(8192) == 0.5);
  CHECK(ref_t(1) == std::ldexp(1.0, -14));
}

TEST_CASE("ref_pow underflows to exactly 0, never NaN or denormal", "[ref]") {
  for (std::int32_t c = 1; c <= kCosOne; ++c) {
    for (int n : {1, 2, 100, 1000}) {
      const double p = ref_pow(ref_t(c), n);
      REQUIRE_FALSE(std::isnan(p));
      REQUIRE((p == 0.0 || p >= DBL_MIN));
    }
  }
  CHECK(ref_pow(ref_t(1), 1000) == 0.0);
  CHECK(ref_pow(0.0, 1) == 0.0);
  CHECK(ref_pow(1.0, 1000) == 1.0);
  CHECK(ref_pow(0.5, 3) == 0.125);
}

TEST_CASE("PowSeries matches pow to a few ulps times n", "[ref]") {
  for (std::int32_t c : {1, 2, 100, 8192, 16000, 16383}) {
    PowSeries s(ref_t(c));
    for (int n = 1; n <= 1000; ++n, s.next()) {
      const double want = ref_pow(ref_t(c), n);
      if (want == 0.0 || s.value() == 0.0) {
        // Both flush at the same threshold, give or take the last rounding.
        REQUIRE(std::max(want, s.value()) < 1e-290);
        continue;
      }
      REQUIRE(std::fabs(s.value() - want) <= 4e-16 * n * want);
    }
  }
}
