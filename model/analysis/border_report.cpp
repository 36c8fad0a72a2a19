#include "border_report.hpp"

#include <algorithm>
#include <cmath>

#include "model/coeff_table.hpp"
#include "model/core_spec.hpp"
#include "model/golden.hpp"
#include "model/paper_fit.hpp"
#include "model/reference.hpp"

namespace brdf {
namespace {

// Largest rise and fall of y(n_b) - y(n_a) over every cos code in (0, 1.0].
struct Steps {
  int rise = 0, fall = 0;
  std::int32_t rise_code = 0, fall_code = 0;
};
Steps output_steps(int n_a, int n_b) {
  Steps s;
  for (std::int32_t c = 1; c <= kCosOne; ++c) {
    const int d = static_cast<int>(eval(c, static_cast<std::uint32_t>(n_b)).spec) -
                  static_cast<int>(eval(c, static_cast<std::uint32_t>(n_a)).spec);
    if (d > s.rise) s.rise = d, s.rise_code = c;
    if (-d > s.fall) s.fall = -d, s.fall_code = c;
  }
  return s;
}

}  // namespace

std::vector<BorderJump> measure_border_jumps() {
  std::vector<BorderJump> out;
  for (int i = 1; i < kBIntervals; ++i) {
    BorderJump j;
    j.n_hi = kBIntervalLo[i];
    j.n_lo = j.n_hi - 1;
    j.b_fit_lo = kPaperB[i - 1].at(j.n_lo);
    j.b_fit_hi = kPaperB[i].at(j.n_hi);
    j.b_fit_jump = j.b_fit_hi - j.b_fit_lo;
    j.b_fit_step = kPaperB[i - 1].slope;
    j.b_q_jump = spec::paper_coef(j.n_hi).b - spec::paper_coef(j.n_lo).b;
    const auto rows = coeff_table({j.n_lo, j.n_hi}, 0.02, 1);
    j.b_exact_lo = rows[0].cheb.B;
    j.b_exact_hi = rows[1].cheb.B;
    j.b_exact_jump = j.b_exact_hi - j.b_exact_lo;
    const Steps at = output_steps(j.n_lo, j.n_hi);
    j.out_max_rise = at.rise, j.out_rise_code = at.rise_code;
    j.out_max_fall = at.fall, j.out_fall_code = at.fall_code;
    const Steps below = output_steps(j.n_lo - 1, j.n_lo), above = output_steps(j.n_hi, j.n_hi + 1);
    j.inside_max_rise = std::max(below.rise, above.rise);
    j.inside_max_fall = std::max(below.fall, above.fall);
    for (std::int32_t c = 1; c <= kCosOne; ++c) {
      const double t = ref_t(c);
      j.ref_max_fall =
          std::max(j.ref_max_fall, (ref_pow(t, j.n_lo) - ref_pow(t, j.n_hi)) * kOutOne);
    }
    out.push_back(j);
  }
  return out;
}

int width_needed(std::int64_t lo, std::int64_t hi, bool is_signed) {
  if (!is_signed) return bits_unsigned(hi);
  int w = 1;
  while (w < 63 && (lo < -pow2(w - 1) || hi > pow2(w - 1) - 1)) ++w;
  return w;
}

std::vector<WidthUse> measure_widths(bool all_inputs) {
  std::vector<WidthUse> w = {
      {"u", false, kUWidth, 0, 0, 0, pow2(kUWidth) - 1},
      {"psi", false, kPsi.width, 0, 0, 0, spec::kPsiMax},
      {"A", true, spec::kAWidth, 0, 0, 0, spec::kAMax},
      {"B", true, spec::kBWidth, 0, 0, 0, spec::kBMax},
      {"s1", true, spec::kS1Width, 0, 0, 0, spec::kS1Max},
      {"h1", true, spec::kH1Width, 0, 0, 0, spec::kH1Max},
      {"s2", true, spec::kS2Width, 0, 0, 0, spec::kS2Max},
      {"f", true, spec::kFWidth, 0, 0, 0, spec::kFMax},
  };
  for (auto& x : w) x.min = INT64_MAX, x.max = INT64_MIN;
  auto add = [&](std::int32_t c, std::uint32_t n) {
    const UnitTrace t = eval_trace(c, n);
    const std::int64_t v[] = {t.u, t.psi, t.a, t.b, t.s1, t.h1, t.s2, t.f};
    for (std::size_t k = 0; k < w.size(); ++k) {
      if (v[k] < w[k].min) w[k].min = v[k], w[k].min_cos = c, w[k].min_n = n;
      if (v[k] > w[k].max) w[k].max = v[k], w[k].max_cos = c, w[k].max_n = n;
    }
  };
  if (all_inputs) {
    for (std::uint32_t n = 0; n < kNCodes; ++n)
      for (std::int32_t c = kCosMinCode; c <= kCosMaxCode; ++c) add(c, n);
  } else {
    // cos = 1.0 - u for u = 0..2^14-1 is a positive code with exactly that u.
    for (std::uint32_t n = kNMin; n <= static_cast<std::uint32_t>(kNMax); ++n)
      for (std::int32_t u = 0; u < (1 << kUWidth); ++u) add(kCosOne - u, n);
  }
  for (auto& x : w) x.needed = width_needed(x.min, x.max, x.is_signed);
  return w;
}

}  // namespace brdf
