// The numerical-stability report (model/analysis/border_report.hpp) holds the numbers
// docs/stability.md quotes: the B(n) border jumps, the output steps in n, and each internal width
// used.
#include <catch2/catch.hpp>
#include <cmath>
#include <iterator>

#include "model/analysis/border_report.hpp"
#include "model/core_spec.hpp"

using namespace brdf;

// Why: the paper's four B(n) pieces do not meet; the report must measure the steps the RTL
// really takes, and a changed table or fit shows up here first.
TEST_CASE("border report: B(n) jumps of the fit, the RTL and exact eq. 3.5", "[border]") {
  const auto bs = measure_border_jumps();
  const int lo[] = {31, 63, 255};
  REQUIRE(bs.size() == std::size(lo));
  const double fit_jump[] = {+0.016, -0.010,
                             +0.007};  // the paper's fitted B(n) (model/paper_fit.hpp), by hand
  for (std::size_t i = 0; i < bs.size(); ++i) {
    const BorderJump& b = bs[i];
    INFO("border " << b.n_lo << "/" << b.n_hi);
    CHECK(b.n_lo == lo[i]);
    CHECK(b.n_hi == lo[i] + 1);
    CHECK(std::fabs(b.b_fit_jump - fit_jump[i]) < 1e-12);
    // The RTL's quantised B steps by the fit's jump to within the quantisation: half an LSB of
    // Q.16 on each slope, times n, and on each intercept.
    const double q_err = (b.n_lo + b.n_hi + 2) * 0.5 / pow2(kCoefFrac);
    CHECK(std::fabs(static_cast<double>(b.b_q_jump) / pow2(kCoefFrac) - b.b_fit_jump) <= q_err);
    // Exact eq. 3.5 B is smooth: it falls by well under 0.02 per n step at every border.
    CHECK(b.b_exact_jump < 0);
    CHECK(b.b_exact_jump > -0.02);
  }
}

// Why: inside a piece A(n) and B(n) fall with n, so the output must never rise with n there;
// at the borders where B jumps up it does rise, by an amount the README quotes and this bounds.
TEST_CASE("border report: output steps in n, inside the pieces and at the borders", "[border]") {
  const auto bs = measure_border_jumps();
  // The rises docs/stability.md quotes: 8 LSB at 31/32 (near cos = 1, where B's upward jump
  // beats A's fall), none at 63/64 (the pieces nearly meet), 1 LSB at 255/256.
  const int max_rise[] = {8, 0, 1};
  for (std::size_t i = 0; i < bs.size(); ++i) {
    const BorderJump& b = bs[i];
    INFO("border " << b.n_lo << "/" << b.n_hi << ": rise " << b.out_max_rise << " at cos "
                   << b.out_rise_code << ", fall " << b.out_max_fall << " at cos "
                   << b.out_fall_code << ", inside fall " << b.inside_max_fall << ", ref fall "
                   << b.ref_max_fall);
    CHECK(b.inside_max_rise == 0);
    CHECK(b.out_max_rise <= max_rise[i]);
    // Downwards the border adds nothing: no fall across it exceeds a fall inside the pieces.
    CHECK(b.out_max_fall <= b.inside_max_fall);
    CHECK(b.inside_max_fall > 0);
  }
}

// Why: an intermediate that outgrows its width wraps, and a wrapped tail paints a bright speck;
// the widths come from analytic bounds, and this measures what the datapath really reaches.
TEST_CASE("every intermediate's observed range fits its declared width and its bound",
          "[border][widths]") {
  for (const WidthUse& w : measure_widths()) {
    INFO(w.name << ": min " << w.min << " max " << w.max << " needs " << w.needed
                << " bits, declared " << w.declared << ", bound " << w.bound);
    CHECK(w.needed <= w.declared);
    CHECK(w.max <= w.bound);
    CHECK(-w.min <= w.bound);
    CHECK(width_needed(w.min, w.max, w.is_signed) == w.needed);
  }
  CHECK(width_needed(-128, 127, true) == 8);
  CHECK(width_needed(-129, 0, true) == 9);
  CHECK(width_needed(0, 128, true) == 9);
  CHECK(width_needed(0, 255, false) == 8);
}

// Why: the quick width measurement relies on the datapath seeing only u and the clamped n;
// evaluating all 67 M inputs shows the reduction loses nothing.
TEST_CASE("width ranges over all 67 M inputs equal those over the distinct (u, n) states",
          "[widths][.exhaustive]") {
  const auto quick = measure_widths(false), all = measure_widths(true);
  REQUIRE(quick.size() == all.size());
  for (std::size_t k = 0; k < quick.size(); ++k) {
    INFO(quick[k].name);
    CHECK(quick[k].min == all[k].min);
    CHECK(quick[k].max == all[k].max);
  }
}
