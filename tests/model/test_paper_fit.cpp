// The paper's fits on both sides of each interval border, and the quantised constants.
#include <catch2/catch.hpp>
#include <cmath>

#include "model/core_spec.hpp"
#include "model/paper_fit.hpp"

using namespace brdf;

TEST_CASE("B(n) intervals switch exactly at 32, 64 and 256", "[fit]") {
  CHECK(b_interval(1) == 0);
  CHECK(b_interval(31) == 0);
  CHECK(b_interval(32) == 1);
  CHECK(b_interval(63) == 1);
  CHECK(b_interval(64) == 2);
  CHECK(b_interval(255) == 2);
  CHECK(b_interval(256) == 3);
  CHECK(b_interval(1000) == 3);
}

TEST_CASE("paper fit values at both sides of each border", "[fit]") {
  struct Case {
    int n;
    double A, B;
  };
  // Hand-evaluated from the paper's formulas.
  const Case cases[] = {{1, -0.432, -0.176},    {31, -8.592, -0.716},    {32, -8.864, -0.700},
                        {63, -17.296, -1.010},  {64, -17.568, -1.020},   {255, -69.520, -1.975},
                        {256, -69.792, -1.968}, {1000, -272.160, -4.200}};
  for (const auto& c : cases) {
    INFO("n = " << c.n);
    CHECK(paper_coeffs(c.n).A == Approx(c.A).margin(1e-12));
    CHECK(paper_coeffs(c.n).B == Approx(c.B).margin(1e-12));
    CHECK(paper_coeffs(c.n).C == 1.0);
  }
}

TEST_CASE("quantised constants are within half an LSB of the paper's decimals", "[fit]") {
  const double lsb = std::ldexp(1.0, -kCoefFrac);
  CHECK(std::fabs(spec::kA1 * lsb - kPaperA.slope) <= lsb / 2);
  CHECK(std::fabs(spec::kA0 * lsb - kPaperA.intercept) <= lsb / 2);
  for (int i = 0; i < kBIntervals; ++i) {
    CHECK(std::fabs(spec::kBSlope[i] * lsb - kPaperB[i].slope) <= lsb / 2);
    CHECK(std::fabs(spec::kBIcpt[i] * lsb - kPaperB[i].intercept) <= lsb / 2);
  }
  CHECK(spec::kC == pow2(kCoefFrac));
}
