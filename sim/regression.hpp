// The regression's stimulus, defined once: the vector sets the quick RTL suite (tests/rtl)
// streams through every architecture and `brdfsim mutate` grades mutants with. A gap the
// mutation grading finds is closed here, so the suite and the grading change together.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "model/arch.hpp"
#include "sim/harness.hpp"
#include "sim/vector.hpp"

namespace brdf::sim {

/// Every pair of the cos corners (both ends, 0, +-1 LSB, around 1.0) with the given n codes.
std::vector<Vector> corner_vectors(std::initializer_list<std::uint32_t> n_corners);

/// Seeded random vectors, half of them near cos = 1 where the highlight lives and psi is small.
std::vector<Vector> random_vectors(std::size_t count, std::uint64_t seed);

/// Q1.14 stimulus in an architecture's input format Q1.(cos_width - 2), plus that format's own
/// corners (an exp2log2 knob changes the width).
std::vector<Vector> in_format(std::vector<Vector> v, int cos_width);

/// One set: its vectors and how they are streamed (gaps, back-pressure, seed).
struct StimulusSet {
  std::string name;
  std::vector<Vector> in;
  StreamOpts opts;
  bool full_rate = false;  ///< streamed with run_full_rate (the large sets): out_ready_i held
};

/// The quick suite's sets for architecture `a`, cheapest first: the corner grid with seeded
/// random vectors at full rate, the same under gaps and back-pressure, long stalls, the hard
/// cases (cos corners and root codes for every n code, every cos code at the clamped and B(n)
/// border n codes), the inputs at each intermediate's extreme (the borders of the widths) and
/// the inputs that closed a mutation test gap.
std::vector<StimulusSet> regression_sets(const arch::Config& a);

/// Streams `set` through `unit` (reset, or drained by the previous set): "" when every input's
/// result arrives once, in order, equal to a's golden model; otherwise the first difference,
/// naming the input.
std::string first_failure(RtlUnit& unit, const arch::Config& a, const StimulusSet& set);

}  // namespace brdf::sim
