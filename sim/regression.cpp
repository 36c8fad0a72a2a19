#include "sim/regression.hpp"

#include <random>
#include <sstream>
#include <stdexcept>

#include "model/analysis/border_report.hpp"
#include "model/analysis/hard_cases.hpp"
#include "model/fixed.hpp"
#include "model/formats.hpp"
#include "model/shell.hpp"

namespace brdf::sim {
namespace {

std::string show(const Vector& v, const UnitResult& rtl, const UnitResult& want) {
  std::ostringstream s;
  s << "cos " << v.cos_code << " n " << v.n_code << ": rtl 0x" << std::hex << rtl.spec << "/"
    << rtl.flags << " golden 0x" << want.spec << "/" << want.flags;
  return s.str();
}

StimulusSet streamed(std::string name, std::vector<Vector> in, double gap, double stall,
                     std::uint64_t seed) {
  StimulusSet s{std::move(name), std::move(in), {}, false};
  s.opts.gap = gap;
  s.opts.stall = stall;
  s.opts.seed = seed;
  return s;
}

// The cos corners and the codes around the parabola's root, for all 1024 n codes.
std::vector<Vector> corner_and_root_codes() {
  std::vector<Vector> in;
  for (std::uint32_t n = 0; n < kNCodes; ++n) {
    for (std::int32_t c : cos_corner_codes()) in.push_back({c, n});
    const std::int32_t r = root_codes(clamp_n(n)).code;
    for (std::int32_t c : {r - 1, r, r + 1}) in.push_back({c, n});
  }
  return in;
}

// The n clamp and the B(n) interval select act on the n code alone: every cos code there.
std::vector<Vector> every_cos_at_hard_n() {
  std::vector<Vector> in;
  for (std::uint32_t n : hard_n_codes()) {
    for (std::int32_t c = kCosMinCode; c <= kCosMaxCode; ++c) in.push_back({c, n});
  }
  return in;
}

// A width narrower than brdf_pkg declares wraps first where the value is largest.
std::vector<Vector> width_extremes() {
  std::vector<Vector> in;
  for (const WidthUse& w : measure_widths()) {
    in.push_back({w.min_cos, w.min_n});
    in.push_back({w.max_cos, w.max_n});
  }
  return in;
}

// Inputs on which an exhaustive sweep told a surviving mutant from the golden model (a test gap
// of `brdfsim mutate`), each with the mutant it kills.
std::vector<Vector> mutation_witnesses() {
  return {
      // exp2log2-w16-l8-e6-f18, 500 mutants, seed 1, mutant 12 (cnot1 on the rounding constant
      // `half` that brdf_exp2 then added): 5 of 67,108,864 inputs differ, this one first (0x7 for
      // 0x6).
      {6985, 10},
  };
}

}  // namespace

std::vector<Vector> corner_vectors(std::initializer_list<std::uint32_t> n_corners) {
  const std::int32_t cos_corners[] = {
      kCosMinCode, -kCosOne,    -1,          0,       1,           2,          100,
      8192,        kCosOne - 2, kCosOne - 1, kCosOne, kCosOne + 1, kCosMaxCode};
  std::vector<Vector> v;
  for (auto c : cos_corners)
    for (auto n : n_corners) v.push_back({c, n});
  return v;
}

std::vector<Vector> random_vectors(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Vector> v(count);
  for (auto& x : v) {
    x.cos_code = static_cast<std::int32_t>(rng() % 65536) + kCosMinCode;
    if (rng() & 1) x.cos_code = kCosOne - static_cast<std::int32_t>(rng() % 512);
    x.n_code = static_cast<std::uint32_t>(rng() % kNCodes);
  }
  return v;
}

std::vector<Vector> in_format(std::vector<Vector> v, int cos_width) {
  if (cos_width == kCos.width) return v;
  const int k = cos_width - kCos.width;
  for (Vector& x : v)
    x.cos_code = k < 0 ? x.cos_code >> -k : x.cos_code * (1 << k) + (x.cos_code & ((1 << k) - 1));
  const auto one = static_cast<std::int32_t>(pow2(cos_width - 2));
  for (std::int32_t c : {-2 * one, -1, 0, 1, 2, one - 1, one, one + 1, 2 * one - 1}) {
    for (std::uint32_t n : {0u, 1u, 2u, 255u, 1000u, 1023u}) v.push_back({c, n});
  }
  return v;
}

std::vector<StimulusSet> regression_sets(const arch::Config& a) {
  auto grid = corner_vectors(
      {0, 1, 2, 3, 7, 8, 9, 31, 32, 63, 64, 255, 256, 511, 512, 999, 1000, 1001, 1023});
  auto with_random = [&](std::size_t count, std::uint64_t seed) {
    auto in = grid;
    const auto rnd = random_vectors(count, seed);
    in.insert(in.end(), rnd.begin(), rnd.end());
    return in_format(std::move(in), a.cos_width);
  };
  std::vector<StimulusSet> sets;
  sets.push_back(
      streamed("corners + random, full rate", with_random(20000, 20261212), 0.0, 0.0, 1));
  sets.push_back(streamed("gaps + back-pressure 0.3", with_random(5000, 14), 0.25, 0.3, 14));
  sets.push_back(streamed("gaps + back-pressure 0.9", with_random(5000, 20), 0.25, 0.9, 20));
  sets.push_back(
      streamed("long stalls", in_format(random_vectors(300, 99), a.cos_width), 0.0, 0.995, 99));
  sets.push_back(streamed("cos corners and root codes, every n",
                          in_format(corner_and_root_codes(), a.cos_width), 0.15, 0.3, 4));
  sets.push_back(
      streamed("intermediate extremes", in_format(width_extremes(), a.cos_width), 0.0, 0.0, 1));
  sets.push_back(
      streamed("mutation witnesses", in_format(mutation_witnesses(), a.cos_width), 0.0, 0.0, 1));
  StimulusSet all_cos{"every cos code at the hard n codes",
                      in_format(every_cos_at_hard_n(), a.cos_width),
                      {},
                      true};
  sets.push_back(std::move(all_cos));
  return sets;
}

std::string first_failure(RtlUnit& unit, const arch::Config& a, const StimulusSet& set) {
  try {
    // No reset: a unit that drained the last set starts this one as from reset (its pipe is all
    // bubbles), and the exhaustive sweep, too, streams without one. An extra reset() hid a
    // mutant (one side-band flop on the falling clock edge) that the sweep sees.
    if (set.full_rate) {
      std::vector<UnitResult> out(set.in.size());
      unit.run_full_rate(set.in.data(), set.in.size(), out.data());
      for (std::size_t k = 0; k < set.in.size(); ++k) {
        const UnitResult want = a.eval(set.in[k].cos_code, set.in[k].n_code);
        if (out[k] != want) return show(set.in[k], out[k], want);
      }
      return "";
    }
    const std::vector<Delivered> out = unit.stream(set.in, set.opts);
    for (std::size_t k = 0; k < out.size(); ++k) {
      if (out[k].index != k)
        return "transfer " + std::to_string(k) + " lost, duplicated or reordered";
      const Vector& v = set.in[k];
      const UnitResult want = a.eval(v.cos_code, v.n_code);
      if (out[k].result != want) return show(v, out[k].result, want);
    }
    if (out.size() != set.in.size())
      return std::to_string(set.in.size() - out.size()) + " transfers lost";
    return "";
  } catch (const std::runtime_error& e) {
    return e.what();  // the unit stopped answering, or answered with nothing in flight
  }
}

}  // namespace brdf::sim
