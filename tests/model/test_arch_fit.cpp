// minimax and segmented: each golden model has the property its design promises (exhaustive
// over cos codes for every n). `brdfsim gen --check` keeps their stored fits current;
// tests/rtl/test_stream.cpp and the sweep cover the RTL against these models.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "model/arch_fit.hpp"
#include "model/chebyshev.hpp"
#include "model/analysis/fit_search.hpp"

using namespace brdf;

namespace {
Quadratic decoded(const arch::ChebCoef& c) {
  const double one = static_cast<double>(pow2(kCoefFrac));
  return {c.a / one, c.b / one, c.c / one};
}
// Max |y(t) - t^n| over every cos code 1..16384, and the monotonicity violations of y in t.
template <class Core>
std::pair<double, int> code_error(Core core, int n) {
  double m = 0;
  int violations = 0;
  std::uint32_t prev = 0;
  for (std::int32_t t = 1; t <= kCosOne; ++t) {
    const std::uint32_t y = core(t, n);
    m = std::max(m, std::fabs(decode(y, kOut) - std::pow(decode(t, kCos), n)));
    if (t > 1 && y < prev) ++violations;
    prev = y;
  }
  return {m, violations};
}
}  // namespace

TEST_CASE("minimax's ROM parabola is never worse than cheb-rom's, on a dense psi grid and on codes",
          "[arch][fit]") {
  constexpr double kHalfPi = 1.5707963267948966;
  constexpr int kPoints = 20001;
  for (int n = kNMin; n <= kNMax; ++n) {
    INFO("n = " << n);
    const Quadratic mmx = decoded(arch::mmx_coef(n)), cheb = decoded(arch::cheb_coef(n));
    double e_mmx = 0, e_cheb = 0;
    // Uniform on [0, pi/2] and again where cos^n lives, as the fit's own grid.
    for (double span : {kHalfPi, std::min(kHalfPi, 6.0 / std::sqrt(n))}) {
      for (int i = 0; i < kPoints; ++i) {
        const double x = span * i / (kPoints - 1), g = cos_pow(x, n);
        e_mmx = std::max(e_mmx, std::fabs(arch::mmx_value(mmx, x) - g));
        e_cheb = std::max(e_cheb, std::fabs(std::clamp(cheb.at(x), 0.0, 1.0) - g));
      }
    }
    CHECK(e_mmx <= e_cheb);
    CHECK(e_mmx <= arch::mmx_fit_error(n) + 1e-4);  // the ROM is the fit, to Q.16
    const auto [c_mmx, v_mmx] = code_error(&arch::mmx_core, n);
    CHECK(c_mmx <= code_error(&arch::cheb_core, n).first);
    CHECK(c_mmx <= arch::mmx_fit_error(n) + 5e-4);  // psi and output quantisation on top
    CHECK(v_mmx == 0);                              // the vertex rule keeps it monotone
  }
}

TEST_CASE("segmented is monotone, joins within quantisation and beats the paper for every n",
          "[arch][fit]") {
  for (int n = kNMin; n <= kNMax; ++n) {
    INFO("n = " << n);
    const arch::SegParam& p = arch::seg_param(n);
    // Real-valued shape: C1 at psi1, 0 with zero slope at psie.
    const arch::SegShape s = arch::seg_shape(arch::paper_quantised(n), arch::seg_psi1(n));
    const double d = s.psie - s.psi1;
    CHECK(s.k * d * d == Approx(s.q.at(s.psi1)).epsilon(1e-12));
    CHECK(-2 * s.k * d == Approx(2 * s.q.A * s.psi1 + s.q.B).epsilon(1e-12));
    // Fixed point: the tail at psi1 is the parabola at psi1 to 1 LSB, and not above it.
    const std::uint32_t core_at = arch::horner_core(p.a, p.b, pow2(kCoefFrac), p.psi1, false);
    const std::uint32_t tail_at = arch::horner_core(p.k, 0, 0, p.psie - p.psi1, false);
    CHECK(tail_at <= core_at);
    CHECK(core_at - tail_at <= 1);
    const auto [e_seg, v_seg] = code_error(&arch::seg_core, n);
    CHECK(v_seg == 0);
    auto paper = [](std::int32_t t, int k) { return eval(t, static_cast<std::uint32_t>(k)).spec; };
    CHECK(e_seg <= code_error(paper, n).first);
    CHECK(e_seg <= arch::seg_fit_error(n) + 5e-4);
  }
}
