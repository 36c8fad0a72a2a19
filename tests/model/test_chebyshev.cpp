// The eq. 3.5 generator and the b(n) search against reference values computed independently, and
// its accuracy at high n against the better-conditioned formulation.
#include <catch2/catch.hpp>
#include <cmath>

#include "model/chebyshev.hpp"
#include "model/coeff_table.hpp"

using namespace brdf;

namespace {
struct RefRow {
  int n;
  double b, A, B, C;
};
// eq. 3.5 (Romanyuk et al. 2022) in double precision on a 20,001-point grid over [0, b], printed
// to 4 decimals.
const RefRow kRef[] = {
    {1, 1.2322, -0.3985, -0.0598, 1.0042},    {2, 0.8175, -0.6559, -0.1338, 1.0063},
    {10, 0.3647, -2.8270, -0.3714, 1.0078},   {31, 0.2074, -8.5439, -0.6744, 1.0080},
    {32, 0.2041, -8.8162, -0.6855, 1.0080},   {63, 0.1455, -17.2566, -0.9683, 1.0081},
    {64, 0.1444, -17.5288, -0.9761, 1.0081},  {255, 0.0723, -69.5337, -1.9583, 1.0081},
    {256, 0.0722, -69.8060, -1.9622, 1.0081}, {1000, 0.0365, -272.3807, -3.8830, 1.0081},
};
// Half a unit of the 4th decimal the table prints, plus 1e-6 for the search's own tolerance.
constexpr double kTol = 0.5e-4 + 1e-6;
}  // namespace

TEST_CASE("eq. 3.5 reproduces the independently computed reference values", "[cheb]") {
  for (const auto& r : kRef) {
    INFO("n = " << r.n);
    const BSolve s = solve_b(r.n);
    const Quadratic q = cheb_eq35(r.n, s.b);
    CHECK(std::fabs(s.b - r.b) <= kTol);
    CHECK(std::fabs(q.A - r.A) <= kTol);
    CHECK(std::fabs(q.B - r.B) <= kTol);
    CHECK(std::fabs(q.C - r.C) <= kTol);
  }
}

TEST_CASE("b(n) is the largest bound within 2 %", "[cheb]") {
  for (int n : {1, 2, 3, 7, 31, 32, 100, 255, 256, 999, 1000}) {
    INFO("n = " << n);
    const double b = solve_b(n).b;
    CHECK(max_rel_error(cheb_stable(n, b), n, b) <= 0.02);
    const double b_up = b * (1 + 1e-9);
    CHECK(max_rel_error(cheb_stable(n, b_up), n, b_up) > 0.02);
  }
}

TEST_CASE("b(n) search is reproducible across runs and thread counts", "[cheb]") {
  std::vector<int> ns;
  for (int n = 1; n <= 1000; n += 37) ns.push_back(n);
  const auto one = coeff_table(ns, 0.02, 1);
  const auto two = coeff_table(ns, 0.02, 2);
  const auto again = coeff_table(ns, 0.02, 2);
  for (std::size_t i = 0; i < ns.size(); ++i) {
    REQUIRE(one[i].b == two[i].b);  // bit-identical, not just close
    REQUIRE(two[i].b == again[i].b);
    REQUIRE(one[i].cheb.A == two[i].cheb.A);
    REQUIRE(one[i].evaluations < 40);  // converges, and quickly
  }
}

TEST_CASE("eq. 3.5 as written stays accurate up to n = 10^4", "[cheb]") {
  // Two formulations: the paper's c(j) with pow(cos x, n), and Newton interpolation at the
  // nodes in x/b with cos^n from log1p. Their difference bounds the generator's error.
  double worst = 0;
  for (int n = 1; n <= 10000; n = n < 100 ? n + 1 : n + 97) {
    const double b = 1.1547 / std::sqrt(n) < 1.2 ? 1.1547 / std::sqrt(n) : 1.2;
    const Quadratic a = cheb_eq35(n, b), s = cheb_stable(n, b);
    for (double d : {std::fabs(a.A - s.A) / std::fabs(s.A), std::fabs(a.B - s.B) / std::fabs(s.B),
                     std::fabs(a.C - s.C) / std::fabs(s.C)}) {
      worst = std::max(worst, d);
    }
  }
  INFO("worst relative difference " << worst);
  CHECK(worst < 1e-8);
}

TEST_CASE("cos_pow agrees with pow where pow is accurate and is never NaN", "[cheb]") {
  for (double x : {0.0, 1e-6, 0.01, 0.3, 1.0, 1.5, 1.5707963267948966}) {
    for (double n : {1.0, 10.0, 1000.0, 10000.0}) {
      const double a = cos_pow(x, n), p = std::pow(std::cos(x), n);
      REQUIRE_FALSE(std::isnan(a));
      if (p > 1e-200) CHECK(std::fabs(a - p) <= 1e-11 * p);
    }
  }
}

TEST_CASE("the compiled b(n) table covers the unit's n range, its ends solved afresh", "[cheb]") {
  // `brdfsim gen --check` (label exhaustive) compares model/b_table.inc with a full solve.
  REQUIRE(b_table().size() == static_cast<std::size_t>(kNMax));
  CHECK(b_table()[kNMin - 1] == solve_b(kNMin).b);
  CHECK(b_table()[kNMax - 1] == solve_b(kNMax).b);
}
