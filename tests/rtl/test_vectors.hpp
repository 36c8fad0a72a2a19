// Stimulus shared by the RTL tests of every architecture: corner grids and seeded random
// vectors, half of them near cos = 1 where the highlight lives and psi is small.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <random>
#include <vector>

#include "model/formats.hpp"
#include "sim/vector.hpp"

namespace brdf::testvec {

/// Every pair of the cos corners (both ends, 0, +-1 LSB, around 1.0) with the given n codes.
inline std::vector<sim::Vector> corner_vectors(std::initializer_list<std::uint32_t> n_corners) {
  const std::int32_t cos_corners[] = {kCosMinCode, -kCosOne, -1, 0, 1, 2, 100, 8192,
                                      kCosOne - 2, kCosOne - 1, kCosOne, kCosOne + 1, kCosMaxCode};
  std::vector<sim::Vector> v;
  for (auto c : cos_corners)
    for (auto n : n_corners) v.push_back({c, n});
  return v;
}

inline std::vector<sim::Vector> random_vectors(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<sim::Vector> v(count);
  for (auto& x : v) {
    x.cos_code = static_cast<std::int32_t>(rng() % 65536) + kCosMinCode;
    if (rng() & 1) x.cos_code = kCosOne - static_cast<std::int32_t>(rng() % 512);
    x.n_code = static_cast<std::uint32_t>(rng() % kNCodes);
  }
  return v;
}

}  // namespace brdf::testvec
