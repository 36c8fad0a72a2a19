#include "model/analysis/hardest.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "model/nearest.hpp"

namespace brdf {
namespace {

// An input is measured exactly when its estimate lies within 2^-4 LSB of a midpoint: its true
// distance is then below 2^-4 + bound, and every input outside is at least 2^-4 - bound >
// 2^-5 LSB = 2^-20 absolute away, so it needs no table entry at any accuracy counted.
constexpr double kExactBelowLsb = 0x1p-4;

struct Candidate {
  std::int64_t k;
  double est;  // estimated distance, LSB (exact when `bits` is set)
  int bits;    // MidpointDistance::bits_to_round once measured, 0 before
};

// The candidates that can still be among the `keep` closest non-ties: an estimate at most the
// keep-th smallest estimate plus twice the largest bound (the true keep-th distance is below the
// keep-th estimate plus one bound; a true member's estimate exceeds its distance by one more).
void prune(std::vector<Candidate>& c, std::size_t keep, double slack) {
  if (c.size() <= keep) return;
  std::nth_element(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(keep - 1), c.end(),
                   [](const Candidate& a, const Candidate& b) { return a.est < b.est; });
  const double limit = c[keep - 1].est + slack;
  c.erase(std::remove_if(c.begin(), c.end(), [&](const Candidate& x) { return x.est > limit; }),
          c.end());
}

}  // namespace

HardestN hardest_for_n(int n, int frac, int keep) {
  HardestN h;
  h.n = n;
  h.table.assign(kTableAccHi - kTableAccLo + 1, 0);
  const double slack = 2.0 * nearest_bound_lsb(1.0, n);
  const auto kept = static_cast<std::size_t>(std::max(keep, 1));
  std::vector<Candidate> cand;
  const std::int64_t one = std::int64_t{1} << frac;
  for (std::int64_t k = 1; k < one; ++k) {
    const double p = nearest_estimate(k, n, frac);
    if (p == 0.0) continue;  // t^n < 2^-99: half an LSB from the midpoint
    const double y = p * 32768.0;
    const double est = std::fabs(y - std::floor(y) - 0.5);
    if (est < kExactBelowLsb) {
      const MidpointDistance m = midpoint_distance(k, n, frac);
      ++h.exact_checks;
      for (int a = kTableAccLo; a <= kTableAccHi; ++a)
        h.table[a - kTableAccLo] += m.bits_to_round > a;
      if (m.tie) {
        ++h.ties;
        continue;
      }
      cand.push_back({k, m.lsb, m.bits_to_round});
    } else {
      cand.push_back({k, est, 0});
    }
    if (cand.size() > 64 * kept) prune(cand, kept, slack);
  }
  prune(cand, kept, slack);
  // The survivors, measured exactly where they are not yet, closest first.
  for (const Candidate& c : cand) {
    if (c.bits != 0) {
      h.hardest.push_back({c.k, c.est, c.bits});
      continue;
    }
    const MidpointDistance m = midpoint_distance(c.k, n, frac);
    ++h.exact_checks;
    h.hardest.push_back({c.k, m.lsb, m.bits_to_round});
  }
  std::sort(h.hardest.begin(), h.hardest.end(), [](const HardCase& a, const HardCase& b) {
    return a.lsb != b.lsb ? a.lsb < b.lsb : a.cos_code < b.cos_code;
  });
  if (h.hardest.size() > kept) h.hardest.resize(kept);
  h.bits_to_round = h.hardest.empty() ? 17 : h.hardest.front().bits_to_round;
  return h;
}

}  // namespace brdf
