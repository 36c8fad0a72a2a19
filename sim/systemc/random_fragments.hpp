// The random fragment stream of the SystemC pipeline, in plain C++ (no SystemC), so that the
// C++-harness benchmark feeds the same vectors as the SystemC source for the same seed.
//
// Half the fragments are uniform over every input code (cos -32768..32767, n 0..1023, so both
// flags and the cos <= 0 path are exercised); the other half are shaped like a scene's fragments:
// cos just below 1.0 (where the highlight lives and psi is small) and a legal n.
#pragma once

#include <cstdint>
#include <random>

#include "model/formats.hpp"

namespace brdf::sc {

class RandomFragments {
 public:
  explicit RandomFragments(std::uint64_t seed) : rng_(seed) {}

  /// The next (cos_code, n_code) pair of the stream.
  void next(std::int32_t& cos_code, std::uint32_t& n_code) {
    const std::uint64_t r = rng_();
    if (r & 1u) {
      cos_code = static_cast<std::int32_t>((r >> 1) & 0xffffu) + kCosMinCode;
      n_code = static_cast<std::uint32_t>((r >> 17) % kNCodes);
    } else {
      cos_code = kCosOne - static_cast<std::int32_t>((r >> 1) % 1024u);
      n_code = static_cast<std::uint32_t>(kNMin + (r >> 17) % (kNMax - kNMin + 1));
    }
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace brdf::sc
