// The emitted IP's vectors: every cos code up to 16 input bits, a stratified sample above, each
// with an n from a stratified set of legal and illegal codes, and the golden model's answer.
#include <cstdio>
#include <random>
#include <set>

#include "model/fixed.hpp"
#include "sim/flow/emit.hpp"

namespace brdf::sim::emit {
namespace {

constexpr int kFullWidth = 16;            // widths up to this one: every cos code
constexpr std::uint32_t kStride = 40503;  // odd: k * kStride mod 2^w visits every code once
constexpr std::size_t kNSetSize = 61;     // prime: no cos code pattern repeats with the same n
constexpr std::uint32_t kSeed = 1;        // std::mt19937's output is the same everywhere

// The n codes, cycled through: the illegal ones at both ends and inside the top range, the legal
// bounds, the paper's B interval bounds and their neighbours, then one n per equal stratum of
// kNMin..kNMax at a seeded offset.
std::vector<std::uint32_t> n_set() {
  std::set<std::uint32_t> fixed = {0, kNMin, kNMin + 1, kNMax - 1, kNMax, kNMax + 1, kNCodes - 1};
  for (int i = 1; i < kBIntervals; ++i)
    fixed.insert({std::uint32_t(kBIntervalLo[i] - 1), std::uint32_t(kBIntervalLo[i])});
  std::mt19937 rng(kSeed);
  fixed.insert(kNMax + 2 + rng() % (kNCodes - kNMax - 3));  // one more illegal code above kNMax + 1
  std::vector<std::uint32_t> out(fixed.begin(), fixed.end());
  const std::size_t strata = kNSetSize - out.size();
  const std::uint32_t span = kNMax - kNMin + 1;
  for (std::size_t s = 0; s < strata; ++s) {
    const std::uint32_t lo = kNMin + static_cast<std::uint32_t>(s * span / strata);
    const std::uint32_t hi = kNMin + static_cast<std::uint32_t>((s + 1) * span / strata);
    out.push_back(lo + rng() % (hi - lo));
  }
  return out;
}

// The cos codes: all of them for w <= 16; above, one code of each of 2^16 equal strata (at a
// seeded offset) and the corners: the extremes, 0 and its neighbours, 1.0 and its neighbours.
std::vector<std::int32_t> cos_codes(int w) {
  const int order_bits = std::min(w, kFullWidth);
  const std::uint32_t count = 1u << order_bits, mask = count - 1;
  const std::uint32_t stratum = 1u << (w - order_bits);
  std::mt19937 rng(kSeed + 1);
  std::vector<std::int32_t> out;
  for (std::uint32_t k = 0; k < count; ++k) {
    const std::uint32_t s = (k * kStride) & mask;  // the stratum (the code itself when w <= 16)
    out.push_back(static_cast<std::int32_t>(
        sign_extend(s * stratum + (stratum > 1 ? rng() % stratum : 0), w)));
  }
  if (w > kFullWidth) {
    const std::int32_t one = 1 << (w - 2), lo = -(1 << (w - 1)), hi = (1 << (w - 1)) - 1;
    for (std::int32_t c : {lo, lo + 1, -1, 0, 1, one - 1, one, one + 1, hi - 1, hi})
      out.push_back(c);
  }
  return out;
}

}  // namespace

std::string vector_rule() {
  return "input widths up to " + std::to_string(kFullWidth) +
         " bits: every cos code once (vector k has cos code k * " + std::to_string(kStride) +
         " mod 2^w); wider: one code from each of 2^" + std::to_string(kFullWidth) +
         " equal strata of the code range, then the extremes, 0, 1.0 and their neighbours. Vector "
         "k has n = "
         "the (k mod " +
         std::to_string(kNSetSize) + ")-th of " + std::to_string(kNSetSize) +
         " n codes: the illegal 0, " + std::to_string(kNMax + 1) + ", " +
         std::to_string(kNCodes - 1) + " and one more above " + std::to_string(kNMax) +
         ", the legal bounds, the B interval bounds, "
         "and one n of each equal stratum of " +
         std::to_string(kNMin) + ".." + std::to_string(kNMax) +
         " (offsets from std::mt19937, seed " + std::to_string(kSeed) + ")";
}

std::vector<Vector> make_vectors(const arch::Config& a) {
  const std::vector<std::uint32_t> ns = n_set();
  std::vector<Vector> out;
  for (const std::int32_t c : cos_codes(a.cos_width)) {
    const std::uint32_t n = ns[out.size() % ns.size()];
    out.push_back({c, n, a.eval(c, n)});
  }
  return out;
}

std::string vector_file_text(const arch::Config& a, const std::vector<Vector>& v) {
  std::string s = "// brdf_unit vectors of " + a.name + ": " + std::to_string(v.size()) +
                  " lines of four hex fields, `cos n spec flags`: the inputs in_cos_i (" +
                  std::to_string(a.cos_width) +
                  "-bit two's complement) and in_n_i, and the golden\n"
                  "// model's out_spec_o and out_flags_o. Rule: " +
                  vector_rule() + ".\n";
  const std::uint32_t cos_mask = a.cos_width == 32 ? ~0u : (1u << a.cos_width) - 1;
  char line[64];
  for (const Vector& x : v) {
    std::snprintf(line, sizeof line, "%x %x %x %x\n", static_cast<std::uint32_t>(x.cos) & cos_mask,
                  x.n, x.out.spec, x.out.flags);
    s += line;
  }
  return s;
}

}  // namespace brdf::sim::emit
