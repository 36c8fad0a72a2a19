// Rounding, saturation and code conversion: the helpers every stage of the model relies on.
#include <catch2/catch.hpp>
#include <limits>

#include "model/fixed.hpp"

using namespace brdf;

TEST_CASE("round_shift rounds half up for both signs, like the RTL's add-and-shift", "[fixed]") {
  CHECK(round_shift(5, 1) == 3);    // 2.5 -> 3
  CHECK(round_shift(-5, 1) == -2);  // -2.5 -> -2 (towards +inf, not away from zero)
  CHECK(round_shift(3, 1) == 2);    // 1.5 -> 2
  CHECK(round_shift(-3, 1) == -1);  // -1.5 -> -1
  CHECK(round_shift(-1, 1) == 0);   // -0.5 -> 0
  CHECK(round_shift(1, 1) == 1);    // 0.5 -> 1
  CHECK(round_shift(6, 2) == 2);    // 1.5 -> 2
  CHECK(round_shift(-6, 2) == -1);  // -1.5 -> -1
  CHECK(round_shift(-7, 2) == -2);  // -1.75 -> -2
  CHECK(round_shift(-5, 2) == -1);  // -1.25 -> -1
  CHECK(round_shift(12345, 0) == 12345);
  // Every value against the exact definition floor(x / 2^s + 1/2).
  for (int s = 1; s <= 6; ++s) {
    for (std::int64_t x = -300; x <= 300; ++x) {
      const double want = std::floor(static_cast<double>(x) / static_cast<double>(pow2(s)) + 0.5);
      REQUIRE(round_shift(x, s) == static_cast<std::int64_t>(want));
    }
  }
}

TEST_CASE("round_shift at the limits of the widest intermediate (48 bits)", "[fixed]") {
  const std::int64_t max48 = pow2(47) - 1, min48 = -pow2(47);
  CHECK(round_shift(max48, 22) == pow2(25));  // rounds up to the next power of two
  CHECK(round_shift(min48, 22) == -pow2(25));
  CHECK(round_shift(min48 + 1, 22) == -pow2(25));
}

TEST_CASE("clamp and quantise", "[fixed]") {
  CHECK(clamp_i64(-1, 0, 32768) == 0);
  CHECK(clamp_i64(32769, 0, 32768) == 32768);
  CHECK(clamp_i64(77, 0, 32768) == 77);
  CHECK(quantise(-0.272, 16) == -17826);  // -17825.79 -> -17826
  CHECK(quantise(0.5, 1) == 1);
  CHECK(quantise(-0.5, 1) == -1);  // constants: ties away from zero (never hit by real ones)
}

TEST_CASE("code round trips through ports and formats", "[fixed]") {
  for (std::int64_t c = kCosMinCode; c <= kCosMaxCode; ++c) {
    REQUIRE(sign_extend(to_raw(c, kCos.width), kCos.width) == c);
    REQUIRE(encode(decode(c, kCos), kCos) == c);
  }
  for (std::int64_t c = 0; c < pow2(kOut.width); ++c) REQUIRE(encode(decode(c, kOut), kOut) == c);
  CHECK(encode(1.0, kCos) == kCosOne);
  CHECK(encode(5.0, kCos) == kCosMaxCode);  // saturates
  CHECK(encode(-5.0, kCos) == kCosMinCode);
  CHECK(encode(1.0, kOut) == kOutOne);
  CHECK(encode(-0.1, kOut) == 0);
  CHECK(decode(kCosOne, kCos) == 1.0);
  CHECK(decode(kOutOne, kOut) == 1.0);
}
