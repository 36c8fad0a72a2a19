#include "arch_fit.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "acos_frontend.hpp"
#include "core_spec.hpp"

namespace brdf::arch {
namespace {

struct MmxRow {
  double a, b, c, err;
};
const MmxRow kMmxRows[] = {
#include "model/mmx_table.inc"
};
struct SegRow {
  double psi1, err;
};
const SegRow kSegRows[] = {
#include "model/seg_table.inc"
};
static_assert(sizeof kMmxRows / sizeof kMmxRows[0] == kNMax, "one minimax row per n");
static_assert(sizeof kSegRows / sizeof kSegRows[0] == kNMax, "one segmented row per n");

// brdf_horner_core's intermediates use brdf_pkg's widths (from the paper's worst case): every
// entry must keep them, for every x up to x_max, or the RTL would wrap where the model does not.
void check_widths(const char* arch, int n, std::int64_t a, std::int64_t b, std::int64_t c,
                  std::int64_t x_max) {
  const HornerSteps m = horner_bound(spec::abs64(a), spec::abs64(b), spec::abs64(c), x_max);
  // The vertex rule adds 2 A x + B 2^17: one bit above s1, which the RTL gives it.
  if (bits_signed(m.s1) > spec::kS1Width || bits_signed(m.h1) > spec::kH1Width ||
      bits_signed(m.s2) > spec::kS2Width || bits_signed(m.f) > spec::kFWidth ||
      bits_unsigned(x_max) > kPsi.width) {
    throw std::logic_error(std::string(arch) + ": n = " + std::to_string(n) +
                           " overflows brdf_horner_core's widths");
  }
}

bool fits_signed(std::int64_t v, int w) { return v >= -pow2(w - 1) && v < pow2(w - 1); }

}  // namespace

SegShape seg_shape(const Quadratic& q, double psi1) {
  const double p = q.at(psi1), dp = 2 * q.A * psi1 + q.B;
  if (!(p > 0 && dp < 0)) return {q, psi1, psi1, 0.0};  // at the root: no tail left
  const double d = -2 * p / dp;
  return {q, psi1, psi1 + d, p / (d * d)};
}

double seg_value(const SegShape& s, double psi) {
  if (psi < s.psi1) return std::clamp(s.q.at(psi), 0.0, 1.0);
  if (psi < s.psie) return s.k * (s.psie - psi) * (s.psie - psi);
  return 0.0;
}

// ---- minimax -----------------------------------------------------------------------------
const ChebCoef& mmx_coef(int n) {
  static const std::vector<ChebCoef> table = [] {
    std::vector<ChebCoef> t;
    for (int k = kNMin; k <= kNMax; ++k) {
      const MmxRow& r = kMmxRows[k - kNMin];
      const ChebCoef c{quantise(r.a, kCoefFrac), quantise(r.b, kCoefFrac),
                       quantise(r.c, kCoefFrac)};
      if (!fits_signed(c.a, kChebAWidth) || !fits_signed(c.b, kChebBWidth) ||
          !fits_signed(c.c, kChebCWidth)) {
        throw std::logic_error("minimax: coefficient of n = " + std::to_string(k) +
                               " overflows its field");
      }
      // B < 0 keeps the vertex rule off at psi = 0 (and wherever A <= 0); C >= 1.0 gives 1^n = 1.
      if (c.b >= 0 || c.c < pow2(kCoefFrac)) {
        throw std::logic_error("minimax: n = " + std::to_string(k) + " needs B < 0 and C >= 1");
      }
      check_widths("minimax", k, c.a, c.b, c.c, spec::kPsiMax);
      t.push_back(c);
    }
    return t;
  }();
  return table[static_cast<std::size_t>(n - kNMin)];
}

double mmx_fit_error(int n) { return kMmxRows[n - kNMin].err; }

std::uint32_t mmx_core(std::int32_t t, int n) {
  const ChebCoef& co = mmx_coef(n);
  return horner_core(co.a, co.b, co.c, psi_of_cos(t), true);
}

// ---- segmented ---------------------------------------------------------------------------
// psi1 to Q1.17; the tail's length d = psie - psi1 to Q1.17 (so psie = psi1 + d exactly), then
// K = q(psi1) / d^2 for the quantised d, which keeps the join continuous to K's LSB. Last, K
// is lowered (binary search) until the tail at psi1 is not above the parabola at psi1: both
// pieces are monotone in fixed point, so the whole output then is.
const SegParam& seg_param(int n) {
  static const std::vector<SegParam> table = [] {
    std::vector<SegParam> t;
    for (int k = kNMin; k <= kNMax; ++k) {
      const spec::PaperCoef co = spec::paper_coef(k);
      SegParam p{};
      p.a = co.a;
      p.b = co.b;
      p.psi1 = quantise(kSegRows[k - kNMin].psi1, kPsi.frac);
      const Quadratic q = co.real();
      const SegShape s = seg_shape(q, decode(p.psi1, kPsi));
      const std::int64_t d = quantise(s.psie - s.psi1, kPsi.frac);
      p.psie = p.psi1 + d;
      if (d > 0) {
        const double dq = decode(d, kPsi);
        std::int64_t hi = quantise(q.at(s.psi1) / (dq * dq), kCoefFrac), lo = 0;
        const std::uint32_t core_at = horner_core(p.a, p.b, spec::kC, p.psi1, false);
        while (lo < hi) {  // largest K in [0, hi] with tail(psi1) <= core(psi1)
          const std::int64_t mid = lo + (hi - lo + 1) / 2;
          if (horner_core(mid, 0, 0, d, false) <= core_at) {
            lo = mid;
          } else {
            hi = mid - 1;
          }
        }
        p.k = lo;
      }
      if (!fits_signed(p.a, kSegAWidth) || !fits_signed(p.b, kSegBWidth) ||
          p.psi1 >= pow2(kSegPsi1Width) || p.psie >= pow2(kSegPsieWidth) ||
          p.k >= pow2(kSegKWidth)) {
        throw std::logic_error("segmented: a parameter of n = " + std::to_string(k) +
                               " overflows its field");
      }
      check_widths("segmented", k, p.a, p.b, spec::kC, spec::kPsiMax);
      check_widths("segmented", k, p.k, 0, 0, d);
      t.push_back(p);
    }
    return t;
  }();
  return table[static_cast<std::size_t>(n - kNMin)];
}

double seg_fit_error(int n) { return kSegRows[n - kNMin].err; }
double seg_psi1(int n) { return kSegRows[n - kNMin].psi1; }

std::uint32_t seg_core(std::int32_t t, int n) {
  const SegParam& p = seg_param(n);
  const std::int64_t psi = psi_of_cos(t);
  if (psi < p.psi1) return horner_core(p.a, p.b, spec::kC, psi, false);
  return horner_core(p.k, 0, 0, std::max<std::int64_t>(p.psie - psi, 0), false);
}

}  // namespace brdf::arch
