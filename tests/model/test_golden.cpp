// The golden model's contract: flags, saturation, cos <= 0, monotonicity, output range, that
// paper_core behind the shared shell is eval(), and that every intermediate stays inside the
// width the RTL gives it.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <vector>

#include "model/acos_frontend.hpp"
#include "model/core_spec.hpp"
#include "model/golden.hpp"
#include "model/shell.hpp"

using namespace brdf;

namespace {

// The range one intermediate reaches over many evaluations, and the vector that set each end.
struct Range {
  const char* name;
  int width;
  bool is_signed;
  std::int64_t lo = INT64_MAX, hi = INT64_MIN;
  std::int32_t lo_cos = 0, hi_cos = 0;
  std::uint32_t lo_n = 0, hi_n = 0;
  void add(std::int64_t v, std::int32_t c, std::uint32_t n) {
    if (v < lo) lo = v, lo_cos = c, lo_n = n;
    if (v > hi) hi = v, hi_cos = c, hi_n = n;
  }
};

// Every intermediate of the datapath with its declared width: accumulated over all the vectors,
// checked once per intermediate at the end (a REQUIRE per vector costs more than the model).
class WidthRanges {
 public:
  void add(std::int32_t c, std::uint32_t n) {
    const UnitTrace t = eval_trace(c, n);
    const std::int64_t v[] = {t.u, t.psi, t.a, t.b, t.s1, t.h1, t.s2, t.f, t.out.spec};
    for (std::size_t k = 0; k < std::size(v); ++k) r_[k].add(v[k], c, n);
  }
  void check() const {
    for (const Range& r : r_) {
      INFO(r.name << ": min " << r.lo << " (cos " << r.lo_cos << " n " << r.lo_n << "), max "
                  << r.hi << " (cos " << r.hi_cos << " n " << r.hi_n << ")");
      const std::int64_t min = r.is_signed ? -pow2(r.width - 1) : 0;
      const std::int64_t max = r.is_signed ? pow2(r.width - 1) - 1 : pow2(r.width) - 1;
      CHECK(r.lo >= min);
      CHECK(r.hi <= max);
    }
    CHECK(r_[8].hi <= kOutOne);  // the output never exceeds 1.0
  }

 private:
  Range r_[9] = {
      {"u", kUWidth, false},        {"psi", kPsi.width, false},   {"A", spec::kAWidth, true},
      {"B", spec::kBWidth, true},   {"s1", spec::kS1Width, true}, {"h1", spec::kH1Width, true},
      {"s2", spec::kS2Width, true}, {"f", spec::kFWidth, true},   {"out", kOut.width, false}};
};

}  // namespace

TEST_CASE("flags: n out of range is clamped and flagged, cos above 1.0 saturates", "[golden]") {
  CHECK(eval(8000, 0).flags == kFlagNRange);
  CHECK(eval(8000, 0) == UnitResult{eval(8000, 1).spec, kFlagNRange});
  CHECK(eval(8000, 1001) == UnitResult{eval(8000, 1000).spec, kFlagNRange});
  CHECK(eval(8000, 1023) == UnitResult{eval(8000, 1000).spec, kFlagNRange});
  CHECK(eval(8000, 1000).flags == 0);
  CHECK(eval(kCosOne + 1, 10) == UnitResult{kOutOne, kFlagCosHigh});
  CHECK(eval(kCosMaxCode, 0) == UnitResult{kOutOne, kFlagCosHigh | kFlagNRange});
  CHECK(eval(kCosOne, 10) == UnitResult{kOutOne, 0});
  CHECK_THROWS_AS(eval(kCosMaxCode + 1, 1), std::out_of_range);
  CHECK_THROWS_AS(eval(0, 1024), std::out_of_range);
}

TEST_CASE("paper_core behind the shell is eval(), block and vector forms, every code",
          "[golden][shell]") {
  std::vector<UnitResult> block(static_cast<std::size_t>(kCosMaxCode - kCosMinCode + 1));
  for (std::uint32_t n = 0; n < kNCodes; ++n) {
    shell_block<paper_core>(n, kCosMinCode, block.size(), block.data());
    for (std::int32_t c = kCosMinCode; c <= kCosMaxCode; ++c) {
      const UnitResult want = eval(c, n);
      const UnitResult got = block[static_cast<std::size_t>(c - kCosMinCode)];
      if (got != want) FAIL("n " << n << " cos " << c << ": block gives " << got.spec);
      if (c % 7 == 0 && shell_eval<paper_core>(c, n) != want) {
        FAIL("n " << n << " cos " << c << ": shell_eval differs");
      }
    }
  }
}

TEST_CASE("cos <= 0 gives 0, unflagged", "[golden]") {
  for (std::uint32_t n = 0; n < kNCodes; ++n) {
    for (std::int32_t c : {kCosMinCode, -kCosOne, -1, 0}) {
      const UnitResult r = eval(c, n);
      REQUIRE(r.spec == 0);
      REQUIRE((r.flags & kFlagCosHigh) == 0);
    }
  }
}

TEST_CASE("output is non-decreasing in cos and never above 1.0, for every n", "[golden]") {
  for (std::uint32_t n = 1; n <= 1000; ++n) {
    std::uint32_t prev = 0;
    for (std::int32_t c = kCosMinCode; c <= kCosMaxCode; ++c) {
      const std::uint32_t y = eval(c, n).spec;
      if (y < prev || y > kOutOne)
        FAIL("n " << n << " cos " << c << ": " << y << " after " << prev);
      prev = y;
    }
  }
}

TEST_CASE("zero past the parabola's root", "[golden]") {
  for (int n : {1, 2, 31, 32, 63, 64, 255, 256, 1000}) {
    const Quadratic q = paper_coeffs(n);
    const double root = (-q.B - std::sqrt(q.B * q.B - 4 * q.A * q.C)) / (2 * q.A);
    INFO("n " << n << " root " << root);
    // Every code whose exact angle is clearly past the root (by more than the front end's
    // error budget, 3e-5 rad) gives 0; every code clearly before it gives more than 0.
    for (std::int32_t c = 1; c <= kCosOne; ++c) {
      const double psi = std::acos(c / 16384.0);
      if (psi > root + 1e-4) REQUIRE(eval(c, n).spec == 0);
      if (psi < root - 1e-2) REQUIRE(eval(c, n).spec > 0);
    }
  }
}

TEST_CASE("acos front end: accuracy and monotonicity over every code", "[golden][acos]") {
  double worst = 0;
  std::int64_t prev = -1;
  for (std::uint32_t u = 0; u < (1u << kUWidth); ++u) {
    const std::int64_t p = acos_psi_code(u);
    REQUIRE(p >= prev);  // psi never falls as u = 1 - cos rises
    prev = p;
    worst = std::max(worst, std::fabs(decode(p, kPsi) - std::acos(1.0 - std::ldexp(u, -kUWidth))));
  }
  INFO("max |psi - acos| = " << worst << " rad");
  CHECK(worst < 3e-5);  // the error budget's front-end figure (README)
  CHECK(acos_psi_code(0) == 0);
}

TEST_CASE("every intermediate fits its RTL width (sampled: every n code, every 7th cos code)",
          "[golden][widths]") {
  WidthRanges w;
  for (std::uint32_t n = 0; n < kNCodes; ++n) {
    for (std::int32_t c = kCosMinCode; c <= kCosMaxCode; c += 7) w.add(c, n);
    for (std::int32_t c : {kCosMinCode, -1, 0, 1, 2, kCosOne - 1, kCosOne, kCosMaxCode})
      w.add(c, n);
  }
  w.check();
}

TEST_CASE("every intermediate fits its RTL width (exhaustive)", "[golden][widths][.exhaustive]") {
  WidthRanges w;
  for (std::uint32_t n = 0; n < kNCodes; ++n) {
    for (std::int32_t c = kCosMinCode; c <= kCosMaxCode; ++c) w.add(c, n);
  }
  w.check();
}
